#include "camctl/sim/ColorCheckerDataset.h"

#include <algorithm>
#include <iomanip>

#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"

namespace camctl {

std::vector<WhiteBalanceChoice> ColorCheckerDataset::cameraWhiteBalances(
    const WhiteBalancePresets& presets, std::string_view maker, std::string_view model,
    std::string_view neutral) {
  const std::vector<WhiteBalancePreset> all = presets.presets(maker, model);
  if (all.empty()) {
    std::string message = "white-balance presets: no camera \"";
    message += maker;
    message += " ";
    message += model;
    message += "\"";
    throw Error(message);
  }
  const WhiteBalancePreset& reference = presets.find(maker, model, neutral, 0);
  std::vector<WhiteBalanceChoice> choices;
  for (const WhiteBalancePreset& preset : all) {
    if (preset.tuning != 0 || preset.name == reference.name) continue;
    choices.push_back({preset.name, preset.relativeTo(reference)});
  }
  std::sort(choices.begin(), choices.end(), [](const auto& a, const auto& b) {
    return a.multipliers.z() / a.multipliers.x() < b.multipliers.z() / b.multipliers.x();
  });
  choices.insert(choices.begin(), WhiteBalanceChoice{reference.name, Eigen::Vector3d::Ones()});
  return choices;
}

ColorCheckerDataset::ColorCheckerDataset(ColorChart chart, CameraColorModel model)
    : _chart(std::move(chart)), _model(model) {
  if (_chart.size() == 0) throw Error("color-checker dataset: the chart has no patches");
}

void ColorCheckerDataset::append(std::string_view sequence, std::span<const CameraFrame> frames,
                                 std::uint32_t seed) {
  std::vector<Eigen::Vector3d> labs;
  for (const ChartPatch& patch : _chart.patches()) labs.push_back(patch.labD65);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    ColorCheckerFrame frame;
    frame.sequence = sequence;
    frame.camera = frames[i];
    frame.cameraSrgb = _model.renderPatches(labs, frames[i].settings,
                                            seed + static_cast<std::uint32_t>(_frames.size()));
    _frames.push_back(std::move(frame));
  }
}

std::vector<EvaluationFrame> ColorCheckerDataset::evaluationFrames() const {
  std::vector<EvaluationFrame> result;
  result.reserve(_frames.size());
  for (const ColorCheckerFrame& frame : _frames) {
    EvaluationFrame data;
    for (std::size_t i = 0; i < _chart.size(); ++i) {
      data.referenceLab.push_back(_chart.patch(i).labD65);
      data.cameraLab.push_back(srgbToLab(frame.cameraSrgb[i]));
    }
    result.push_back(std::move(data));
  }
  return result;
}

void ColorCheckerDataset::writeCsv(std::ostream& out) const {
  out << "frame,sequence,patch,ref_L,ref_a,ref_b,cam_R,cam_G,cam_B,cam_L,cam_a,cam_b,"
         "exposure_ev,gain_db,wb_r,wb_g,wb_b,saturation,contrast,pivot,shoulder,gamma,"
         "brightness,shot_noise,read_noise,jpeg_quality,white_balance\n";
  out << std::setprecision(6);
  for (std::size_t f = 0; f < _frames.size(); ++f) {
    const ColorCheckerFrame& frame = _frames[f];
    const CameraSettings& s = frame.camera.settings;
    for (std::size_t i = 0; i < _chart.size(); ++i) {
      const Eigen::Vector3d& ref = _chart.patch(i).labD65;
      const Eigen::Vector3d& rgb = frame.cameraSrgb[i];
      const Eigen::Vector3d lab = srgbToLab(rgb);
      out << f << ',' << frame.sequence << ',' << _chart.patch(i).id << ',' << ref.x() << ','
          << ref.y() << ',' << ref.z() << ',' << rgb.x() << ',' << rgb.y() << ',' << rgb.z() << ','
          << lab.x() << ',' << lab.y() << ',' << lab.z() << ',' << s.exposureStops << ','
          << s.gainDb << ',' << s.whiteBalance.x() << ',' << s.whiteBalance.y() << ','
          << s.whiteBalance.z() << ',' << s.saturation << ',' << s.toneCurve.contrast << ','
          << s.toneCurve.pivot << ',' << s.toneCurve.shoulder << ',' << s.toneCurve.gamma << ','
          << s.brightness << ',' << s.shotNoise << ',' << s.readNoise << ',' << s.jpegQuality << ','
          << '"' << frame.camera.whiteBalanceName << '"' << '\n';
    }
  }
}

}  // namespace camctl
