#include "camctl/color/ColorLut3d.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <sstream>

#include "camctl/Error.h"
#include "camctl/color/AffineColorMap.h"
#include "camctl/color/ColorField.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/color/DeltaE.h"
#include "camctl/color/FixedPointLut3d.h"
#include "camctl/color/SrgbPixels.h"
#include "camctl/geometry/ParallelFor.h"

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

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

// Tetrahedral interpolation (the default of ffmpeg's lut3d filter, and what the LUT mode
// of ColorBalancePass computes; Kasson, Nin, Plouffe & Hafner 1995): the cell is split
// along its neutral diagonal (node 000 to node 111) into 6 tetrahedra, the one holding
// the input is chosen by the order of its fractions, and the result is the barycentric
// blend of its 4 corners. Unlike trilinear interpolation (8 corners) it is exact for
// gray inputs whose nodes are exact, and it is ~25 % more accurate on the smooth-but-steep
// transitions of a normalized Shepard field (bench_color: max ΔE2000 0.57 vs 0.74 at 33³).
// `q` points at the cell's node 000; `g`, `b` are the green and blue strides. Written
// without branches (the six cases differ only in which two inner corners they use, picked
// here by the axes of the largest and the smallest fraction; where fractions tie, the
// corner they would disagree on gets weight 0): on noisy footage the branchy form runs at
// half the speed, the tetrahedron changing unpredictably from pixel to pixel.
inline Eigen::Array4f tetrahedral(const Eigen::Array4f* q, std::size_t g, std::size_t b, float fr,
                                  float fg, float fb) {
  const float high = std::max(fr, std::max(fg, fb));
  const float low = std::min(fr, std::min(fg, fb));
  const float middle = fr + fg + fb - high - low;
  // The axes of `high` and `low` as strides, from 0/1 masks (ternaries here compile to
  // mispredicted branches).
  const auto bit = [](bool value) { return static_cast<std::size_t>(value); };
  const std::size_t rHigh = bit(fr >= fg) & bit(fr >= fb);
  const std::size_t gHigh = (1 - rHigh) & bit(fg >= fb);
  const std::size_t first = rHigh + gHigh * g + (1 - rHigh - gHigh) * b;
  const std::size_t rLow = bit(fr <= fg) & bit(fr <= fb);
  const std::size_t gLow = (1 - rLow) & bit(fg <= fb);
  const std::size_t last = rLow + gLow * g + (1 - rLow - gLow) * b;
  const std::size_t second = 1 + g + b - last;  // both axes but that of `low`
  return (1.0f - high) * q[0] + (high - middle) * q[first] + (middle - low) * q[second] +
         low * q[1 + g + b];
}

// Tetrahedral interpolation around `rgb` (red fastest in `nodes`), all three channels at
// once on the padded nodes.
template <typename Real>
Eigen::Array4f interpolate(const Eigen::Array4f* nodes, int size, const Real* rgb,
                           const Real* minimum, const Real* scale) {
  int cell[3];
  Real f[3];
  for (int c = 0; c < 3; ++c) latticeCoordinate(rgb[c], minimum[c], scale[c], size, cell[c], f[c]);
  const std::size_t strideG = static_cast<std::size_t>(size);
  const std::size_t strideB = strideG * strideG;
  return tetrahedral(nodes + cell[0] + cell[1] * strideG + cell[2] * strideB, strideG, strideB,
                     static_cast<float>(f[0]), static_cast<float>(f[1]), static_cast<float>(f[2]));
}

// The image path: `count` pixels of `stride` floats, tetrahedral and clamped to [0, 1],
// with every constant in a local so nothing is reloaded after the stores.
void applyToPixels(const Eigen::Array4f* nodes, int size, const float* minimum, const float* scale,
                   const float* in, float* out, std::size_t count, std::size_t stride) {
  const float m0 = minimum[0], m1 = minimum[1], m2 = minimum[2];
  const float s0 = scale[0], s1 = scale[1], s2 = scale[2];
  const float last = static_cast<float>(size - 1);
  const int lastCell = size - 2;
  const std::size_t strideG = static_cast<std::size_t>(size);
  const std::size_t strideB = strideG * strideG;
  // tetrahedral()'s two inner corners by the comparison bits fr ≥ fg, fr ≥ fb, fg ≥ fb: a
  // table read instead of the arithmetic on masks (~25 % of the per-pixel time).
  std::size_t first[8], second[8];
  for (unsigned bits = 0; bits < 8; ++bits) {
    const bool rg = bits & 1, rb = bits & 2, gb = bits & 4;
    first[bits] = rg && rb ? 1 : gb ? strideG : strideB;  // largest's axis
    second[bits] = 1 + strideG + strideB - (!rg && !rb ? 1 : !gb ? strideG : strideB);  // smallest
  }
  const std::size_t diagonal = 1 + strideG + strideB;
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
    const float high = std::max(f[0], std::max(f[1], f[2]));
    const float low = std::min(f[0], std::min(f[1], f[2]));
    const float middle = f[0] + f[1] + f[2] - high - low;
    const unsigned order = static_cast<unsigned>(f[0] >= f[1]) |
                           (static_cast<unsigned>(f[0] >= f[2]) << 1) |
                           (static_cast<unsigned>(f[1] >= f[2]) << 2);
#if defined(__SSE2__)
    // The 4 corners as SSE lanes (the nodes are 16-byte aligned Array4f): 4 multiplies, 3
    // adds, a clamp; spelled out because -O2 leaves the Eigen expression's temporaries in
    // memory here (3× slower).
    const __m128 sum = _mm_add_ps(
        _mm_add_ps(_mm_mul_ps(_mm_set1_ps(1.0f - high), _mm_load_ps(q[0].data())),
                   _mm_mul_ps(_mm_set1_ps(high - middle), _mm_load_ps(q[first[order]].data()))),
        _mm_add_ps(_mm_mul_ps(_mm_set1_ps(middle - low), _mm_load_ps(q[second[order]].data())),
                   _mm_mul_ps(_mm_set1_ps(low), _mm_load_ps(q[diagonal].data()))));
    alignas(16) float result[4];
    _mm_store_ps(result, _mm_min_ps(_mm_max_ps(sum, _mm_setzero_ps()), _mm_set1_ps(1.0f)));
#else
    const Eigen::Array4f result = ((1.0f - high) * q[0] + (high - middle) * q[first[order]] +
                                   (middle - low) * q[second[order]] + low * q[diagonal])
                                      .max(0.0f)
                                      .min(1.0f);
#endif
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

ColorLut3d ColorLut3d::fit(const SrgbTransform& transform, int size, unsigned threads,
                           const Eigen::Vector3d& domainMin, const Eigen::Vector3d& domainMax) {
  ColorLut3d lut(size, domainMin, domainMax);
  // The samples: the lattice of 2 (size − 1) + 1 points per axis; sample (i, j, k) lies
  // at node coordinates (i, j, k) / 2.
  const int fine = 2 * (size - 1) + 1;
  const std::size_t fineCount = static_cast<std::size_t>(fine) * fine * fine;
  const std::size_t fineSize = static_cast<std::size_t>(fine);
  Eigen::MatrixX3d samples(static_cast<Eigen::Index>(fineCount), 3);
  const Eigen::Vector3d extent = domainMax - domainMin;
  parallelFor(
      fineCount, threads,
      [&](std::size_t index) {
        const Eigen::Vector3d t(static_cast<double>(index % fineSize),
                                static_cast<double>((index / fineSize) % fineSize),
                                static_cast<double>(index / (fineSize * fineSize)));
        samples.row(static_cast<Eigen::Index>(index)) =
            transform(domainMin + (t / (fine - 1)).cwiseProduct(extent)).transpose();
      },
      64);
  // The interpolation matrix A (samples × nodes), row by row: the 4 corners of the
  // sample's tetrahedron and their weights (fractions 0, ½ or 1; the same choice of
  // tetrahedron as lookup(), though on a shared face any choice gives the same value).
  struct Row {
    std::array<std::size_t, 4> node;
    std::array<double, 4> weight;
  };
  std::vector<Row> rows(fineCount);
  const std::size_t g = static_cast<std::size_t>(size), b = g * g;
  for (std::size_t index = 0; index < fineCount; ++index) {
    const std::size_t u[3] = {index % fineSize, (index / fineSize) % fineSize,
                              index / (fineSize * fineSize)};
    std::size_t cell[3];
    double f[3];
    for (int c = 0; c < 3; ++c) {
      cell[c] = std::min(u[c] / 2, g - 2);
      f[c] = 0.5 * static_cast<double>(u[c] - 2 * cell[c]);
    }
    const std::size_t q = cell[0] + cell[1] * g + cell[2] * b;
    const double fr = f[0], fg = f[1], fb = f[2];
    Row& row = rows[index];
    if (fr > fg) {
      if (fg > fb) {
        row = {{q, q + 1, q + 1 + g, q + 1 + g + b}, {1 - fr, fr - fg, fg - fb, fb}};
      } else if (fr > fb) {
        row = {{q, q + 1, q + 1 + b, q + 1 + g + b}, {1 - fr, fr - fb, fb - fg, fg}};
      } else {
        row = {{q, q + b, q + 1 + b, q + 1 + g + b}, {1 - fb, fb - fr, fr - fg, fg}};
      }
    } else if (fb > fg) {
      row = {{q, q + b, q + g + b, q + 1 + g + b}, {1 - fb, fb - fg, fg - fr, fr}};
    } else if (fb > fr) {
      row = {{q, q + g, q + g + b, q + 1 + g + b}, {1 - fg, fg - fb, fb - fr, fr}};
    } else {
      row = {{q, q + g, q + 1 + g, q + 1 + g + b}, {1 - fg, fg - fr, fr - fb, fb}};
    }
  }
  const Eigen::Index nodes = static_cast<Eigen::Index>(lut.nodeCount());
  const auto multiply = [&](const Eigen::MatrixX3d& x) {  // A x
    Eigen::MatrixX3d y(static_cast<Eigen::Index>(fineCount), 3);
    for (std::size_t i = 0; i < fineCount; ++i) {
      const Row& row = rows[i];
      y.row(static_cast<Eigen::Index>(i)) =
          row.weight[0] * x.row(static_cast<Eigen::Index>(row.node[0])) +
          row.weight[1] * x.row(static_cast<Eigen::Index>(row.node[1])) +
          row.weight[2] * x.row(static_cast<Eigen::Index>(row.node[2])) +
          row.weight[3] * x.row(static_cast<Eigen::Index>(row.node[3]));
    }
    return y;
  };
  const auto multiplyTransposed = [&](const Eigen::MatrixX3d& y) {  // Aᵀ y
    Eigen::MatrixX3d x = Eigen::MatrixX3d::Zero(nodes, 3);
    for (std::size_t i = 0; i < fineCount; ++i) {
      const Row& row = rows[i];
      for (int k = 0; k < 4; ++k) {
        if (row.weight[k] != 0.0)
          x.row(static_cast<Eigen::Index>(row.node[k])) +=
              row.weight[k] * y.row(static_cast<Eigen::Index>(i));
      }
    }
    return x;
  };
  // CG on AᵀA x = Aᵀ y, one scalar recurrence per channel, from the node samples (bake()).
  Eigen::MatrixX3d x(nodes, 3);
  for (std::size_t n = 0; n < lut.nodeCount(); ++n) {
    const std::size_t r = n % g, gg = (n / g) % g, bb = n / b;
    x.row(static_cast<Eigen::Index>(n)) = samples.row(
        static_cast<Eigen::Index>(2 * r + 2 * gg * fineSize + 2 * bb * fineSize * fineSize));
  }
  Eigen::MatrixX3d residual = multiplyTransposed(samples - multiply(x));
  Eigen::MatrixX3d direction = residual;
  Eigen::RowVector3d squared = residual.colwise().squaredNorm();
  const Eigen::RowVector3d initial = squared;
  for (int iteration = 0; iteration < 40; ++iteration) {
    if ((squared.array() <= 1e-24 * initial.array().max(1e-300)).all()) break;
    const Eigen::MatrixX3d image = multiplyTransposed(multiply(direction));
    for (int c = 0; c < 3; ++c) {
      const double curvature = direction.col(c).dot(image.col(c));
      if (!(curvature > 0.0)) continue;
      const double step = squared[c] / curvature;
      x.col(c) += step * direction.col(c);
      residual.col(c) -= step * image.col(c);
    }
    const Eigen::RowVector3d next = residual.colwise().squaredNorm();
    for (int c = 0; c < 3; ++c) {
      const double ratio = squared[c] > 0.0 ? next[c] / squared[c] : 0.0;
      direction.col(c) = residual.col(c) + ratio * direction.col(c);
    }
    squared = next;
  }
  for (std::size_t n = 0; n < lut.nodeCount(); ++n) {
    lut._nodes[n] << static_cast<float>(x(static_cast<Eigen::Index>(n), 0)),
        static_cast<float>(x(static_cast<Eigen::Index>(n), 1)),
        static_cast<float>(x(static_cast<Eigen::Index>(n), 2)), 0.0f;
  }
  return lut;
}

ColorLut3d ColorLut3d::fit(const ColorField& field, int size, double blend, unsigned threads) {
  return fit(srgbTransform(field, blend, /*clampToGamut=*/false), size, threads);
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
  return interpolate(_nodes.data(), _size, rgb.data(), minimum, scale).head<3>().cast<double>();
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

void ColorLut3d::applyToSrgb8(std::span<const std::uint8_t> in, std::span<std::uint8_t> out,
                              int channels, unsigned threads) const {
  FixedPointLut3d(*this).apply(in, out, channels, threads);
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
