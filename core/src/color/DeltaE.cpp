#include "camctl/color/DeltaE.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace camctl {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

double hypot2(double a, double b) {
  return std::sqrt(a * a + b * b);
}

// Hue angle in degrees, [0, 360); 0 for a neutral color (Sharma et al. eq. 4).
double hueDegrees(double a, double b) {
  if (a == 0.0 && b == 0.0) return 0.0;
  const double h = std::atan2(b, a) / kDegree;
  return h < 0.0 ? h + 360.0 : h;
}

}  // namespace

double deltaE76(const Eigen::Vector3d& lab1, const Eigen::Vector3d& lab2) {
  return (lab1 - lab2).norm();
}

double deltaE94(const Eigen::Vector3d& reference, const Eigen::Vector3d& sample,
                const DeltaE94Weights& weights) {
  const double dL = reference.x() - sample.x();
  const double c1 = hypot2(reference.y(), reference.z());
  const double c2 = hypot2(sample.y(), sample.z());
  const double dC = c1 - c2;
  const double da = reference.y() - sample.y();
  const double db = reference.z() - sample.z();
  // ΔH² = Δa² + Δb² − ΔC², clamped against rounding below zero.
  const double dH2 = std::max(0.0, da * da + db * db - dC * dC);
  const double sC = 1.0 + weights.k1 * c1;
  const double sH = 1.0 + weights.k2 * c1;
  const double l = dL / weights.kL;
  const double c = dC / sC;
  return std::sqrt(l * l + c * c + dH2 / (sH * sH));
}

double deltaE2000(const Eigen::Vector3d& lab1, const Eigen::Vector3d& lab2, double kL, double kC,
                  double kH) {
  const double L1 = lab1.x(), a1 = lab1.y(), b1 = lab1.z();
  const double L2 = lab2.x(), a2 = lab2.y(), b2 = lab2.z();

  // Sharma et al. eqs. 2–5: a' rescaled by the mean chroma, C', h'.
  const double cMean = 0.5 * (hypot2(a1, b1) + hypot2(a2, b2));
  const double cMean7 = std::pow(cMean, 7.0);
  const double g = 0.5 * (1.0 - std::sqrt(cMean7 / (cMean7 + std::pow(25.0, 7.0))));
  const double a1p = (1.0 + g) * a1;
  const double a2p = (1.0 + g) * a2;
  const double c1p = hypot2(a1p, b1);
  const double c2p = hypot2(a2p, b2);
  const double h1p = hueDegrees(a1p, b1);
  const double h2p = hueDegrees(a2p, b2);

  // Eqs. 8–10: differences; the hue difference takes the short way round.
  const double dLp = L2 - L1;
  const double dCp = c2p - c1p;
  double dhp = 0.0;
  if (c1p * c2p != 0.0) {
    dhp = h2p - h1p;
    if (dhp > 180.0) {
      dhp -= 360.0;
    } else if (dhp < -180.0) {
      dhp += 360.0;
    }
  }
  const double dHp = 2.0 * std::sqrt(c1p * c2p) * std::sin(0.5 * dhp * kDegree);

  // Eqs. 12–14: means; the mean hue of a neutral pair is the plain sum.
  const double lMean = 0.5 * (L1 + L2);
  const double cpMean = 0.5 * (c1p + c2p);
  double hpMean = h1p + h2p;
  if (c1p * c2p != 0.0) {
    if (std::abs(h1p - h2p) <= 180.0) {
      hpMean *= 0.5;
    } else if (hpMean < 360.0) {
      hpMean = 0.5 * (hpMean + 360.0);
    } else {
      hpMean = 0.5 * (hpMean - 360.0);
    }
  }

  // Eqs. 15–21: weighting functions and the rotation term.
  const double t = 1.0 - 0.17 * std::cos((hpMean - 30.0) * kDegree) +
                   0.24 * std::cos(2.0 * hpMean * kDegree) +
                   0.32 * std::cos((3.0 * hpMean + 6.0) * kDegree) -
                   0.20 * std::cos((4.0 * hpMean - 63.0) * kDegree);
  const double dTheta = 30.0 * std::exp(-std::pow((hpMean - 275.0) / 25.0, 2.0));
  const double cpMean7 = std::pow(cpMean, 7.0);
  const double rC = 2.0 * std::sqrt(cpMean7 / (cpMean7 + std::pow(25.0, 7.0)));
  const double l50 = (lMean - 50.0) * (lMean - 50.0);
  const double sL = 1.0 + 0.015 * l50 / std::sqrt(20.0 + l50);
  const double sC = 1.0 + 0.045 * cpMean;
  const double sH = 1.0 + 0.015 * cpMean * t;
  const double rT = -std::sin(2.0 * dTheta * kDegree) * rC;

  const double l = dLp / (kL * sL);
  const double c = dCp / (kC * sC);
  const double h = dHp / (kH * sH);
  return std::sqrt(l * l + c * c + h * h + rT * c * h);
}

}  // namespace camctl
