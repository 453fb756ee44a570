// camctl-make-marker-card OUTDIR [--chart FILE.cie] [--photo FILE.png]: writes the AR
// marker card (thesis ch. 5 §5) as OUTDIR/card.png and OUTDIR/card.json (CardArtwork.h,
// common/MarkerCard.h).
// The output is a pure function of the code and its two real-data inputs (argyll-ref's
// ColorChecker Passport values, scikit-image's CC0 coffee.png): byte-identical on every
// run, which tests/tools/make-marker-card checks against media/marker. Exit status 2 on bad input.
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "CardArtwork.h"
#include "camctl/Error.h"
#include "common/CliApp.h"
#include "common/RunTool.h"
#include "common/MarkerCard.h"
#include "common/OutputFiles.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  return camctl::cli::runTool("camctl-make-marker-card", [&]() {
    camctl::card::CardSources sources;
    std::string outDirText;
    camctl::cli::CliApp app(
        "camctl-make-marker-card",
        "writes OUTDIR/card.png and OUTDIR/card.json (the AR marker card, A5 landscape)");
    app.add_option("OUTDIR", outDirText, "output folder")->type_name("");
    app.add_option(
           "--chart", sources.chart,
           "CGATS chart with the ColorChecker Passport patches (default " + sources.chart + ")")
        ->type_name("FILE.cie");
    app.add_option("--photo", sources.photo,
                   "the photograph, at least 600x315 px (default " + sources.photo + ")")
        ->type_name("FILE.png");
    if (!app.parseOrPrintHelp(argc, argv)) return 0;
    if (outDirText.empty()) throw camctl::Error("no OUTDIR given (see --help)");
    const fs::path outDir = outDirText;

    camctl::cli::makeOutputDirectory(outDir);

    const camctl::card::CardArtwork artwork = camctl::card::CardArtwork::build(sources, "card.png");
    const camctl::common::MarkerCard& card = artwork.card();
    cv::Mat bgr;
    cv::cvtColor(artwork.image(), bgr, cv::COLOR_RGB2BGR);
    std::vector<unsigned char> png;
    if (!cv::imencode(".png", bgr, png, {cv::IMWRITE_PNG_COMPRESSION, 9})) {
      throw camctl::Error("cannot encode card.png (OpenCV PNG codec)");
    }
    camctl::cli::writeFileAtomically(
        outDir / "card.png",
        std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    card.save(outDir / "card.json");
    std::size_t photoSamples = 0;
    for (const auto& sample : card.samples()) {
      photoSamples += sample.region == "photo";
    }
    std::cout << (outDir / "card.png").string() << ": " << artwork.image().cols << "x"
              << artwork.image().rows << " px, " << png.size() << " bytes\n"
              << (outDir / "card.json").string() << ": " << card.tags().size() << " tags, "
              << card.samples().size() << " samples (" << card.samples().size() - photoSamples
              << " patch, " << photoSamples << " photo)\n";
    return 0;
  });
}
