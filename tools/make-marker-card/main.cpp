// camctl-make-marker-card OUTDIR [--chart FILE.cie] [--photo FILE.png]: writes the AR
// marker card (thesis ch. 5 §5) as OUTDIR/card.png and OUTDIR/card.json (MarkerCard.h).
// The output is a pure function of the code and its two real-data inputs (argyll-ref's
// ColorChecker Passport values, scikit-image's CC0 coffee.png): byte-identical on every
// run, which tests/ar_media checks against media/marker. Exit status 2 on bad input.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "CommandLine.h"
#include "MarkerCard.h"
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

std::string cannotWrite(const fs::path& path, const std::string& why) {
  return std::string("cannot write '") + path.string() + "': " + why;
}

// Writes `bytes` to `path` through a temporary file and a rename: never a partial file.
void writeFile(const fs::path& path, const char* bytes, std::size_t size) {
  fs::path temporary = path;
  temporary += ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw camctl::Error(cannotWrite(path, std::strerror(errno)));
    out.write(bytes, static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
      std::error_code ignored;
      fs::remove(temporary, ignored);
      throw camctl::Error(cannotWrite(path, "write failed"));
    }
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw camctl::Error(cannotWrite(path, ec.message()));
  }
}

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

    std::error_code ec;
    fs::create_directories(outDir, ec);
    if (ec || !fs::is_directory(outDir)) {
      throw camctl::Error(std::string("cannot use output directory '") + outDir.string() +
                          "': " + (ec ? ec.message() : std::string("not a directory")));
    }

    const camctl::card::MarkerCard card = camctl::card::MarkerCard::build(sources);
    cv::Mat bgr;
    cv::cvtColor(card.image(), bgr, cv::COLOR_RGB2BGR);
    std::vector<unsigned char> png;
    if (!cv::imencode(".png", bgr, png, {cv::IMWRITE_PNG_COMPRESSION, 9})) {
      throw camctl::Error("cannot encode card.png (OpenCV PNG codec)");
    }
    const std::string json = card.toJson("card.png");

    writeFile(outDir / "card.png", reinterpret_cast<const char*>(png.data()), png.size());
    writeFile(outDir / "card.json", json.data(), json.size());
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
