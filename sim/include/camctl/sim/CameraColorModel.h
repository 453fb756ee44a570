#pragma once
// A synthetic video camera looking at a color chart, for the kernel and ε optimisation of
// ch. 5 §2.2 ("Evaluation": a color checker filmed while camera parameters change). It
// renders chart patches given by their reference Lab (D65) to the camera's 8-bit sRGB
// through this pipeline, per pixel and per channel (R, G, B):
//
//   scene     L = labToLinearRgb(reference Lab): the patch's linear sRGB under D65, the
//             chart's white patch at ≈ 0.9; the chart sits on a dark surround (L = 0.012)
//   exposure  s = 2^exposureStops · L                          (light on the sensor)
//   noise     s += N(0, σ²), σ² = shotNoise · s + readNoise²   (shot + read noise, per
//             pixel, fixed-seed DeterministicRandom: identical on every compiler)
//   gain      s ·= 10^(gainDb / 20), then clipped to [0, 1]    (analog gain: amplifies the
//             noise too, which is what tells it apart from exposure; ADC full scale)
//   white bal s ·= whiteBalance (per channel), clipped to [0, 1]. The multipliers are those
//             of a real camera preset relative to the preset that is neutral for the scene
//             light (WhiteBalancePreset::relativeTo, e.g. Tungsten ÷ Daylight). darktable's
//             multipliers act on the camera's raw channels; applying their ratios to linear
//             sRGB assumes raw ≈ sRGB primaries, the usual approximation of a WB error.
//   intensity c = Y + saturation · (c − Y), Y the Rec. 709 luminance, clipped to [0, 1]
//             ("color intensity" of Fig. 5 e)
//   tone      v = toneCurve(c): filmic shoulder, sRGB or power-law encoding, S-curve
//             contrast about a pivot (camctl/sim/ToneCurve.h)
//   bright    v += brightness, clipped to [0, 1]               (black level / brightness)
//   8 bit     round(255 v)
//   JPEG      JpegQuantizer(jpegQuality) on the whole chart image when jpegQuality > 0:
//             8×8 DCT quantization with 4:2:0 chroma, so patch edges bleed and ring
//
// The patch color a tracker would read is the mean over a central sampleSize² window of the
// patch. Default CameraSettings are the identity: the patch comes out as its reference
// sRGB (clamped to the gamut, rounded to 8 bit).
//
// The same pipeline films any scene (renderImage: a linear-RGB image, e.g. the marker card
// rendered by camctl-make-sample-video, ch. 5 §5), and transferSrgb() is its noiseless
// transfer for a digital sRGB color lit by `illumination` (scene linear = illumination ·
// srgbToLinear(color)): what the AR benchmarks push rendered colors through. The settings
// travel as named CSV columns (CameraSettings::csvColumns), one row per video frame.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "camctl/DeterministicRandom.h"
#include "camctl/sim/ToneCurve.h"

namespace camctl {

struct CameraSettings {
  double exposureStops = 0.0;
  double gainDb = 0.0;
  Eigen::Vector3d whiteBalance = Eigen::Vector3d::Ones();
  double saturation = 1.0;
  ToneCurve toneCurve;
  double brightness = 0.0;
  // Variance of the shot noise per unit of linear signal (≈ 1 / full-well electrons),
  // and the σ of the read noise, both in linear full-scale units before the gain.
  double shotNoise = 0.0;
  double readNoise = 0.0;
  // 0: no JPEG; 1 … 100: the JPEG quality.
  int jpegQuality = 0;

  // Throws camctl::Error naming the bad parameter.
  void validate() const;
  std::string describe() const;

  // The settings as CSV columns: exposure (stops), gain_db, wb_r, wb_g, wb_b, saturation,
  // tone_curve (a description without commas, informative only), tone_shoulder,
  // tone_gamma (0: sRGB), tone_contrast, tone_pivot, brightness, shot_noise, read_noise,
  // jpeg_quality.
  static const std::vector<std::string>& csvColumns();
  // The fields of csvColumns() for these settings; numbers round-trip exactly.
  std::vector<std::string> csvFields() const;
  // Settings from a CSV row whose columns are named by `header` (any order, other columns
  // ignored). Throws camctl::Error naming `source` and the column for a missing column,
  // a bad number or invalid settings.
  static CameraSettings fromCsv(std::span<const std::string> header,
                                std::span<const std::string> row, const std::string& source);
};

// Where the patches lie in the rendered chart image.
struct ChartLayout {
  int columns = 0;     // patches per row; 0: ⌈√(1.5 n)⌉
  int patchSize = 12;  // pixels per patch side (not a multiple of 8: JPEG blocks straddle)
  int gap = 3;         // dark surround between patches, pixels
  int sampleSize = 6;  // central window averaged per patch
};

class CameraColorModel {
 public:
  // Throws camctl::Error for a layout whose sample window does not fit in a patch.
  explicit CameraColorModel(ChartLayout layout = {});

  const ChartLayout& layout() const { return _layout; }

  // The noiseless transfer function, one color at a time, no 8-bit rounding and no JPEG:
  // reference Lab (D65) → camera sRGB in [0, 1].
  Eigen::Vector3d transfer(const Eigen::Vector3d& labD65, const CameraSettings& settings) const;
  // The same for a digital (encoded) sRGB color in [0, 1] on a surface lit so that sRGB
  // white has linear value `illumination`: processPixel(illumination · srgbToLinear(srgb)).
  Eigen::Vector3d transferSrgb(const Eigen::Vector3d& srgb, const CameraSettings& settings,
                               double illumination = 1.0) const;
  // One pixel through the pipeline up to (excluding) 8-bit rounding; `random` may be null
  // for no noise.
  Eigen::Vector3d processPixel(const Eigen::Vector3d& sceneLinear, const CameraSettings& settings,
                               DeterministicRandom* random) const;
  // The noise stage alone: s + N(0, shotNoise · s + readNoise²).
  static double addSensorNoise(double signal, const CameraSettings& settings,
                               DeterministicRandom& random);

  struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb;  // interleaved, row-major, top row first
  };
  // The full pipeline on a chart image of the given patches (row-major in the layout).
  Image renderChartImage(std::span<const Eigen::Vector3d> patchLabD65,
                         const CameraSettings& settings, std::uint32_t seed) const;
  // Mean sRGB in [0, 1] of each patch's central window.
  std::vector<Eigen::Vector3d> samplePatches(const Image& image, std::size_t patchCount) const;
  // The full pipeline (noise, gain, white balance, saturation, tone, brightness, 8 bit,
  // JPEG) on any scene: `sceneLinearRgb` holds width × height interleaved linear R, G, B,
  // top row first. Noise is drawn pixel by pixel in raster order from `seed`. Throws
  // camctl::Error for invalid settings or a buffer of the wrong size.
  Image renderImage(std::span<const float> sceneLinearRgb, int width, int height,
                    const CameraSettings& settings, std::uint32_t seed) const;
  // renderChartImage + samplePatches: the camera sRGB of each patch.
  std::vector<Eigen::Vector3d> renderPatches(std::span<const Eigen::Vector3d> patchLabD65,
                                             const CameraSettings& settings,
                                             std::uint32_t seed) const;

 private:
  int columnsFor(std::size_t patchCount) const;

  ChartLayout _layout;
};

}  // namespace camctl
