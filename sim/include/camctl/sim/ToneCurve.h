#pragma once
// The tone curve of the camera model (camctl/sim/CameraColorModel.h): maps linear sensor
// values in [0, 1] to encoded display values in [0, 1], in three stages, each the identity
// at its default so that ToneCurve{} is exactly the sRGB transfer function:
//
//  1. filmic shoulder  x → (1 + s) x / (1 + s x), s = `shoulder` ≥ 0: lifts shadows and
//     mid-tones and rolls off the highlights (f(0) = 0, f(1) = 1, f'(0) = 1 + s);
//  2. encoding         the sRGB OETF for `gamma` = 0, else the pure power x^(1/gamma);
//  3. S-curve          contrast c > 0 about the encoded pivot p ∈ (0, 1): with
//                      t = v^k, k = ln ½ / ln p (so p → ½), y = t^c / (t^c + (1 − t)^c),
//                      and back y^(1/k). c = 1 is the identity, c > 1 steepens the
//                      mid-tones and crushes shadows and highlights, c < 1 flattens.
//
// Every stage is continuous and strictly increasing on [0, 1] with fixed end points.
#include <string>

namespace camctl {

struct ToneCurve {
  // The stages' parameters, as numbered above.
  double shoulder = 0.0, gamma = 0.0, contrast = 1.0, pivot = 0.5;

  // Throws camctl::Error for a negative shoulder, negative gamma, contrast ≤ 0, pivot
  // outside (0, 1) or any non-finite parameter.
  void validate() const;
  // Linear → encoded; inputs are clamped to [0, 1].
  double apply(double linear) const;
  std::string describe() const;
};

}  // namespace camctl
