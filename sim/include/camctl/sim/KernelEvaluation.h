#pragma once
// The evaluation of ch. 5 §2.2 ("Evaluation"): how well a color transfer reconstructs
// chart colors that have no reference. For every frame of a color-checker dataset a fixed
// fraction (50 %) of the patches is drawn at random (fixed seed, a new draw per frame);
// those become references (reference Lab → the camera's Lab of the patch), the field or
// map built from them predicts the camera Lab of the remaining patches, and the frame
// score is the mean color difference (ΔE2000 and ΔE76) of these predictions to the
// camera's actual colors. Scores of the thesis' kernels use camctl::ColorField itself;
// scoreRadial() runs the same normalized RBF interpolation (eqs. 6–8, same clustering) for
// an arbitrary radial function, to compare other readings of a kernel formula.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "camctl/color/RbfKernel.h"

namespace camctl {

struct EvaluationFrame {
  std::vector<Eigen::Vector3d> referenceLab;  // the chart's reference colors (D65)
  std::vector<Eigen::Vector3d> cameraLab;     // what the camera made of them, same order
};

struct EvaluationScore {
  double deltaE2000 = 0.0;
  double deltaE76 = 0.0;
  EvaluationScore& operator+=(const EvaluationScore& other) {
    deltaE2000 += other.deltaE2000;
    deltaE76 += other.deltaE76;
    return *this;
  }
};

class KernelEvaluation {
 public:
  // φ(r) for r ≥ 0 with φ(0) = 1.
  using RadialFunction = std::function<double(double)>;

  // Throws camctl::Error for no frames, frames of different or mismatched sizes, a
  // non-finite color, or a fraction that leaves fewer than 4 references or no held-out
  // patch.
  KernelEvaluation(std::vector<EvaluationFrame> frames, double referenceFraction = 0.5,
                   std::uint32_t seed = 1, double clusterRadius = 1.0);

  std::size_t frameCount() const { return _frames.size(); }
  std::size_t patchCount() const { return _frames.front().referenceLab.size(); }
  std::span<const std::size_t> referencesOf(std::size_t frame) const {
    return _references.at(frame);
  }
  std::span<const std::size_t> heldOutOf(std::size_t frame) const { return _heldOut.at(frame); }

  // ColorFieldSettings::conditionLimit of the fields scoreKernel() builds (0: exact).
  void setConditionLimit(double limit) { _conditionLimit = limit; }
  EvaluationScore scoreKernel(std::size_t frame, const RbfKernel& kernel) const;
  EvaluationScore scoreRadial(std::size_t frame, const RadialFunction& phi) const;
  // The affine regression baseline (Appendix A) fitted in Lab to the frame's references.
  EvaluationScore scoreAffine(std::size_t frame) const;
  // No correction at all: the reference Lab as the prediction of the camera Lab.
  EvaluationScore scoreIdentity(std::size_t frame) const;

  // The mean of a per-frame score over all frames.
  EvaluationScore mean(const std::function<EvaluationScore(std::size_t)>& perFrame) const;

 private:
  EvaluationScore score(
      std::size_t frame,
      const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& predict) const;

  std::vector<EvaluationFrame> _frames;
  std::vector<std::vector<std::size_t>> _references;
  std::vector<std::vector<std::size_t>> _heldOut;
  double _clusterRadius;
  double _conditionLimit = 0.0;
};

}  // namespace camctl
