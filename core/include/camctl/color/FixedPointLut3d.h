#pragma once
// The 8-bit image path of a camctl::ColorLut3d (thesis ch. 5 §3: the baked field applied to
// video frames and PNGs, which are 8 bits per channel). Prepared once per LUT:
//   - per channel, for each of the 256 input levels, the offset of its lattice cell in the
//     node table and its fraction inside the cell in 12-bit fixed point (the float path's
//     (v − min)·scale, clamp, floor and subtraction, done once per level, not per pixel);
//   - the nodes as 16-bit integers pre-scaled to output levels (value · 255 · 2^T, T ≤ 7
//     fractional bits per level), 4 per node (RGB and a 0 pad), half the bytes of the
//     float nodes, so a 33³ table (287 KB) stays in L2.
// apply() then interpolates tetrahedrally exactly as ColorLut3d::lookup (the same
// tetrahedron choice, ffmpeg lut3d's default) in integer arithmetic — two pairwise
// multiply-adds per pixel on SSE2 — rounds to the nearest level and saturates to [0, 255]:
// within 1/255 per channel of ColorLut3d::applyToSrgb on the same levels, rounded
// (tests/core/color/FixedPointLut3dTest.cpp). Nodes beyond what 16 bits hold at T ≥ 4
// (|value| > 8, far outside any balanced color) make the table fall back to interpolating
// the float nodes per pixel, with the same tables and rounding.
//
//   const camctl::FixedPointLut3d fixed(lut);          // once per LUT (rebake)
//   fixed.apply(frameIn, frameOut, 3);                  // per 8-bit frame
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace camctl {

class ColorLut3d;

class FixedPointLut3d {
 public:
  static constexpr int kFractionBits = 12;  // fractions in [0, 4096]

  explicit FixedPointLut3d(const ColorLut3d& lut);

  // Interleaved 8-bit sRGB, `channels` bytes per pixel (3: RGB, 4: RGBA, the 4th byte
  // copied unchanged), on `threads` workers (0: all hardware threads). In place
  // (in.data() == out.data()) is allowed. Throws camctl::Error for channels other than 3
  // or 4, sizes of in and out that differ or are not a whole number of pixels, or
  // buffers that overlap without being the same.
  void apply(std::span<const std::uint8_t> in, std::span<std::uint8_t> out, int channels,
             unsigned threads = 0) const;

  int size() const { return _size; }
  // Fractional bits per output level of the integer nodes (0 when the table interpolates
  // its float nodes instead: some node lies beyond ±8).
  int nodeFractionBits() const { return _nodeBits; }
  bool usesFloatNodes() const { return _nodeBits == 0; }

 private:
  void applyFixed(const std::uint8_t* in, std::uint8_t* out, std::size_t count,
                  std::size_t stride) const;
  void applyFloat(const std::uint8_t* in, std::uint8_t* out, std::size_t count,
                  std::size_t stride) const;

  int _size = 0;
  int _nodeBits = 0;
  std::size_t _strideG = 0, _strideB = 0;
  // Per channel and input level: the cell's offset in nodes (already times the channel's
  // stride) in the high 32 bits, the fraction in [0, 2^kFractionBits] in the low ones (one
  // load per channel), and the fraction as a float (for the float-node fallback).
  std::array<std::array<std::uint64_t, 256>, 3> _level{};
  std::array<std::array<float, 256>, 3> _fraction{};
  // The tetrahedron's two inner corners (node offsets) by the 3 comparison bits
  // fr ≥ fg, fr ≥ fb, fg ≥ fb: a table read instead of arithmetic on masks.
  std::array<std::size_t, 8> _first{}, _second{};
  std::vector<std::int16_t> _nodes;         // 4 per node: r, g, b, 0 (fixed-point levels)
  std::vector<Eigen::Array4f> _floatNodes;  // the fallback only
};

}  // namespace camctl
