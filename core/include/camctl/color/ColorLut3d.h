#pragma once
// A 3D color lookup table: an N³ lattice of output colors over a box of input colors,
// applied by tetrahedral interpolation (ffmpeg lut3d's default). Baking a ColorField (or any color
// transform) into one turns the O(n) per-pixel field evaluation into 4 table reads, the form
// ffmpeg's lut3d, OpenColorIO, editors and a GPU 3D texture consume (issue 7 item 3). Inputs and
// outputs are encoded sRGB; the lattice is stored red-fastest, the .cube order
// (camctl/color/CubeFile.h).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace camctl {

class AffineColorMap;
class ColorField;

// A transform of one encoded sRGB color (what a LUT tabulates).
using SrgbTransform = std::function<Eigen::Vector3d(const Eigen::Vector3d&)>;

// sRGB -> Lab -> e + blend·v(e) -> sRGB, clamped to [0, 1] (exactly what
// ColorField::applyToSrgb does per pixel) or, with clampToGamut = false, not clamped. The
// field must outlive the returned function.
SrgbTransform srgbTransform(const ColorField& field, double blend = 1.0, bool clampToGamut = true);
// The same for an affine map (Lab in, Lab out; see AffineColorMap::apply).
SrgbTransform srgbTransform(const AffineColorMap& map, bool clampToGamut = true);

class ColorLut3d {
 public:
  static constexpr int kMinimumSize = 2;
  static constexpr int kMaximumSize = 256;  // the .cube specification's limit

  // The identity LUT of `size`³ nodes over [domainMin, domainMax]. Throws camctl::Error
  // for a size outside [2, 256] or an empty/non-finite domain.
  explicit ColorLut3d(int size, const Eigen::Vector3d& domainMin = Eigen::Vector3d::Zero(),
                      const Eigen::Vector3d& domainMax = Eigen::Vector3d::Ones());

  // Tabulates `transform` at every node, on `threads` workers (0: all hardware threads).
  static ColorLut3d bake(const SrgbTransform& transform, int size, unsigned threads = 0,
                         const Eigen::Vector3d& domainMin = Eigen::Vector3d::Zero(),
                         const Eigen::Vector3d& domainMax = Eigen::Vector3d::Ones());
  // The field (and blend factor) over the unit sRGB cube. The nodes hold the unclamped
  // result, so outputs beyond the gamut stay smooth across the lattice and are clamped
  // only after the interpolation (by applyToSrgb, or by ffmpeg & co. on output): clamping
  // first would put the clamp's kink inside the cells, the largest LUT error by far.
  static ColorLut3d bake(const ColorField& field, int size, double blend = 1.0,
                         unsigned threads = 0);

  // Least-squares baking: the node outputs that make the tetrahedral interpolant fit
  // `transform` best in the least-squares sense on the lattice of twice the resolution
  // (the nodes and the midpoints of the cells' edges, face and space diagonals: 8× the
  // samples of bake()), instead of taking the transform's values at the nodes. The LUT is
  // still an ordinary one (ffmpeg's tetrahedral lut3d reproduces it exactly); its error
  // between the nodes is spread around them, which lowers the largest one (bench_color:
  // max ΔE2000 0.57 → 0.48 at 33³ for a 50-reference Shepard field) at ~10× the bake time.
  // Solved by conjugate gradients on the normal equations, started from bake()'s nodes.
  static ColorLut3d fit(const SrgbTransform& transform, int size, unsigned threads = 0,
                        const Eigen::Vector3d& domainMin = Eigen::Vector3d::Zero(),
                        const Eigen::Vector3d& domainMax = Eigen::Vector3d::Ones());
  static ColorLut3d fit(const ColorField& field, int size, double blend = 1.0,
                        unsigned threads = 0);

  int size() const { return _size; }
  std::size_t nodeCount() const { return static_cast<std::size_t>(_size) * _size * _size; }
  const Eigen::Vector3d& domainMin() const { return _domainMin; }
  const Eigen::Vector3d& domainMax() const { return _domainMax; }

  // Node (r, g, b), each index in [0, size): red varies fastest in the flat table.
  std::size_t nodeIndex(int r, int g, int b) const {
    return static_cast<std::size_t>(r) + static_cast<std::size_t>(_size) * (g + _size * b);
  }
  Eigen::Vector3d nodeInput(int r, int g, int b) const;
  Eigen::Vector3f node(int r, int g, int b) const { return node(nodeIndex(r, g, b)); }
  // Node by its flat (red-fastest) index in [0, nodeCount()).
  Eigen::Vector3f node(std::size_t index) const { return _nodes[index].head<3>(); }
  void setNode(int r, int g, int b, const Eigen::Vector3f& output);

  // Tetrahedral interpolation (the cell split along its 000–111 diagonal into 6
  // tetrahedra; ffmpeg lut3d's default "interp=tetrahedral", and ColorBalancePass's LUT
  // shader); inputs outside the domain are clamped onto it, the output is
  // what the nodes give (not clamped).
  Eigen::Vector3d lookup(const Eigen::Vector3d& rgb) const;
  // Whole buffers (camctl/color/SrgbPixels.h layout, 3 or 4 channels, alpha copied), in
  // place allowed; the outputs are clamped to [0, 1] like every sRGB buffer path.
  void applyToSrgb(std::span<const float> in, std::span<float> out, int channels,
                   unsigned threads = 0) const;
  // The same for 8-bit buffers (video frames, PNGs; 3 or 4 bytes per pixel, alpha copied,
  // in place allowed), in fixed point through a camctl::FixedPointLut3d prepared for this
  // call (camctl/color/FixedPointLut3d.h: ~0.1 ms for 33³, ~1 ms for 65³); within 1/255
  // per channel of applyToSrgb on the same levels, rounded. Code that applies one LUT to
  // many frames prepares the FixedPointLut3d once and calls its apply(). Throws
  // camctl::Error for channels other than 3 or 4, or buffers of different or partial sizes.
  void applyToSrgb8(std::span<const std::uint8_t> in, std::span<std::uint8_t> out, int channels,
                    unsigned threads = 0) const;

  // Same size, domain and node outputs.
  bool operator==(const ColorLut3d& other) const;

 private:
  int _size = 0;
  Eigen::Vector3d _domainMin;
  Eigen::Vector3d _domainMax;
  // One RGB output per node, padded to 4 floats so that the interpolation runs on SIMD
  // lanes (the 4th lane is 0).
  std::vector<Eigen::Array4f> _nodes;
};

// How far a LUT strays from the transform it tabulates: both are evaluated at `samples`
// uniformly random colors of the LUT's domain (a fixed seed, so the figure is
// reproducible; random rather than a lattice so no sample can sit on the LUT's nodes) and
// compared in CIE Lab as displayed: both outputs clamped to [0, 1], as applyToSrgb does.
struct LutError {
  double maxDeltaE2000 = 0.0;
  double meanDeltaE2000 = 0.0;
  double maxDeltaE76 = 0.0;
  double meanDeltaE76 = 0.0;
  std::size_t samples = 0;
};

LutError measureLutError(const ColorLut3d& lut, const SrgbTransform& reference,
                         std::size_t samples = 20000, unsigned threads = 0);

}  // namespace camctl
