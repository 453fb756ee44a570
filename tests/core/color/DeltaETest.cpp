#include "camctl/color/DeltaE.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using Eigen::Vector3d;

namespace {

struct Ciede2000Pair {
  Vector3d lab1;
  Vector3d lab2;
  double deltaE;
};

// G. Sharma, W. Wu, E. N. Dalal, "The CIEDE2000 color-difference formula: implementation
// notes, supplementary test data, and mathematical observations", Color Research &
// Application 30(1), 2005, Table 1: the 34 published test pairs and their ΔE00.
const std::array<Ciede2000Pair, 34> kSharmaPairs = {{
    {{50.0000, 2.6772, -79.7751}, {50.0000, 0.0000, -82.7485}, 2.0425},
    {{50.0000, 3.1571, -77.2803}, {50.0000, 0.0000, -82.7485}, 2.8615},
    {{50.0000, 2.8361, -74.0200}, {50.0000, 0.0000, -82.7485}, 3.4412},
    {{50.0000, -1.3802, -84.2814}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, -1.1848, -84.8006}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, -0.9009, -85.5211}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, 0.0000, 0.0000}, {50.0000, -1.0000, 2.0000}, 2.3669},
    {{50.0000, -1.0000, 2.0000}, {50.0000, 0.0000, 0.0000}, 2.3669},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0009}, 7.1792},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0010}, 7.1792},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0011}, 7.2195},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0012}, 7.2195},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0009, -2.4900}, 4.8045},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0010, -2.4900}, 4.8045},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0011, -2.4900}, 4.7461},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 0.0000, -2.5000}, 4.3065},
    {{50.0000, 2.5000, 0.0000}, {73.0000, 25.0000, -18.0000}, 27.1492},
    {{50.0000, 2.5000, 0.0000}, {61.0000, -5.0000, 29.0000}, 22.8977},
    {{50.0000, 2.5000, 0.0000}, {56.0000, -27.0000, -3.0000}, 31.9030},
    {{50.0000, 2.5000, 0.0000}, {58.0000, 24.0000, 15.0000}, 19.4535},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.1736, 0.5854}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.2972, 0.0000}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 1.8634, 0.5757}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.2592, 0.3350}, 1.0000},
    {{60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}, 1.2644},
    {{63.0109, -31.0961, -5.8663}, {62.8187, -29.7946, -4.0864}, 1.2630},
    {{61.2901, 3.7196, -5.3901}, {61.4292, 2.2480, -4.9620}, 1.8731},
    {{35.0831, -44.1164, 3.7933}, {35.0232, -40.0716, 1.5901}, 1.8645},
    {{22.7233, 20.0904, -46.6940}, {23.0331, 14.9730, -42.5619}, 2.0373},
    {{36.4612, 47.8580, 18.3852}, {36.2715, 50.5065, 21.2231}, 1.4146},
    {{90.8027, -2.0831, 1.4410}, {91.1528, -1.6435, 0.0447}, 1.4441},
    {{90.9257, -0.5406, -0.9208}, {88.6381, -0.8985, -0.7239}, 1.5381},
    {{6.7747, -0.2908, -2.4247}, {5.8714, -0.0985, -2.2286}, 0.6377},
    {{2.0776, 0.0795, -1.1350}, {0.9033, -0.0636, -0.5514}, 0.9082},
}};

}  // namespace

TEST(DeltaE, Ciede2000MatchesSharmaWuDalalTestData) {
  for (std::size_t i = 0; i < kSharmaPairs.size(); ++i) {
    const Ciede2000Pair& pair = kSharmaPairs[i];
    // The published values are rounded to 4 decimals.
    EXPECT_NEAR(camctl::deltaE2000(pair.lab1, pair.lab2), pair.deltaE, 1e-4) << "pair " << i + 1;
    EXPECT_NEAR(camctl::deltaE2000(pair.lab2, pair.lab1), pair.deltaE, 1e-4) << "pair " << i + 1;
  }
}

TEST(DeltaE, Ciede2000IsZeroOnlyForEqualColors) {
  EXPECT_DOUBLE_EQ(camctl::deltaE2000({50, 10, -20}, {50, 10, -20}), 0.0);
  EXPECT_DOUBLE_EQ(camctl::deltaE2000({0, 0, 0}, {0, 0, 0}), 0.0);
  EXPECT_GT(camctl::deltaE2000({50, 10, -20}, {50, 10, -20.01}), 0.0);
  // Lightness-only difference at L* = 50: S_L = 1, so ΔE00 = ΔL*.
  EXPECT_NEAR(camctl::deltaE2000({49, 0, 0}, {51, 0, 0}), 2.0, 1e-12);
}

TEST(DeltaE, Cie76IsEuclidean) {
  EXPECT_DOUBLE_EQ(camctl::deltaE76({50, 0, 0}, {53, 4, 0}), 5.0);
  EXPECT_DOUBLE_EQ(camctl::deltaE76({50, 2.6772, -79.7751}, {50, 2.6772, -79.7751}), 0.0);
}

TEST(DeltaE, Cie94SeparatesLightnessChromaAndHue) {
  using camctl::DeltaE94Weights;
  // Lightness only: ΔE94 = ΔL / kL.
  EXPECT_NEAR(camctl::deltaE94({50, 0, 0}, {60, 0, 0}), 10.0, 1e-12);
  EXPECT_NEAR(camctl::deltaE94({50, 0, 0}, {60, 0, 0}, DeltaE94Weights::textiles()), 5.0, 1e-12);
  // Chroma only, reference chroma 10: S_C = 1 + 0.045 · 10.
  EXPECT_NEAR(camctl::deltaE94({50, 10, 0}, {50, 20, 0}), 10.0 / 1.45, 1e-12);
  EXPECT_NEAR(camctl::deltaE94({50, 10, 0}, {50, 20, 0}, DeltaE94Weights::textiles()), 10.0 / 1.48,
              1e-12);
  // The weights follow the reference's chroma, so the formula is not symmetric.
  EXPECT_NEAR(camctl::deltaE94({50, 20, 0}, {50, 10, 0}), 10.0 / 1.9, 1e-12);
  // Hue only (equal chroma 10, 90° apart): ΔH = √200, S_H = 1 + 0.015 · 10.
  EXPECT_NEAR(camctl::deltaE94({50, 10, 0}, {50, 0, 10}), std::sqrt(200.0) / 1.15, 1e-12);
}
