#include "camctl/sim/JpegQuantizer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "camctl/Error.h"

namespace camctl {

namespace {

// ITU-T T.81 Annex K, Tables K.1 (luminance) and K.2 (chrominance), row-major.
constexpr std::array<int, 64> kLumaBase = {
    16, 11, 10, 16, 24,  40,  51,  61,  12, 12, 14, 19, 26,  58,  60,  55,
    14, 13, 16, 24, 40,  57,  69,  56,  14, 17, 22, 29, 51,  87,  80,  62,
    18, 22, 37, 56, 68,  109, 103, 77,  24, 35, 55, 64, 81,  104, 113, 92,
    49, 64, 78, 87, 103, 121, 120, 101, 72, 92, 95, 98, 112, 100, 103, 99};
constexpr std::array<int, 64> kChromaBase = {
    17, 18, 24, 47, 99, 99, 99, 99, 18, 21, 26, 66, 99, 99, 99, 99, 24, 26, 56, 99, 99, 99,
    99, 99, 47, 66, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99,
    99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99};

// Orthonormal DCT-II basis: basis[u][x] = c(u) cos((2x + 1) u π / 16).
struct DctBasis {
  double value[8][8];
  DctBasis() {
    for (int u = 0; u < 8; ++u) {
      const double scale = u == 0 ? std::sqrt(1.0 / 8.0) : std::sqrt(2.0 / 8.0);
      for (int x = 0; x < 8; ++x) {
        value[u][x] = scale * std::cos((2.0 * x + 1.0) * u * std::numbers::pi / 16.0);
      }
    }
  }
};

const DctBasis& basis() {
  static const DctBasis instance;
  return instance;
}

// One plane (values 0…255), width and height multiples of 8: DCT, quantize, dequantize,
// inverse DCT, per 8×8 block.
void quantizePlane(std::vector<double>& plane, int width, int height, const std::uint16_t* table) {
  const auto& b = basis().value;
  double block[8][8];
  double temp[8][8];
  for (int by = 0; by < height; by += 8) {
    for (int bx = 0; bx < width; bx += 8) {
      for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
          block[y][x] = plane[static_cast<std::size_t>((by + y) * width + bx + x)] - 128.0;
        }
      }
      // Forward: rows then columns.
      for (int y = 0; y < 8; ++y) {
        for (int u = 0; u < 8; ++u) {
          double sum = 0.0;
          for (int x = 0; x < 8; ++x) sum += b[u][x] * block[y][x];
          temp[y][u] = sum;
        }
      }
      for (int u = 0; u < 8; ++u) {
        for (int v = 0; v < 8; ++v) {
          double sum = 0.0;
          for (int y = 0; y < 8; ++y) sum += b[v][y] * temp[y][u];
          const double q = table[v * 8 + u];
          block[v][u] = std::round(sum / q) * q;
        }
      }
      // Inverse: columns then rows.
      for (int u = 0; u < 8; ++u) {
        for (int y = 0; y < 8; ++y) {
          double sum = 0.0;
          for (int v = 0; v < 8; ++v) sum += b[v][y] * block[v][u];
          temp[y][u] = sum;
        }
      }
      for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
          double sum = 0.0;
          for (int u = 0; u < 8; ++u) sum += b[u][x] * temp[y][u];
          plane[static_cast<std::size_t>((by + y) * width + bx + x)] = sum + 128.0;
        }
      }
    }
  }
}

}  // namespace

JpegQuantizer::JpegQuantizer(int quality, bool subsampleChroma)
    : _quality(quality), _subsampleChroma(subsampleChroma) {
  if (quality < 1 || quality > 100) {
    std::ostringstream message;
    message << "JPEG quantizer: the quality must lie in [1, 100], got " << quality;
    throw Error(message.str());
  }
  const int scale = quality < 50 ? 5000 / quality : 200 - 2 * quality;
  for (int i = 0; i < 64; ++i) {
    _luma[i] = static_cast<std::uint16_t>(std::clamp((kLumaBase[i] * scale + 50) / 100, 1, 255));
    _chroma[i] =
        static_cast<std::uint16_t>(std::clamp((kChromaBase[i] * scale + 50) / 100, 1, 255));
  }
}

void JpegQuantizer::apply(std::span<std::uint8_t> rgb, int width, int height) const {
  if (width <= 0 || height <= 0 ||
      rgb.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3) {
    std::ostringstream message;
    message << "JPEG quantizer: an RGB image of " << width << "×" << height << " needs "
            << static_cast<long long>(width) * height * 3 << " bytes, got " << rgb.size();
    throw Error(message.str());
  }
  // Pad to whole 16×16 macroblocks (edge replication).
  const int paddedWidth = (width + 15) / 16 * 16;
  const int paddedHeight = (height + 15) / 16 * 16;
  const std::size_t count = static_cast<std::size_t>(paddedWidth) * paddedHeight;
  std::vector<double> luma(count), cb(count), cr(count);
  for (int y = 0; y < paddedHeight; ++y) {
    const int sy = std::min(y, height - 1);
    for (int x = 0; x < paddedWidth; ++x) {
      const int sx = std::min(x, width - 1);
      const std::size_t s = (static_cast<std::size_t>(sy) * width + sx) * 3;
      const double r = rgb[s], g = rgb[s + 1], b = rgb[s + 2];
      const std::size_t d = static_cast<std::size_t>(y) * paddedWidth + x;
      // JFIF (T.871) full-range YCbCr.
      luma[d] = 0.299 * r + 0.587 * g + 0.114 * b;
      cb[d] = -0.168736 * r - 0.331264 * g + 0.5 * b + 128.0;
      cr[d] = 0.5 * r - 0.418688 * g - 0.081312 * b + 128.0;
    }
  }
  quantizePlane(luma, paddedWidth, paddedHeight, _luma);
  if (_subsampleChroma) {
    const int cw = paddedWidth / 2;
    const int ch = paddedHeight / 2;
    for (std::vector<double>* plane : {&cb, &cr}) {
      std::vector<double> small(static_cast<std::size_t>(cw) * ch);
      for (int y = 0; y < ch; ++y) {
        for (int x = 0; x < cw; ++x) {
          const std::size_t p = static_cast<std::size_t>(2 * y) * paddedWidth + 2 * x;
          small[static_cast<std::size_t>(y) * cw + x] =
              0.25 * ((*plane)[p] + (*plane)[p + 1] + (*plane)[p + paddedWidth] +
                      (*plane)[p + paddedWidth + 1]);
        }
      }
      quantizePlane(small, cw, ch, _chroma);
      for (int y = 0; y < paddedHeight; ++y) {
        for (int x = 0; x < paddedWidth; ++x) {
          (*plane)[static_cast<std::size_t>(y) * paddedWidth + x] =
              small[static_cast<std::size_t>(y / 2) * cw + x / 2];
        }
      }
    }
  } else {
    quantizePlane(cb, paddedWidth, paddedHeight, _chroma);
    quantizePlane(cr, paddedWidth, paddedHeight, _chroma);
  }
  auto toByte = [](double v) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
  };
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t d = static_cast<std::size_t>(y) * paddedWidth + x;
      const double yy = luma[d], u = cb[d] - 128.0, v = cr[d] - 128.0;
      const std::size_t s = (static_cast<std::size_t>(y) * width + x) * 3;
      rgb[s] = toByte(yy + 1.402 * v);
      rgb[s + 1] = toByte(yy - 0.344136 * u - 0.714136 * v);
      rgb[s + 2] = toByte(yy + 1.772 * u);
    }
  }
}

}  // namespace camctl
