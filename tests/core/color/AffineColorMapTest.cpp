#include "camctl/color/AffineColorMap.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include <Eigen/QR>

#include "ColorTestData.h"
#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"

using camctl::AffineColorMap;
using camctl::ColorCorrespondence;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

Matrix3d knownMatrix() {
  Matrix3d a;
  a << 1.1, 0.05, -0.02, 0.03, 0.9, 0.1, -0.04, 0.08, 1.2;
  return a;
}

std::vector<ColorCorrespondence> mappedBy(const Matrix3d& a, const Vector3d& t,
                                          const std::vector<Vector3d>& sources) {
  std::vector<ColorCorrespondence> pairs;
  for (const Vector3d& c : sources) pairs.push_back({c, a * c + t});
  return pairs;
}

}  // namespace

TEST(AffineColorMap, RecoversAKnownAffineMapExactly) {
  const Matrix3d a = knownMatrix();
  const Vector3d t(2.0, -3.0, 5.0);
  for (std::size_t count : {4u, 10u, 200u}) {
    const auto pairs = mappedBy(a, t, camctl::test::randomLabColors(count, 40 + count));
    const AffineColorMap map = AffineColorMap::fit(pairs);
    EXPECT_LT((map.matrix() - a).cwiseAbs().maxCoeff(), 1e-10) << count;
    EXPECT_LT((map.translation() - t).cwiseAbs().maxCoeff(), 1e-8) << count;
    EXPECT_EQ(map.augmented().leftCols<3>(), map.matrix());
    EXPECT_EQ(map.augmented().col(3), map.translation());
    for (const ColorCorrespondence& pair : pairs) {
      EXPECT_LT((map.apply(pair.source) - pair.target).norm(), 1e-9);
    }
  }
}

TEST(AffineColorMap, IsTheLeastSquaresOptimumUnderNoise) {
  std::mt19937 random(50);
  std::normal_distribution<double> noise(0.0, 2.0);
  const auto sources = camctl::test::randomLabColors(60, 51);
  std::vector<Vector3d> targets;
  for (const Vector3d& c : sources) {
    targets.push_back(knownMatrix() * c + Vector3d(1, 2, 3) +
                      Vector3d(noise(random), noise(random), noise(random)));
  }
  const AffineColorMap map = AffineColorMap::fit(sources, targets);

  // Same answer as a generic least-squares solve of [c_i 1] X = d_i.
  Eigen::MatrixXd design(sources.size(), 4), rhs(sources.size(), 3);
  for (std::size_t i = 0; i < sources.size(); ++i) {
    design.row(i) << sources[i].transpose(), 1.0;
    rhs.row(i) = targets[i].transpose();
  }
  const Eigen::MatrixXd x = design.colPivHouseholderQr().solve(rhs);  // 4×3
  EXPECT_LT((map.augmented() - x.transpose()).cwiseAbs().maxCoeff(), 1e-9);

  // Normal equations of Appendix A: Σ e_i = 0 (eq. 4) and Σ e_i c_iᵀ = 0 (eq. 10).
  Vector3d errorSum = Vector3d::Zero();
  Matrix3d errorMoment = Matrix3d::Zero();
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const Vector3d e = map.applyInSpace(sources[i]) - targets[i];
    errorSum += e;
    errorMoment += e * sources[i].transpose();
  }
  EXPECT_LT(errorSum.norm(), 1e-8);
  EXPECT_LT(errorMoment.norm(), 1e-6);

  // Every perturbation of A or t raises the energy of eq. 1.
  const double optimum = map.energy(sources, targets);
  std::normal_distribution<double> step(0.0, 1e-3);
  for (int k = 0; k < 50; ++k) {
    Matrix3d a = map.matrix();
    Vector3d t = map.translation();
    for (int i = 0; i < 9; ++i) a.data()[i] += step(random);
    for (int i = 0; i < 3; ++i) t[i] += step(random);
    EXPECT_GT(AffineColorMap(a, t).energy(sources, targets), optimum);
  }
}

TEST(AffineColorMap, FitsInLinearRgbToo) {
  const Matrix3d a = knownMatrix() * 0.8;
  const Vector3d t(0.01, 0.02, -0.01);
  std::vector<ColorCorrespondence> pairs;
  for (const Vector3d& lab : camctl::test::randomLabColors(20, 60)) {
    const Vector3d rgb = camctl::labToLinearRgb(lab);
    pairs.push_back({lab, camctl::linearRgbToLab(a * rgb + t)});
  }
  const AffineColorMap map = AffineColorMap::fit(pairs, AffineColorMap::Space::LinearRgb);
  EXPECT_EQ(map.space(), AffineColorMap::Space::LinearRgb);
  EXPECT_LT((map.matrix() - a).cwiseAbs().maxCoeff(), 1e-9);
  for (const ColorCorrespondence& pair : pairs) {
    EXPECT_LT((map.apply(pair.source) - pair.target).norm(), 1e-7);
  }
  // The same pairs are not affine in Lab: the Lab fit leaves residuals.
  const AffineColorMap labMap = AffineColorMap::fit(pairs);
  double worst = 0.0;
  for (const ColorCorrespondence& pair : pairs) {
    worst = std::max(worst, (labMap.apply(pair.source) - pair.target).norm());
  }
  EXPECT_GT(worst, 0.1);
}

TEST(AffineColorMap, RejectsTooFewCoplanarOrBadPairs) {
  const auto expectError = [](auto&& fit, const std::string& fragment) {
    try {
      fit();
      ADD_FAILURE() << "no error; expected one mentioning '" << fragment << "'";
    } catch (const camctl::Error& error) {
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
    }
  };
  const auto pairs =
      mappedBy(knownMatrix(), Vector3d::Zero(), camctl::test::randomLabColors(8, 70));
  expectError([] { AffineColorMap::fit(std::vector<ColorCorrespondence>{}); }, "empty");
  expectError([&] { AffineColorMap::fit(std::span(pairs).first(3)); }, "at least 4");
  std::vector<ColorCorrespondence> coplanar;
  for (int i = 0; i < 10; ++i) coplanar.push_back({{50, 3.0 * i, 7.0 * (i % 3)}, {50, 0, 0}});
  expectError([&] { AffineColorMap::fit(coplanar); }, "coplanar");
  std::vector<ColorCorrespondence> withNan = pairs;
  withNan[5].source.y() = std::numeric_limits<double>::quiet_NaN();
  expectError([&] { AffineColorMap::fit(withNan); }, "correspondence 5");
  const std::vector<Vector3d> four = camctl::test::randomLabColors(4, 71);
  const std::vector<Vector3d> five = camctl::test::randomLabColors(5, 72);
  expectError([&] { AffineColorMap::fit(four, five); }, "mismatched sizes");
  expectError([&] { AffineColorMap().energy(four, five); }, "mismatched sizes");

  // tryFit reports the same cases without throwing.
  EXPECT_FALSE(AffineColorMap::tryFit(four, five));
  EXPECT_FALSE(AffineColorMap::tryFit(std::span(four).first(3), std::span(five).first(3)));
  std::vector<Vector3d> flat = {{50, 0, 0}, {50, 1, 0}, {50, 0, 1}, {50, 1, 1}};
  EXPECT_FALSE(AffineColorMap::tryFit(flat, four));
  EXPECT_TRUE(AffineColorMap::tryFit(four, std::span(five).first(4)));
}

TEST(AffineColorMap, AppliesToImages) {
  const AffineColorMap identity;
  std::vector<float> rgb = {0.1f, 0.5f, 0.9f, 0.3f, 0.3f, 0.3f};
  std::vector<float> out(rgb.size());
  identity.applyToSrgb(rgb, out, 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) EXPECT_NEAR(out[i], rgb[i], 1e-6);
  // A linear-RGB gain of 0.5 halves linear light.
  const AffineColorMap gain(Matrix3d::Identity() * 0.5, Vector3d::Zero(),
                            AffineColorMap::Space::LinearRgb);
  gain.applyToSrgb(rgb, out, 3, 1);
  EXPECT_NEAR(out[3], camctl::linearToSrgb(0.5 * camctl::srgbToLinear(0.3)), 1e-6);
  std::vector<float> wrong(4);
  EXPECT_THROW(gain.applyToSrgb(rgb, wrong, 3), camctl::Error);
}
