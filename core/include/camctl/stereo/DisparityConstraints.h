#pragma once
// The closed-form constraints on (b, c_cvg) of thesis ch. 4 §3.1/§3.2, as plain
// formulas on disparities d_i (what eq. 5 makes of the target depths z_i) and scene
// depths c_i. They do not validate: solveStereo checks its inputs and the results.

namespace camctl {

// ch. 4 eq. 20, maximum disparity constraint: the b that maps scene depth c2 to
// disparity d2 for a given convergence c_cvg.
double interaxialForMaximumDisparity(double focalLength, double d2, double c2, double convergence);
// ch. 4 eq. 22 (= eq. 28), minimum disparity constraint: the c_cvg that, together with
// eq. 20, also maps c1 to d1.
double convergenceForMinimumDisparity(double c1, double c2, double d1, double d2);
// ch. 4 eq. 29: b of the exact mapping [c1, c2] -> [d1, d2], independent of c_cvg.
double interaxialForDisparityRange(double focalLength, double c1, double c2, double d1, double d2);

}  // namespace camctl
