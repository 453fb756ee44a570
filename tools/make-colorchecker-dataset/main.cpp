// camctl-make-colorchecker-dataset: writes a CSV of color-checker frames rendered by
// camctl's camera model under changing camera parameters (thesis ch. 5 §2.2). See
// README.md in this folder for the model and the columns.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "camctl/AtomicOutput.h"
#include "camctl/Error.h"
#include "camctl/sim/ColorCheckerDataset.h"
#include "common/CliApp.h"
#include "common/RunTool.h"
#include "common/ValueParsers.h"

namespace {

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

// Returns nullopt for --help (printed).
std::optional<Options> parseOptions(int argc, char** argv) {
  Options o;
  using camctl::cli::CliApp;
  CliApp app("camctl-make-colorchecker-dataset",
             "Writes a CSV of color-checker frames rendered by camctl's camera model under "
             "changing camera parameters (thesis ch. 5 §2.2).");
  CliApp::addText(app, "-o,--out", o.out, "the CSV to write (needed)")->type_name("OUT.csv");
  CliApp::addValue(app, "--frames", CliApp::integer(o.frames, 1, 1000000),
                   "frames (per sweep with --mode effects; default 200)")
      ->type_name("N");
  app.add_option("--mode", o.mode,
                 "walk: one smooth random walk of all parameters (default); effects: the six "
                 "single-effect sweeps of thesis Fig. 5, N frames each; EFFECT: one sweep, "
                 "brightness contrast exposure gain saturation whitebalance")
      ->type_name("walk|effects|EFFECT");
  app.add_option("--chart", o.chart, "the chart's reference values")->type_name("FILE.cie|.ti2");
  app.add_option("--presets", o.presets, "darktable's white-balance presets")
      ->type_name("wb_presets.json");
  CliApp::addValue(app, "--camera", CliApp::makerModel(o.maker, o.model),
                   "the camera of the presets (default Canon/EOS 5D Mark II)")
      ->type_name("MAKER/MODEL");
  app.add_option("--neutral", o.neutral, "the neutral preset (default Daylight)")
      ->type_name("PRESET");
  CliApp::addValue(app, "--seed", CliApp::integer(o.seed, 0, 0xffffffffLL),
                   "random seed (default 1)")
      ->type_name("S");
  CliApp::addValue(app, "--jpeg", CliApp::integer(o.jpeg, 0, 100), "JPEG quality (default 85)")
      ->type_name("Q");
  CliApp::addValue(app, "--shot-noise", CliApp::number(o.shotNoise),
                   "shot-noise variance (default 2e-4)")
      ->type_name("V");
  CliApp::addValue(app, "--read-noise", CliApp::number(o.readNoise),
                   "read-noise deviation (default 2e-3)")
      ->type_name("S");
  if (!app.parseOrPrintHelp(argc, argv)) return std::nullopt;
  if (o.out.empty()) throw camctl::Error("no output file (-o OUT.csv)");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  return camctl::cli::runTool("camctl-make-colorchecker-dataset", [&] {
    const std::optional<Options> parsed = parseOptions(argc, argv);
    if (!parsed) return 0;
    const Options& o = *parsed;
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
    camctl::AtomicOutput out(o.out);
    for (const std::string& input : {o.chart, o.presets}) out.refuseInput(input);
    std::ostringstream csv;
    dataset.writeCsv(csv);
    out.write(csv.str());
    out.commit();
    std::cerr << "camctl-make-colorchecker-dataset: " << dataset.frames().size() << " frames × "
              << dataset.chart().size() << " patches of " << dataset.chart().name() << " ("
              << o.maker << " " << o.model << ", " << sequence.whiteBalances.size()
              << " white balances) → " << o.out << "\n";
    return 0;
  });
}
