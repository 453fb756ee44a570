// The 8-bit LUT path (camctl::FixedPointLut3d, ColorLut3d::applyToSrgb8) against the float
// path it must reproduce to 1/255 per channel (thesis ch. 5 §3; issue 7 item 3).
#include "camctl/color/FixedPointLut3d.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "ColorTestData.h"
#include "camctl/Error.h"
#include "camctl/color/ColorField.h"
#include "camctl/color/ColorLut3d.h"

using camctl::ColorField;
using camctl::ColorLut3d;
using camctl::FixedPointLut3d;
using Eigen::Vector3d;

namespace {

// `pixels` random 8-bit colors after every gray level and the cube's corners; with 4
// channels the alpha bytes are random too.
std::vector<std::uint8_t> testBytes(std::size_t pixels, int channels, unsigned seed) {
  std::vector<std::uint8_t> bytes;
  for (int level = 0; level < 256; ++level) {
    for (int c = 0; c < channels; ++c) bytes.push_back(static_cast<std::uint8_t>(level));
  }
  for (int corner = 0; corner < 8; ++corner) {
    for (int c = 0; c < 3; ++c) bytes.push_back(corner & (1 << c) ? 255 : 0);
    if (channels == 4) bytes.push_back(77);
  }
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> level(0, 255);
  while (bytes.size() < pixels * static_cast<std::size_t>(channels)) {
    bytes.push_back(static_cast<std::uint8_t>(level(random)));
  }
  return bytes;
}

// The float path on the same levels, rounded to 8 bits (what an 8-bit image gets from it).
std::vector<std::uint8_t> floatPath(const ColorLut3d& lut, const std::vector<std::uint8_t>& bytes,
                                    int channels) {
  std::vector<float> values(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) values[i] = bytes[i] / 255.0f;
  lut.applyToSrgb(values, values, channels, 1);
  std::vector<std::uint8_t> out(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    out[i] = static_cast<std::uint8_t>(std::lround(std::clamp(values[i], 0.0f, 1.0f) * 255.0f));
  }
  return out;
}

struct Difference {
  int max = 0;
  double exact = 0.0;  // share of the color bytes that agree exactly
};

Difference difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                      int channels) {
  Difference d;
  std::size_t same = 0, count = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (channels == 4 && i % 4 == 3) {
      EXPECT_EQ(a[i], b[i]) << "alpha of pixel " << i / 4;
      continue;
    }
    d.max = std::max(d.max, std::abs(a[i] - b[i]));
    same += a[i] == b[i];
    ++count;
  }
  d.exact = static_cast<double>(same) / static_cast<double>(count);
  return d;
}

}  // namespace

TEST(FixedPointLut3d, MatchesTheFloatPathWithinOneLevel) {
  const ColorField field(camctl::test::cameraLikeReferences(40, 90));
  for (int size : {2, 17, 33, 65}) {
    const ColorLut3d lut = ColorLut3d::bake(field, size);
    const FixedPointLut3d fixed(lut);
    EXPECT_EQ(fixed.size(), size);
    EXPECT_FALSE(fixed.usesFloatNodes());
    EXPECT_GE(fixed.nodeFractionBits(), 4);
    for (int channels : {3, 4}) {
      const std::vector<std::uint8_t> in = testBytes(60000, channels, 91 + size);
      std::vector<std::uint8_t> out(in.size());
      fixed.apply(in, out, channels, 1);
      const Difference d = difference(out, floatPath(lut, in, channels), channels);
      std::cout << "[ " << size << "³, " << channels << " channels ] max " << d.max << " level(s), "
                << 100.0 * d.exact << " % exact" << std::endl;
      EXPECT_LE(d.max, 1) << size << "³, " << channels << " channels";
      EXPECT_GT(d.exact, 0.98) << size << "³, " << channels << " channels";
      // Any thread count, in place, and through ColorLut3d::applyToSrgb8: the same bytes.
      std::vector<std::uint8_t> threaded(in.size());
      fixed.apply(in, threaded, channels, 0);
      EXPECT_EQ(threaded, out);
      std::vector<std::uint8_t> inPlace = in;
      fixed.apply(inPlace, inPlace, channels, 2);
      EXPECT_EQ(inPlace, out);
      std::vector<std::uint8_t> viaLut(in.size());
      lut.applyToSrgb8(in, viaLut, channels);
      EXPECT_EQ(viaLut, out);
    }
  }
}

TEST(FixedPointLut3d, IdentityLutKeepsEveryLevel) {
  for (int size : {2, 33}) {
    const ColorLut3d lut(size);
    std::vector<std::uint8_t> in;
    for (int level = 0; level < 256; ++level) {
      in.insert(in.end(), {static_cast<std::uint8_t>(level), static_cast<std::uint8_t>(255 - level),
                           static_cast<std::uint8_t>((level * 7) % 256)});
    }
    std::vector<std::uint8_t> out(in.size());
    lut.applyToSrgb8(in, out, 3);
    EXPECT_EQ(out, in) << size << "³";
  }
}

TEST(FixedPointLut3d, ClampsOutOfGamutNodesAfterInterpolatingLikeTheFloatPath) {
  // Nodes far outside [0, 1] (a strong gain and offset, unclamped like baked fields), a
  // narrower domain (inputs outside it are clamped onto it), and nodes beyond what 16 bits
  // hold (the float-node fallback): each agrees with the float path within one level.
  const camctl::SrgbTransform strong = [](const Vector3d& rgb) -> Vector3d {
    return Vector3d(3.0 * rgb.x() - 0.7, 1.9 * rgb.y() * rgb.y() - 0.3, 0.4 - 1.2 * rgb.z());
  };
  const camctl::SrgbTransform extreme = [](const Vector3d& rgb) -> Vector3d {
    return Vector3d(30.0 * rgb.x() - 14.5, rgb.y(), std::sin(9.0 * rgb.z()));
  };
  const ColorLut3d strongLut = ColorLut3d::bake(strong, 17);
  const ColorLut3d narrowLut =
      ColorLut3d::bake(strong, 9, 0, Vector3d(0.2, 0.1, 0.3), Vector3d(0.8, 0.9, 0.6));
  const ColorLut3d extremeLut = ColorLut3d::bake(extreme, 17);
  EXPECT_EQ(FixedPointLut3d(strongLut).nodeFractionBits(), 5);  // |node| ≤ 2.3 < 4
  EXPECT_FALSE(FixedPointLut3d(narrowLut).usesFloatNodes());
  EXPECT_TRUE(FixedPointLut3d(extremeLut).usesFloatNodes());
  EXPECT_EQ(FixedPointLut3d(ColorLut3d(5)).nodeFractionBits(), 7);
  for (const ColorLut3d* lut : {&strongLut, &narrowLut, &extremeLut}) {
    for (int channels : {3, 4}) {
      const std::vector<std::uint8_t> in = testBytes(20000, channels, 95);
      std::vector<std::uint8_t> out(in.size());
      lut->applyToSrgb8(in, out, channels, 2);
      const Difference d = difference(out, floatPath(*lut, in, channels), channels);
      EXPECT_LE(d.max, 1) << lut->size() << "³, " << channels << " channels";
      // Saturated outputs do occur (the check of the clamp is not vacuous).
      EXPECT_NE(std::find(out.begin(), out.end(), 0), out.end());
      EXPECT_NE(std::find(out.begin(), out.end(), 255), out.end());
    }
  }
}

TEST(FixedPointLut3d, RejectsBadBuffers) {
  const ColorLut3d lut(9);
  const FixedPointLut3d fixed(lut);
  std::vector<std::uint8_t> in(3 * 20, 100), out(3 * 20);
  const auto expectError = [](const auto& call, const std::string& fragment) {
    try {
      call();
      ADD_FAILURE() << "no error for " << fragment;
    } catch (const camctl::Error& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("8-bit 3D LUT"), std::string::npos) << message;
      EXPECT_NE(message.find(fragment), std::string::npos) << message;
    }
  };
  expectError([&] { fixed.apply(in, out, 2); }, "channels must be 3 (RGB) or 4 (RGBA), got 2");
  expectError([&] { fixed.apply(in, out, 5); }, "got 5");
  expectError([&] { lut.applyToSrgb8(in, out, 1); }, "got 1");
  std::vector<std::uint8_t> shorter(3 * 19);
  expectError([&] { fixed.apply(in, shorter, 3); }, "the input has 60 bytes but the output 57");
  std::vector<std::uint8_t> partial(62), partialOut(62);
  expectError([&] { fixed.apply(partial, partialOut, 4); },
              "62 bytes are not a whole number of 4-channel");
  expectError([&] { fixed.apply(partial, partialOut, 3); }, "not a whole number of 3-channel");
  const std::span<std::uint8_t> all(in);
  expectError([&] { fixed.apply(all.subspan(0, 30), all.subspan(3, 30), 3); }, "overlap");
  // Empty buffers are no pixels, not an error; in place is allowed (identity here).
  std::vector<std::uint8_t> none;
  EXPECT_NO_THROW(fixed.apply(none, none, 3));
  EXPECT_NO_THROW(fixed.apply(in, in, 3));
  EXPECT_EQ(in, std::vector<std::uint8_t>(3 * 20, 100));
}
