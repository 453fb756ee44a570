#pragma once
// CIE color differences between two L*a*b* colors (ch. 5 §2: "CIE DE76, DE94, and
// DE2000"; the field itself uses DE76, the Euclidean distance, as the thesis does).
#include <Eigen/Core>

namespace camctl {

// CIE 1976: Euclidean distance in L*a*b*.
double deltaE76(const Eigen::Vector3d& lab1, const Eigen::Vector3d& lab2);

// Application weights of CIE 1994 (kL, K1, K2; kC = kH = 1).
struct DeltaE94Weights {
  double kL = 1.0;
  double k1 = 0.045;
  double k2 = 0.015;
  static DeltaE94Weights graphicArts() { return {}; }
  static DeltaE94Weights textiles() { return {2.0, 0.048, 0.014}; }
};

// CIE 1994. Not symmetric: the chroma weights use the chroma of `reference`.
double deltaE94(const Eigen::Vector3d& reference, const Eigen::Vector3d& sample,
                const DeltaE94Weights& weights = {});

// CIEDE2000 with the parametric factors kL, kC, kH (all 1 for the reference conditions),
// following Sharma, Wu & Dalal, "The CIEDE2000 color-difference formula: implementation
// notes, supplementary test data, and mathematical observations" (2005).
double deltaE2000(const Eigen::Vector3d& lab1, const Eigen::Vector3d& lab2, double kL = 1.0,
                  double kC = 1.0, double kH = 1.0);

}  // namespace camctl
