#pragma once
// A synthetic "filmed color checker" dataset (ch. 5 §2.2 "Evaluation"): the patches of a
// real chart (ColorChart, from argyll-ref) rendered by the CameraColorModel under a
// sequence of camera settings (CameraSettingsSequence) with the white-balance presets of
// a real camera (WhiteBalancePresets, from darktable). Used by the dataset tool
// (tools/make-colorchecker-dataset) and the ε benchmark (bench/color-epsilon).
#include <cstdint>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "camctl/sim/CameraColorModel.h"
#include "camctl/sim/CameraSettingsSequence.h"
#include "camctl/sim/ColorChart.h"
#include "camctl/sim/KernelEvaluation.h"
#include "camctl/sim/WhiteBalancePresets.h"

namespace camctl {

struct ColorCheckerFrame {
  std::string sequence;  // "walk" or the effect's name
  CameraFrame camera;
  std::vector<Eigen::Vector3d> cameraSrgb;  // per patch, chart order, in [0, 1]
};

class ColorCheckerDataset {
 public:
  // The tuning-0 presets of one camera relative to its `neutral` preset (the scene light),
  // the neutral one first, the others ordered from warm to cool (blue/red ratio). Throws
  // camctl::Error for an unknown camera or a camera without the neutral preset.
  static std::vector<WhiteBalanceChoice> cameraWhiteBalances(const WhiteBalancePresets& presets,
                                                             std::string_view maker,
                                                             std::string_view model,
                                                             std::string_view neutral = "Daylight");

  ColorCheckerDataset(ColorChart chart, CameraColorModel model = CameraColorModel{});

  // Renders the frames and appends them; frame i gets the noise seed `seed + index`.
  void append(std::string_view sequence, std::span<const CameraFrame> frames, std::uint32_t seed);

  const ColorChart& chart() const { return _chart; }
  std::span<const ColorCheckerFrame> frames() const { return _frames; }
  // One EvaluationFrame per frame: the chart's D65 Lab and the camera's Lab (sRGB → Lab).
  std::vector<EvaluationFrame> evaluationFrames() const;
  // One row per frame and patch: frame, sequence, patch id, reference Lab (D65), camera
  // sRGB, camera Lab, then the frame's settings (exposure … white-balance name).
  void writeCsv(std::ostream& out) const;

 private:
  ColorChart _chart;
  CameraColorModel _model;
  std::vector<ColorCheckerFrame> _frames;
};

}  // namespace camctl
