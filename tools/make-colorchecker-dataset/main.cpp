// camctl-make-colorchecker-dataset: writes a CSV of color-checker frames rendered by
// camctl's camera model under changing camera parameters (thesis ch. 5 §2.2). See
// README.md in this folder for the model and the columns.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "camctl/Error.h"
#include "camctl/sim/ColorCheckerDataset.h"

namespace {

constexpr const char* kUsage =
    "usage: camctl-make-colorchecker-dataset -o OUT.csv [--frames N] [--mode walk|effects|EFFECT]\n"
    "         [--chart FILE.cie|.ti2] [--presets wb_presets.json] [--camera MAKER/MODEL]\n"
    "         [--neutral PRESET] [--seed S] [--jpeg Q] [--shot-noise V] [--read-noise S]\n"
    "  --mode walk     one smooth random walk of all parameters (default)\n"
    "  --mode effects  the six single-effect sweeps of thesis Fig. 5, N frames each\n"
    "  --mode EFFECT   one sweep: brightness contrast exposure gain saturation whitebalance\n";

struct Options {
  std::string out;
  std::size_t frames = 200;
  std::string mode = "walk";
  std::string chart = "/usr/share/color/argyll/ref/ColorCheckerPassport.cie";
  std::string presets = "/usr/share/darktable/wb_presets.json";
  std::string maker = "Canon";
  std::string model = "EOS 5D Mark II";
  std::string neutral = "Daylight";
  std::uint32_t seed = 1;
  int jpeg = 85;
  double shotNoise = 2e-4;
  double readNoise = 2e-3;
};

double parseNumber(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') throw camctl::Error(flag + ": not a number: " + text);
  return value;
}

Options parseOptions(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "-h" || flag == "--help") {
      std::cout << kUsage;
      std::exit(0);
    }
    if (i + 1 >= argc) throw camctl::Error(flag + ": missing value (or unknown option)");
    const std::string value = argv[++i];
    if (flag == "-o" || flag == "--out") {
      o.out = value;
    } else if (flag == "--frames") {
      const double n = parseNumber(flag, value);
      if (!(n >= 1 && n <= 1e6 && n == static_cast<double>(static_cast<long>(n)))) {
        throw camctl::Error("--frames: need an integer in [1, 1e6], got " + value);
      }
      o.frames = static_cast<std::size_t>(n);
    } else if (flag == "--mode") {
      o.mode = value;
    } else if (flag == "--chart") {
      o.chart = value;
    } else if (flag == "--presets") {
      o.presets = value;
    } else if (flag == "--camera") {
      const std::size_t slash = value.find('/');
      if (slash == std::string::npos)
        throw camctl::Error("--camera: expected MAKER/MODEL, got " + value);
      o.maker = value.substr(0, slash);
      o.model = value.substr(slash + 1);
    } else if (flag == "--neutral") {
      o.neutral = value;
    } else if (flag == "--seed") {
      o.seed = static_cast<std::uint32_t>(parseNumber(flag, value));
    } else if (flag == "--jpeg") {
      o.jpeg = static_cast<int>(parseNumber(flag, value));
    } else if (flag == "--shot-noise") {
      o.shotNoise = parseNumber(flag, value);
    } else if (flag == "--read-noise") {
      o.readNoise = parseNumber(flag, value);
    } else {
      throw camctl::Error("unknown option " + flag);
    }
  }
  if (o.out.empty()) throw camctl::Error("no output file (-o OUT.csv)");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parseOptions(argc, argv);
    const camctl::WhiteBalancePresets presets = camctl::WhiteBalancePresets::read(o.presets);
    camctl::CameraSequenceSettings sequence;
    sequence.frames = o.frames;
    sequence.seed = o.seed;
    sequence.jpegQuality = o.jpeg;
    sequence.shotNoise = o.shotNoise;
    sequence.readNoise = o.readNoise;
    sequence.whiteBalances =
        camctl::ColorCheckerDataset::cameraWhiteBalances(presets, o.maker, o.model, o.neutral);
    camctl::ColorCheckerDataset dataset(camctl::ColorChart::read(o.chart));
    using Sequence = camctl::CameraSettingsSequence;
    if (o.mode == "walk") {
      dataset.append("walk", Sequence::randomWalk(sequence), o.seed);
    } else if (o.mode == "effects") {
      for (Sequence::Effect effect : Sequence::kEffects) {
        dataset.append(Sequence::effectName(effect), Sequence::effectSweep(effect, sequence),
                       o.seed);
      }
    } else {
      const Sequence::Effect effect = Sequence::parseEffect(o.mode);
      dataset.append(Sequence::effectName(effect), Sequence::effectSweep(effect, sequence), o.seed);
    }
    // Write to a temporary file next to the output, rename on success.
    const std::filesystem::path out(o.out);
    const std::filesystem::path temp = out.string() + ".tmp";
    {
      std::ofstream file(temp, std::ios::binary);
      if (!file) throw camctl::Error(o.out + ": cannot write");
      dataset.writeCsv(file);
      file.close();
      if (!file) {
        std::error_code ignored;
        std::filesystem::remove(temp, ignored);
        throw camctl::Error(o.out + ": writing failed");
      }
    }
    std::filesystem::rename(temp, out);
    std::cerr << "camctl-make-colorchecker-dataset: " << dataset.frames().size() << " frames × "
              << dataset.chart().size() << " patches of " << dataset.chart().name() << " ("
              << o.maker << " " << o.model << ", " << sequence.whiteBalances.size()
              << " white balances) → " << o.out << "\n";
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "camctl-make-colorchecker-dataset: " << error.what() << "\n";
    return 2;
  }
}
