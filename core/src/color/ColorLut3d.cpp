#include "camctl/color/ColorLut3d.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "camctl/Error.h"
#include "camctl/color/AffineColorMap.h"
#include "camctl/color/ColorField.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/color/DeltaE.h"
#include "camctl/color/SrgbPixels.h"
#include "camctl/geometry/ParallelFor.h"

namespace camctl {

namespace {

// Lattice coordinate of one channel: the cell index i0 ∈ [0, size − 2] and the fraction
// f ∈ [0, 1] inside it, with out-of-domain inputs clamped to the boundary.
template <typename Real>
void latticeCoordinate(Real value, Real minimum, Real scale, int size, int& cell, Real& fraction) {
  Real u = (value - minimum) * scale;
  if (!(u > Real(0))) u = Real(0);  // also catches NaN
  const Real last = static_cast<Real>(size - 1);
  if (u > last) u = last;
  cell = std::min(static_cast<int>(u), size - 2);
  fraction = u - static_cast<Real>(cell);
}

// Trilinear interpolation of the 8 nodes around `rgb` (red fastest in `nodes`), all three
// channels at once on the padded nodes.
template <typename Real>
Eigen::Array4f trilinear(const Eigen::Array4f* nodes, int size, const Real* rgb,
                         const Real* minimum, const Real* scale) {
  int cell[3];
  Real f[3];
  for (int c = 0; c < 3; ++c) latticeCoordinate(rgb[c], minimum[c], scale[c], size, cell[c], f[c]);
  const std::size_t strideG = static_cast<std::size_t>(size);
  const std::size_t strideB = strideG * strideG;
  const Eigen::Array4f* p = nodes + cell[0] + cell[1] * strideG + cell[2] * strideB;
  const float fr = static_cast<float>(f[0]);
  const float fg = static_cast<float>(f[1]);
  const float fb = static_cast<float>(f[2]);
  const Eigen::Array4f c00 = p[0] + fr * (p[1] - p[0]);
  const Eigen::Array4f c10 = p[strideG] + fr * (p[strideG + 1] - p[strideG]);
  const Eigen::Array4f c01 = p[strideB] + fr * (p[strideB + 1] - p[strideB]);
  const Eigen::Array4f c11 =
      p[strideB + strideG] + fr * (p[strideB + strideG + 1] - p[strideB + strideG]);
  const Eigen::Array4f c0 = c00 + fg * (c10 - c00);
  const Eigen::Array4f c1 = c01 + fg * (c11 - c01);
  return c0 + fb * (c1 - c0);
}

// The image path: `count` pixels of `stride` floats, trilinear and clamped to [0, 1], with
// every constant in a local so nothing is reloaded after the stores.
void applyToPixels(const Eigen::Array4f* nodes, int size, const float* minimum, const float* scale,
                   const float* in, float* out, std::size_t count, std::size_t stride) {
  const float m0 = minimum[0], m1 = minimum[1], m2 = minimum[2];
  const float s0 = scale[0], s1 = scale[1], s2 = scale[2];
  const float last = static_cast<float>(size - 1);
  const int lastCell = size - 2;
  const std::size_t strideG = static_cast<std::size_t>(size);
  const std::size_t strideB = strideG * strideG;
  for (std::size_t p = 0; p < count; ++p) {
    const float* source = in + p * stride;
    float* destination = out + p * stride;
    const float u[3] = {(source[0] - m0) * s0, (source[1] - m1) * s1, (source[2] - m2) * s2};
    int cell[3];
    float f[3];
    for (int c = 0; c < 3; ++c) {
      const float v = u[c] > 0.0f ? std::min(u[c], last) : 0.0f;  // NaN -> 0
      cell[c] = std::min(static_cast<int>(v), lastCell);
      f[c] = v - static_cast<float>(cell[c]);
    }
    const Eigen::Array4f* q = nodes + cell[0] + cell[1] * strideG + cell[2] * strideB;
    const Eigen::Array4f c00 = q[0] + f[0] * (q[1] - q[0]);
    const Eigen::Array4f c10 = q[strideG] + f[0] * (q[strideG + 1] - q[strideG]);
    const Eigen::Array4f c01 = q[strideB] + f[0] * (q[strideB + 1] - q[strideB]);
    const Eigen::Array4f c11 =
        q[strideB + strideG] + f[0] * (q[strideB + strideG + 1] - q[strideB + strideG]);
    const Eigen::Array4f c0 = c00 + f[1] * (c10 - c00);
    const Eigen::Array4f c1 = c01 + f[1] * (c11 - c01);
    const Eigen::Array4f result = (c0 + f[2] * (c1 - c0)).max(0.0f).min(1.0f);
    if (stride == 4) destination[3] = source[3];
    destination[0] = result[0];
    destination[1] = result[1];
    destination[2] = result[2];
  }
}

}  // namespace

SrgbTransform srgbTransform(const ColorField& field, double blend, bool clampToGamut) {
  field.apply(Eigen::Vector3d::Zero(), blend);  // validates the blend factor up front
  return [&field, blend, clampToGamut](const Eigen::Vector3d& srgb) -> Eigen::Vector3d {
    const Eigen::Vector3d result = labToSrgb(field.apply(srgbToLab(srgb), blend));
    return clampToGamut ? clampToUnitCube(result) : result;
  };
}

SrgbTransform srgbTransform(const AffineColorMap& map, bool clampToGamut) {
  return [&map, clampToGamut](const Eigen::Vector3d& srgb) -> Eigen::Vector3d {
    const Eigen::Vector3d result = labToSrgb(map.apply(srgbToLab(srgb)));
    return clampToGamut ? clampToUnitCube(result) : result;
  };
}

ColorLut3d::ColorLut3d(int size, const Eigen::Vector3d& domainMin, const Eigen::Vector3d& domainMax)
    : _size(size), _domainMin(domainMin), _domainMax(domainMax) {
  if (size < kMinimumSize || size > kMaximumSize) {
    std::ostringstream message;
    message << "3D LUT: the size must lie in [" << kMinimumSize << ", " << kMaximumSize << "], got "
            << size;
    throw Error(message.str());
  }
  if (!domainMin.allFinite() || !domainMax.allFinite() ||
      !(domainMin.array() < domainMax.array()).all()) {
    std::ostringstream message;
    message << "3D LUT: the domain minimum (" << domainMin.transpose()
            << ") must be finite and below the maximum (" << domainMax.transpose()
            << ") in every channel";
    throw Error(message.str());
  }
  _nodes.assign(nodeCount(), Eigen::Array4f::Zero());
  for (int b = 0; b < size; ++b) {
    for (int g = 0; g < size; ++g) {
      for (int r = 0; r < size; ++r) setNode(r, g, b, nodeInput(r, g, b).cast<float>());
    }
  }
}

ColorLut3d ColorLut3d::bake(const SrgbTransform& transform, int size, unsigned threads,
                            const Eigen::Vector3d& domainMin, const Eigen::Vector3d& domainMax) {
  ColorLut3d lut(size, domainMin, domainMax);
  const std::size_t n = static_cast<std::size_t>(size);
  parallelFor(
      lut.nodeCount(), threads,
      [&](std::size_t index) {
        const int r = static_cast<int>(index % n);
        const int g = static_cast<int>((index / n) % n);
        const int b = static_cast<int>(index / (n * n));
        lut.setNode(r, g, b, transform(lut.nodeInput(r, g, b)).cast<float>());
      },
      64);
  return lut;
}

ColorLut3d ColorLut3d::bake(const ColorField& field, int size, double blend, unsigned threads) {
  return bake(srgbTransform(field, blend, /*clampToGamut=*/false), size, threads);
}

Eigen::Vector3d ColorLut3d::nodeInput(int r, int g, int b) const {
  const Eigen::Vector3d t = Eigen::Vector3d(r, g, b) / static_cast<double>(_size - 1);
  return _domainMin + t.cwiseProduct(_domainMax - _domainMin);
}

void ColorLut3d::setNode(int r, int g, int b, const Eigen::Vector3f& output) {
  _nodes[nodeIndex(r, g, b)] << output.x(), output.y(), output.z(), 0.0f;
}

bool ColorLut3d::operator==(const ColorLut3d& other) const {
  if (_size != other._size || _domainMin != other._domainMin || _domainMax != other._domainMax) {
    return false;
  }
  for (std::size_t i = 0; i < _nodes.size(); ++i) {
    if (node(i) != other.node(i)) return false;
  }
  return true;
}

Eigen::Vector3d ColorLut3d::lookup(const Eigen::Vector3d& rgb) const {
  double minimum[3], scale[3];
  for (int c = 0; c < 3; ++c) {
    minimum[c] = _domainMin[c];
    scale[c] = (_size - 1) / (_domainMax[c] - _domainMin[c]);
  }
  return trilinear(_nodes.data(), _size, rgb.data(), minimum, scale).head<3>().cast<double>();
}

void ColorLut3d::applyToSrgb(std::span<const float> in, std::span<float> out, int channels,
                             unsigned threads) const {
  validateSrgbPixels(in, out, channels, "3D LUT");
  float minimum[3], scale[3];
  for (int c = 0; c < 3; ++c) {
    minimum[c] = static_cast<float>(_domainMin[c]);
    scale[c] = static_cast<float>((_size - 1) / (_domainMax[c] - _domainMin[c]));
  }
  const std::size_t stride = static_cast<std::size_t>(channels);
  const std::size_t pixels = in.size() / stride;
  constexpr std::size_t kBlock = 4096;  // pixels per work item
  parallelFor((pixels + kBlock - 1) / kBlock, threads,
              [&](std::size_t block) {
                const std::size_t begin = block * kBlock;
                applyToPixels(_nodes.data(), _size, minimum, scale, in.data() + begin * stride,
                              out.data() + begin * stride, std::min(kBlock, pixels - begin),
                              stride);
              },
              1);
}

LutError measureLutError(const ColorLut3d& lut, const SrgbTransform& reference, std::size_t samples,
                         unsigned threads) {
  if (samples == 0) throw Error("3D LUT error: needs at least one sample");
  std::mt19937 random(20240601u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> inputs(samples);
  const Eigen::Vector3d extent = lut.domainMax() - lut.domainMin();
  for (Eigen::Vector3d& input : inputs) {
    input = lut.domainMin() +
            Eigen::Vector3d(unit(random), unit(random), unit(random)).cwiseProduct(extent);
  }
  std::vector<double> de2000(samples), de76(samples);
  parallelFor(
      samples, threads,
      [&](std::size_t index) {
        const Eigen::Vector3d expected = srgbToLab(clampToUnitCube(reference(inputs[index])));
        const Eigen::Vector3d actual = srgbToLab(clampToUnitCube(lut.lookup(inputs[index])));
        de2000[index] = deltaE2000(expected, actual);
        de76[index] = deltaE76(expected, actual);
      },
      64);
  const std::size_t count = samples;
  LutError error;
  error.samples = count;
  for (std::size_t i = 0; i < count; ++i) {
    error.maxDeltaE2000 = std::max(error.maxDeltaE2000, de2000[i]);
    error.maxDeltaE76 = std::max(error.maxDeltaE76, de76[i]);
    error.meanDeltaE2000 += de2000[i];
    error.meanDeltaE76 += de76[i];
  }
  error.meanDeltaE2000 /= static_cast<double>(count);
  error.meanDeltaE76 /= static_cast<double>(count);
  return error;
}

}  // namespace camctl
