#include "camctl/color/RbfKernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "camctl/Error.h"

using camctl::RbfKernel;

namespace {

const RbfKernel kTable1Kernels[] = {RbfKernel::shepard(), RbfKernel::gaussian(),
                                    RbfKernel::inverseQuadric()};

// Distance where φ falls to one half, by bisection.
double halfMaximumDistance(const RbfKernel& kernel) {
  double low = 0.0, high = 1000.0;
  for (int i = 0; i < 200; ++i) {
    const double middle = 0.5 * (low + high);
    (kernel(middle) > 0.5 ? low : high) = middle;
  }
  return low;
}

}  // namespace

TEST(RbfKernel, EveryKernelPeaksAtOneAndDecaysMonotonically) {
  for (const RbfKernel& kernel : kTable1Kernels) {
    SCOPED_TRACE(kernel.describe());
    EXPECT_DOUBLE_EQ(kernel(0.0), 1.0);
    double previous = kernel(0.0);
    for (double r = 0.05; r <= 300.0; r += 0.05) {
      const double value = kernel(r);
      EXPECT_LT(value, previous) << "r = " << r;
      EXPECT_GT(value, 0.0) << "r = " << r;
      previous = value;
    }
  }
}

TEST(RbfKernel, FormulasOfEquations9To11) {
  const double eps = 2.5;
  // eq. 9: (1 + r)^-ε.
  EXPECT_NEAR(RbfKernel::shepard(eps)(1.0), std::pow(2.0, -eps), 1e-15);
  EXPECT_NEAR(RbfKernel::shepard(eps)(3.0), std::pow(4.0, -eps), 1e-15);
  // eq. 10 in its decaying form exp(-(ε r)²): 1/e at r = 1/ε.
  EXPECT_NEAR(RbfKernel::gaussian(eps)(1.0 / eps), std::exp(-1.0), 1e-15);
  // eq. 11: (1 − α)/(1 + (ε r)²) + α: halfway between 1 and α at r = 1/ε, α at infinity.
  const RbfKernel quadric = RbfKernel::inverseQuadric(eps);
  EXPECT_DOUBLE_EQ(quadric.alpha(), 0.01);
  EXPECT_NEAR(quadric(1.0 / eps), 0.99 / 2.0 + 0.01, 1e-15);
  EXPECT_NEAR(quadric(1e9), 0.01, 1e-12);
  EXPECT_GT(quadric(1e3), 0.01);
}

TEST(RbfKernel, ShapesDifferAtTheOrigin) {
  // The Gaussian starts flat ("a smooth falloff", ch. 5 §2.2); the adapted Shepard starts
  // with slope −ε.
  const double h = 1e-6;
  const RbfKernel gaussian = RbfKernel::gaussian(1.0);
  EXPECT_NEAR((gaussian(h) - gaussian(0.0)) / h, 0.0, 1e-5);
  const RbfKernel shepard = RbfKernel::shepard(3.0);
  EXPECT_NEAR((shepard(h) - shepard(0.0)) / h, -3.0, 1e-4);
  // The Gaussian decays faster than any power: below the Shepard far out.
  EXPECT_LT(RbfKernel::gaussian()(100.0), RbfKernel::shepard()(100.0));
}

TEST(RbfKernel, Table1OptimaOrderTheSpreadsAsFigure4) {
  // Fig. 4 b): Shepard narrowest, inverse quadric widest, Gaussian in between.
  const double shepard = halfMaximumDistance(RbfKernel::shepard());
  const double gaussian = halfMaximumDistance(RbfKernel::gaussian());
  const double quadric = halfMaximumDistance(RbfKernel::inverseQuadric());
  EXPECT_NEAR(shepard, 0.200, 1e-3);
  EXPECT_NEAR(gaussian, std::sqrt(std::log(2.0)) / RbfKernel::kGaussianEpsilon, 1e-9);
  EXPECT_LT(shepard, gaussian);
  EXPECT_LT(gaussian, quadric);
}

TEST(RbfKernel, LargerEpsilonNarrowsEveryKernel) {
  for (RbfKernel::Shape shape :
       {RbfKernel::Shape::Shepard, RbfKernel::Shape::Gaussian, RbfKernel::Shape::InverseQuadric}) {
    const RbfKernel narrow(shape, 2.0), wide(shape, 0.5);
    EXPECT_LT(narrow(3.0), wide(3.0)) << RbfKernel::shapeName(shape);
  }
}

TEST(RbfKernel, RejectsBadParameters) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double eps : {0.0, -1.0, nan, inf}) {
    EXPECT_THROW(RbfKernel::shepard(eps), camctl::Error) << eps;
    EXPECT_THROW(RbfKernel::gaussian(eps), camctl::Error) << eps;
    EXPECT_THROW(RbfKernel::inverseQuadric(eps), camctl::Error) << eps;
  }
  EXPECT_THROW(RbfKernel::inverseQuadric(0.1, 1.0), camctl::Error);
  EXPECT_THROW(RbfKernel::inverseQuadric(0.1, -0.01), camctl::Error);
  try {
    RbfKernel::gaussian(-2.0);
    FAIL();
  } catch (const camctl::Error& error) {
    EXPECT_NE(std::string(error.what()).find("epsilon"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("gaussian"), std::string::npos) << error.what();
  }
}

TEST(RbfKernel, NamesRoundTrip) {
  for (RbfKernel::Shape shape :
       {RbfKernel::Shape::Shepard, RbfKernel::Shape::Gaussian, RbfKernel::Shape::InverseQuadric}) {
    EXPECT_EQ(RbfKernel::parseShape(RbfKernel::shapeName(shape)), shape);
    EXPECT_EQ(RbfKernel::withDefaultEpsilon(shape).shape(), shape);
  }
  EXPECT_EQ(RbfKernel(), RbfKernel::shepard());
  EXPECT_DOUBLE_EQ(RbfKernel().epsilon(), 3.7975);
  EXPECT_THROW(RbfKernel::parseShape("gauss"), camctl::Error);
}
