#include "camctl/color/FixedPointLut3d.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "camctl/Error.h"
#include "camctl/color/ColorLut3d.h"
#include "camctl/geometry/ParallelFor.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace camctl {

namespace {

constexpr int kOne = 1 << FixedPointLut3d::kFractionBits;

void validateBytes(std::span<const std::uint8_t> in, std::span<const std::uint8_t> out,
                   int channels) {
  const auto fail = [](const std::string& why) {
    throw Error(std::string("8-bit 3D LUT apply: ").append(why));
  };
  if (channels != 3 && channels != 4) {
    fail("channels must be 3 (RGB) or 4 (RGBA), got " + std::to_string(channels));
  }
  if (in.size() != out.size()) {
    fail("the input has " + std::to_string(in.size()) + " bytes but the output " +
         std::to_string(out.size()));
  }
  if (in.size() % static_cast<std::size_t>(channels) != 0) {
    fail(std::to_string(in.size()) + " bytes are not a whole number of " +
         std::to_string(channels) + "-channel pixels");
  }
  const std::less<const std::uint8_t*> before;
  if (!in.empty() && in.data() != out.data() && before(in.data(), out.data() + out.size()) &&
      before(out.data(), in.data() + in.size())) {
    fail("the input and output buffers overlap without being the same buffer");
  }
}

// Weights of the tetrahedral interpolation (ch. 5 §3; Kasson et al. 1995; ColorLut3d.cpp
// `tetrahedral`): the cell split along its 000–111 diagonal, the corners 000, the axis of
// the largest fraction, all axes but that of the smallest, and 111, weighted
// 1 − high, high − middle, middle − low, low. Where fractions tie, the corner the two
// choices disagree on gets weight 0, so the result does not depend on the choice.
// Branch-free integer min/max (on noisy footage the order of the fractions changes
// unpredictably from pixel to pixel: a mispredicted branch per pixel doubles the time).
inline std::int32_t largest(std::int32_t a, std::int32_t b) {
  return a ^ ((a ^ b) & -static_cast<std::int32_t>(a < b));
}
inline std::int32_t smallest(std::int32_t a, std::int32_t b) {
  return b ^ ((a ^ b) & -static_cast<std::int32_t>(a < b));
}

inline unsigned orderBits(auto fr, auto fg, auto fb) {
  return static_cast<unsigned>(fr >= fg) | (static_cast<unsigned>(fr >= fb) << 1) |
         (static_cast<unsigned>(fg >= fb) << 2);
}

}  // namespace

FixedPointLut3d::FixedPointLut3d(const ColorLut3d& lut) : _size(lut.size()) {
  const std::size_t n = static_cast<std::size_t>(_size);
  _strideG = n;
  _strideB = n * n;
  const std::size_t strides[3] = {1, _strideG, _strideB};
  for (int c = 0; c < 3; ++c) {
    const double minimum = lut.domainMin()[c];
    const double scale = (_size - 1) / (lut.domainMax()[c] - minimum);
    for (int level = 0; level < 256; ++level) {
      // The float path's lattice coordinate (clamped onto the domain), once per level.
      const double u = std::clamp((level / 255.0 - minimum) * scale, 0.0, double(_size - 1));
      const int cell = std::min(static_cast<int>(u), _size - 2);
      const std::uint64_t offset = static_cast<std::uint64_t>(cell) * strides[c];
      _level[c][level] =
          (offset << 32) | static_cast<std::uint64_t>(std::lround((u - cell) * kOne));
      _fraction[c][level] = static_cast<float>(u - cell);
    }
  }
  for (unsigned bits = 0; bits < 8; ++bits) {
    const bool rg = bits & 1, rb = bits & 2, gb = bits & 4;  // fr ≥ fg, fr ≥ fb, fg ≥ fb
    // The axis of the largest fraction: red if it is ≥ both, else green if ≥ blue, else blue.
    const std::size_t high = rg && rb ? 1 : gb ? _strideG : _strideB;
    // The axis of the smallest: red if below both, else green if below blue, else blue.
    const std::size_t low = !rg && !rb ? 1 : !gb ? _strideG : _strideB;
    _first[bits] = high;
    _second[bits] = 1 + _strideG + _strideB - low;
  }
  float largest = 0.0f;
  bool finite = true;
  for (std::size_t i = 0; i < lut.nodeCount(); ++i) {
    const Eigen::Vector3f node = lut.node(i);
    finite = finite && node.allFinite();
    largest = std::max(largest, node.cwiseAbs().maxCoeff());
  }
  // The most fractional bits per output level that keep every node in an int16.
  _nodeBits = 0;
  for (int bits = 7; bits >= 4 && finite; --bits) {
    if (std::lround(double(largest) * 255.0 * (1 << bits)) <= 32767) {
      _nodeBits = bits;
      break;
    }
  }
  if (_nodeBits == 0) {
    _floatNodes.resize(lut.nodeCount());
    for (std::size_t i = 0; i < lut.nodeCount(); ++i) {
      const Eigen::Vector3f node = lut.node(i);
      _floatNodes[i] = Eigen::Array4f(node.x(), node.y(), node.z(), 0.0f);
    }
    return;
  }
  const double nodeScale = 255.0 * (1 << _nodeBits);
  _nodes.assign(4 * lut.nodeCount(), 0);
  for (std::size_t i = 0; i < lut.nodeCount(); ++i) {
    const Eigen::Vector3f node = lut.node(i);
    for (int c = 0; c < 3; ++c) {
      _nodes[4 * i + c] = static_cast<std::int16_t>(std::lround(double(node[c]) * nodeScale));
    }
  }
}

void FixedPointLut3d::applyFixed(const std::uint8_t* in, std::uint8_t* out, std::size_t count,
                                 std::size_t stride) const {
  const std::int16_t* nodes = _nodes.data();
  const std::size_t diagonal = 4 * (1 + _strideG + _strideB);
  const int shift = kFractionBits + _nodeBits;
  const auto& levelR = _level[0];
  const auto& levelG = _level[1];
  const auto& levelB = _level[2];
#if defined(__SSE2__)
  const __m128i half = _mm_set1_epi32(1 << (shift - 1));
  const __m128i shiftCount = _mm_cvtsi32_si128(shift);
#endif
  for (std::size_t p = 0; p < count; ++p) {
    const std::uint8_t* source = in + p * stride;
    std::uint8_t* destination = out + p * stride;
    const std::uint64_t er = levelR[source[0]], eg = levelG[source[1]], eb = levelB[source[2]];
    const std::uint8_t alpha = stride == 4 ? source[3] : 0;
    const auto fraction = [](std::uint64_t entry) {
      return static_cast<std::int32_t>(entry & 0xffffffffu);
    };
    const std::int32_t fr = fraction(er), fg = fraction(eg), fb = fraction(eb);
    const std::int32_t high = largest(fr, largest(fg, fb));
    const std::int32_t low = smallest(fr, smallest(fg, fb));
    const std::int32_t middle = fr + fg + fb - high - low;
    const unsigned order = orderBits(fr, fg, fb);
    const std::int16_t* q = nodes + 4 * ((er >> 32) + (eg >> 32) + (eb >> 32));
    const std::int16_t* first = q + 4 * _first[order];
    const std::int16_t* second = q + 4 * _second[order];
    const std::int32_t w0 = kOne - high, w1 = high - middle, w2 = middle - low, w3 = low;
#if defined(__SSE2__)
    // (q000, first) and (second, q111) interleaved per channel, each pair summed by one
    // pmaddwd with its two weights: Σ w·q in 32 bits (|Σ| ≤ 2^12 · 2^15).
    const __m128i n0 = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(q));
    const __m128i n1 = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(first));
    const __m128i n2 = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(second));
    const __m128i n3 = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(q + diagonal));
    const auto pair = [](std::int32_t low16, std::int32_t high16) {
      return _mm_set1_epi32(static_cast<int>((static_cast<std::uint32_t>(high16) << 16) |
                                             static_cast<std::uint32_t>(low16)));
    };
    __m128i sum = _mm_add_epi32(_mm_madd_epi16(_mm_unpacklo_epi16(n0, n1), pair(w0, w1)),
                                _mm_madd_epi16(_mm_unpacklo_epi16(n2, n3), pair(w2, w3)));
    sum = _mm_sra_epi32(_mm_add_epi32(sum, half), shiftCount);  // round half up
    const __m128i words = _mm_packs_epi32(sum, sum);
    const std::uint32_t levels =
        static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_packus_epi16(words, words)));  // clamp
    destination[0] = static_cast<std::uint8_t>(levels);
    destination[1] = static_cast<std::uint8_t>(levels >> 8);
    destination[2] = static_cast<std::uint8_t>(levels >> 16);
#else
    for (int c = 0; c < 3; ++c) {
      const std::int32_t sum = w0 * q[c] + w1 * first[c] + w2 * second[c] + w3 * q[diagonal + c];
      destination[c] = static_cast<std::uint8_t>(
          std::clamp((sum + (std::int32_t{1} << (shift - 1))) >> shift, 0, 255));
    }
#endif
    if (stride == 4) destination[3] = alpha;
  }
}

void FixedPointLut3d::applyFloat(const std::uint8_t* in, std::uint8_t* out, std::size_t count,
                                 std::size_t stride) const {
  const Eigen::Array4f* nodes = _floatNodes.data();
  const std::size_t diagonal = 1 + _strideG + _strideB;
  for (std::size_t p = 0; p < count; ++p) {
    const std::uint8_t* source = in + p * stride;
    std::uint8_t* destination = out + p * stride;
    const std::uint8_t r = source[0], g = source[1], b = source[2];
    const std::uint8_t alpha = stride == 4 ? source[3] : 0;
    const float fr = _fraction[0][r], fg = _fraction[1][g], fb = _fraction[2][b];
    const float high = std::max(fr, std::max(fg, fb));
    const float low = std::min(fr, std::min(fg, fb));
    const float middle = fr + fg + fb - high - low;
    const unsigned order = orderBits(fr, fg, fb);
    const Eigen::Array4f* q =
        nodes + (_level[0][r] >> 32) + (_level[1][g] >> 32) + (_level[2][b] >> 32);
    const Eigen::Array4f result = (1.0f - high) * q[0] + (high - middle) * q[_first[order]] +
                                  (middle - low) * q[_second[order]] + low * q[diagonal];
    for (int c = 0; c < 3; ++c) {
      // Clamped as applyToSrgb does; NaN (a NaN node) comes out as 0.
      const float value = result[c] > 0.0f ? std::min(result[c], 1.0f) : 0.0f;
      destination[c] = static_cast<std::uint8_t>(255.0f * value + 0.5f);
    }
    if (stride == 4) destination[3] = alpha;
  }
}

void FixedPointLut3d::apply(std::span<const std::uint8_t> in, std::span<std::uint8_t> out,
                            int channels, unsigned threads) const {
  validateBytes(in, out, channels);
  const std::size_t stride = static_cast<std::size_t>(channels);
  const std::size_t pixels = in.size() / stride;
  constexpr std::size_t kBlock = 16384;  // pixels per work item
  parallelFor(
      (pixels + kBlock - 1) / kBlock, threads,
      [&](std::size_t block) {
        const std::size_t begin = block * kBlock;
        const std::size_t count = std::min(kBlock, pixels - begin);
        if (usesFloatNodes()) {
          applyFloat(in.data() + begin * stride, out.data() + begin * stride, count, stride);
        } else {
          applyFixed(in.data() + begin * stride, out.data() + begin * stride, count, stride);
        }
      },
      1);
}

}  // namespace camctl
