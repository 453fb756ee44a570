#pragma once
// The lossy part of baseline JPEG (ITU-T T.81), applied to an 8-bit RGB image in place, so
// that the camera model's patch colors carry real compression error without an image codec
// dependency: JFIF RGB → YCbCr, optional 4:2:0 chroma subsampling (2×2 mean, replicated on
// the way back, i.e. no "fancy upsampling"), 8×8 orthonormal DCT-II per block, quantization
// with the example tables of T.81 Annex K scaled by the IJG quality rule (quality q in
// [1, 100]: scale = 5000 / q for q < 50, else 200 − 2q; entries (t·scale + 50) / 100
// clamped to [1, 255]), dequantization, inverse DCT, YCbCr → RGB, rounding and clamping.
// The entropy coding stage is lossless and therefore skipped. Images are padded to whole
// macroblocks by edge replication, as encoders do.
#include <cstdint>
#include <span>

namespace camctl {

class JpegQuantizer {
 public:
  // Throws camctl::Error for a quality outside [1, 100].
  explicit JpegQuantizer(int quality = 90, bool subsampleChroma = true);

  int quality() const { return _quality; }
  // `rgb`: width × height interleaved R, G, B bytes, row-major. Throws camctl::Error for
  // mismatched sizes.
  void apply(std::span<std::uint8_t> rgb, int width, int height) const;

  // The scaled quantization tables (row-major 8×8) actually used.
  const std::uint16_t* lumaTable() const { return _luma; }
  const std::uint16_t* chromaTable() const { return _chroma; }

 private:
  int _quality;
  bool _subsampleChroma;
  std::uint16_t _luma[64];
  std::uint16_t _chroma[64];
};

}  // namespace camctl
