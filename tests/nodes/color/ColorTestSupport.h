#pragma once
// Shared pieces of the color node tests: deterministic color sets and correspondences,
// a scene of flat unlit colored quads, the comparison of rendered pixels with the CPU
// field, and the skimage photographs.
#include <gtest/gtest.h>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Image>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "SkimageData.h"
#include "camctl/color/ColorCorrespondence.h"
#include "camctl/color/ColorField.h"
#include "camctl/color/ColorSpace.h"

namespace color_test {

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8&) const = default;
};

inline Eigen::Vector3d toUnit(const Rgb8& c) {
  return {c.r / 255.0, c.g / 255.0, c.b / 255.0};
}

// `count` colors: the corners of the sRGB cube first, then uniformly random 8-bit colors.
inline std::vector<Rgb8> testColors(std::size_t count, unsigned seed = 7) {
  std::vector<Rgb8> colors;
  for (int corner = 0; corner < 8 && colors.size() < count; ++corner) {
    colors.push_back({static_cast<std::uint8_t>(corner & 1 ? 255 : 0),
                      static_cast<std::uint8_t>(corner & 2 ? 255 : 0),
                      static_cast<std::uint8_t>(corner & 4 ? 255 : 0)});
  }
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> level(0, 255);
  while (colors.size() < count) {
    colors.push_back({static_cast<std::uint8_t>(level(random)),
                      static_cast<std::uint8_t>(level(random)),
                      static_cast<std::uint8_t>(level(random))});
  }
  return colors;
}

// A smooth "camera look" to balance toward: per-channel gain and gamma, a warm cast.
inline Eigen::Vector3d cameraLook(const Eigen::Vector3d& srgb, double strength = 1.0) {
  const Eigen::Vector3d gain(1.0 + 0.12 * strength, 1.0, 1.0 - 0.15 * strength);
  const Eigen::Vector3d gamma(1.0 - 0.2 * strength, 1.0 - 0.1 * strength, 1.0 + 0.1 * strength);
  Eigen::Vector3d out;
  for (int c = 0; c < 3; ++c) out[c] = std::clamp(gain[c] * std::pow(srgb[c], gamma[c]), 0.0, 1.0);
  return out;
}

// `count` correspondences: random sources (seeded), targets through cameraLook.
inline std::vector<camctl::ColorCorrespondence> lookCorrespondences(std::size_t count,
                                                                    unsigned seed = 11,
                                                                    double strength = 1.0) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.02, 0.98);
  std::vector<camctl::ColorCorrespondence> pairs;
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d srgb(unit(random), unit(random), unit(random));
    pairs.push_back({camctl::srgbToLab(srgb), camctl::srgbToLab(cameraLook(srgb, strength))});
  }
  return pairs;
}

// A grid of `columns` x ceil(n / columns) flat unlit quads, one color each, for an
// orthographic camera over [0, columns] x [0, rows]; color i sits in column i % columns,
// row i / columns counted from the bottom (the read-back order of OpenGL).
inline osg::ref_ptr<osg::Geode> colorGrid(const std::vector<Rgb8>& colors, int columns) {
  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec4Array> vertexColors = new osg::Vec4Array;
  for (std::size_t i = 0; i < colors.size(); ++i) {
    const float x = static_cast<float>(i % columns), y = static_cast<float>(i / columns);
    const osg::Vec4 color(colors[i].r / 255.0f, colors[i].g / 255.0f, colors[i].b / 255.0f, 1.0f);
    for (const osg::Vec3& corner : {osg::Vec3(x, y, 0), osg::Vec3(x + 1, y, 0),
                                    osg::Vec3(x + 1, y + 1, 0), osg::Vec3(x, y + 1, 0)}) {
      vertices->push_back(corner);
      vertexColors->push_back(color);
    }
  }
  geometry->setVertexArray(vertices.get());
  geometry->setColorArray(vertexColors.get(), osg::Array::BIND_PER_VERTEX);
  geometry->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, static_cast<int>(vertices->size())));
  geometry->setUseDisplayList(false);
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(geometry.get());
  geode->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  return geode;
}

inline Rgb8 pixel(const osg::Image& image, int x, int y) {
  const unsigned char* p = image.data(x, y);
  return {p[0], p[1], p[2]};
}

// What the CPU library gives for `colors`: ColorField::applyToSrgb, rounded to 8 bits.
inline std::vector<Rgb8> cpuBalance(const camctl::ColorField& field,
                                    const std::vector<Rgb8>& colors, double blend) {
  std::vector<float> rgb;
  for (const Rgb8& c : colors) {
    rgb.push_back(c.r / 255.0f);
    rgb.push_back(c.g / 255.0f);
    rgb.push_back(c.b / 255.0f);
  }
  field.applyToSrgb(rgb, rgb, 3, blend);
  std::vector<Rgb8> out;
  for (std::size_t i = 0; i < colors.size(); ++i) {
    auto level = [&](int c) {
      return static_cast<std::uint8_t>(
          std::lround(std::clamp(rgb[3 * i + c], 0.0f, 1.0f) * 255.0f));
    };
    out.push_back({level(0), level(1), level(2)});
  }
  return out;
}

// Per-channel agreement of two 8-bit color lists, in 8-bit steps.
struct Agreement {
  int maxDifference = 0;
  double meanDifference = 0.0;
  double exactFraction = 0.0;  // channels that agree exactly
  std::size_t worst = 0;       // index of the worst color
};

inline Agreement compare(const std::vector<Rgb8>& a, const std::vector<Rgb8>& b) {
  Agreement agreement;
  std::size_t exact = 0, channels = 0;
  double sum = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    const int d[3] = {std::abs(a[i].r - b[i].r), std::abs(a[i].g - b[i].g),
                      std::abs(a[i].b - b[i].b)};
    for (int c = 0; c < 3; ++c) {
      if (d[c] > agreement.maxDifference) {
        agreement.maxDifference = d[c];
        agreement.worst = i;
      }
      sum += d[c];
      exact += d[c] == 0;
      ++channels;
    }
  }
  agreement.meanDifference = channels ? sum / channels : 0.0;
  agreement.exactFraction = channels ? static_cast<double>(exact) / channels : 1.0;
  return agreement;
}

// python3-skimage's photographs (tests/support/SkimageData.h).
using camctl_test::kSkimageProvider;
using camctl_test::skimageData;

}  // namespace color_test
