#include "camctl/sim/ToneCurve.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"

namespace camctl {

void ToneCurve::validate() const {
  const bool ok = std::isfinite(shoulder) && shoulder >= 0.0 && std::isfinite(gamma) &&
                  gamma >= 0.0 && std::isfinite(contrast) && contrast > 0.0 && pivot > 0.0 &&
                  pivot < 1.0;
  if (!ok) throw Error("tone curve: bad parameters " + describe());
}

double ToneCurve::apply(double linear) const {
  double x = std::clamp(linear, 0.0, 1.0);
  if (shoulder > 0.0) x = (1.0 + shoulder) * x / (1.0 + shoulder * x);
  double v = gamma == 0.0 ? linearToSrgb(x) : std::pow(x, 1.0 / gamma);
  v = std::clamp(v, 0.0, 1.0);
  if (contrast != 1.0 && v > 0.0 && v < 1.0) {
    const double k = std::log(0.5) / std::log(pivot);
    const double t = std::pow(v, k);
    const double a = std::pow(t, contrast);
    const double b = std::pow(1.0 - t, contrast);
    v = std::pow(a / (a + b), 1.0 / k);
  }
  return v;
}

std::string ToneCurve::describe() const {
  std::ostringstream out;
  out << "{shoulder " << shoulder << ", gamma ";
  if (gamma == 0.0) {
    out << "sRGB";
  } else {
    out << gamma;
  }
  out << ", contrast " << contrast << ", pivot " << pivot << "}";
  return out.str();
}

}  // namespace camctl
