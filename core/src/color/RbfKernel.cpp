#include "camctl/color/RbfKernel.h"

#include <sstream>

#include "camctl/Error.h"

namespace camctl {

RbfKernel::RbfKernel(Shape shape, double epsilon, double alpha)
    : _shape(shape), _epsilon(epsilon), _alpha(alpha) {
  if (!std::isfinite(epsilon) || epsilon <= 0.0) {
    std::ostringstream message;
    message << "RBF kernel '" << shapeName(shape) << "': epsilon must be a finite value > 0, got "
            << epsilon;
    throw Error(message.str());
  }
  if (!std::isfinite(alpha) || alpha < 0.0 || alpha >= 1.0) {
    std::ostringstream message;
    message << "RBF kernel '" << shapeName(shape) << "': alpha must lie in [0, 1), got " << alpha;
    throw Error(message.str());
  }
}

RbfKernel RbfKernel::shepard(double epsilon) {
  return {Shape::Shepard, epsilon};
}

RbfKernel RbfKernel::gaussian(double epsilon) {
  return {Shape::Gaussian, epsilon};
}

RbfKernel RbfKernel::inverseQuadric(double epsilon, double alpha) {
  return {Shape::InverseQuadric, epsilon, alpha};
}

RbfKernel RbfKernel::withDefaultEpsilon(Shape shape) {
  switch (shape) {
    case Shape::Shepard:
      return shepard();
    case Shape::Gaussian:
      return gaussian();
    case Shape::InverseQuadric:
      return inverseQuadric();
  }
  return {};
}

RbfKernel::Shape RbfKernel::parseShape(std::string_view name) {
  if (name == "shepard") return Shape::Shepard;
  if (name == "gaussian") return Shape::Gaussian;
  if (name == "invquadric") return Shape::InverseQuadric;
  throw Error("unknown RBF kernel '" + std::string(name) +
              "' (expected shepard, gaussian or invquadric)");
}

std::string_view RbfKernel::shapeName(Shape shape) {
  switch (shape) {
    case Shape::Shepard:
      return "shepard";
    case Shape::Gaussian:
      return "gaussian";
    case Shape::InverseQuadric:
      return "invquadric";
  }
  return "unknown";
}

std::string RbfKernel::describe() const {
  std::ostringstream text;
  text << shapeName(_shape) << " (epsilon " << _epsilon;
  if (_shape == Shape::InverseQuadric) text << ", alpha " << _alpha;
  text << ")";
  return text.str();
}

}  // namespace camctl
