// camctl-make-marker-card OUTDIR [--chart FILE.cie] [--photo FILE.png]: writes the AR
// marker card (thesis ch. 5 §5) as OUTDIR/card.png and OUTDIR/card.json (MarkerCard.h).
// The output is a pure function of the code and its two real-data inputs (argyll-ref's
// ColorChecker Passport values, scikit-image's CC0 coffee.png): byte-identical on every
// run, which tests/ar_media checks against media/marker. Exit status 2 on bad input.
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "CommandLine.h"
#include "MarkerCard.h"
#include "OutputFiles.h"
#include "camctl/Error.h"

namespace fs = std::filesystem;

namespace {

constexpr const char* kUsage =
    "usage: camctl-make-marker-card OUTDIR [--chart FILE.cie] [--photo FILE.png]\n"
    "  writes OUTDIR/card.png and OUTDIR/card.json (the AR marker card, A5 landscape)\n"
    "  --chart  CGATS chart with the ColorChecker Passport patches\n"
    "           (default /usr/share/color/argyll/ref/ColorCheckerPassport.cie)\n"
    "  --photo  the photograph, at least 600x315 px\n"
    "           (default /usr/lib/python3/dist-packages/skimage/data/coffee.png)\n";

}  // namespace

int main(int argc, char** argv) {
  return camctl::cli::runTool("camctl-make-marker-card", [&]() {
    camctl::cli::CommandLine args(argc, argv);
    camctl::card::CardSources sources;
    std::string outDirText;
    while (args.next()) {
      if (args.positional()) {
        if (!outDirText.empty()) throw camctl::Error("more than one OUTDIR (see --help)");
        outDirText = std::string(args.argument());
      } else if (args.is("--help") || args.is("-h")) {
        args.flag();
        std::cout << kUsage;
        return 0;
      } else if (args.is("--chart")) {
        sources.chart = args.text();
      } else if (args.is("--photo")) {
        sources.photo = args.text();
      } else {
        args.unknown();
      }
    }
    if (outDirText.empty()) throw camctl::Error("no OUTDIR given (see --help)");
    const fs::path outDir = outDirText;

    camctl::cli::makeOutputDirectory(outDir);

    const camctl::card::MarkerCard card = camctl::card::MarkerCard::build(sources);
    cv::Mat bgr;
    cv::cvtColor(card.image(), bgr, cv::COLOR_RGB2BGR);
    std::vector<unsigned char> png;
    if (!cv::imencode(".png", bgr, png, {cv::IMWRITE_PNG_COMPRESSION, 9})) {
      throw camctl::Error("cannot encode card.png (OpenCV PNG codec)");
    }
    const std::string json = card.toJson("card.png");

    camctl::cli::writeFileAtomically(
        outDir / "card.png",
        std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    camctl::cli::writeFileAtomically(outDir / "card.json", json);
    std::size_t photoSamples = 0;
    for (const auto& sample : card.samples()) {
      photoSamples += sample.region == camctl::card::SampleRegion::Photo;
    }
    std::cout << (outDir / "card.png").string() << ": " << card.image().cols << "x"
              << card.image().rows << " px, " << png.size() << " bytes\n"
              << (outDir / "card.json").string() << ": " << card.tags().size() << " tags, "
              << card.samples().size() << " samples (" << card.samples().size() - photoSamples
              << " patch, " << photoSamples << " photo)\n";
    return 0;
  });
}
