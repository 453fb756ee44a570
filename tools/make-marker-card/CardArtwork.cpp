#include "CardArtwork.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>
#include <utility>

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "SamplePlacement.h"
#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/sim/ColorChart.h"

namespace camctl::card {

namespace {

// Layout in card pixels (5000 px/m: 1 px = 0.2 mm). Margins of 15 px (3 mm) all round.
constexpr int kModulePx = 25;    // one tag36h11 module: 5 mm, 8 modules of black border
constexpr int kTagImageX0 = 15;  // tag 0 with its white quiet zone (10 modules): top left
constexpr int kTagImageY0 = 15;
constexpr int kTagImageX1 = 785;  // tag 1: bottom right
constexpr int kTagImageY1 = 475;
constexpr int kGridX = 280, kGridY = 15, kGridColumns = 8, kGridRows = 4;
constexpr int kGridPitch = 93, kGridGap = 10;  // patch 83 px on a dark surround
constexpr int kRampX = 625, kRampY = 410, kRampColumns = 2, kRampRows = 4;
constexpr int kRampPitchX = 70, kRampPitchY = 76, kRampGap = 10;
constexpr int kPhotoX = 15, kPhotoY = 410, kPhotoWidth = 600, kPhotoHeight = 315;
const cv::Vec3b kSurround(38, 38, 38);
const cv::Vec3b kPaper(255, 255, 255);

const char* const kGridPatches[] = {
    "SAT1", "SAT2", "SAT3", "SAT4", "SAT5", "SAT6", "SAT7", "SAT8",  // saturated row
    "A1",   "A2",   "A3",   "A4",   "A5",   "A6",   "B1",   "B2",    // classic 24
    "B3",   "B4",   "B5",   "B6",   "C1",   "C2",   "C3",   "C4",
    "C5",   "C6",   "D1",   "D2",   "D3",   "D4",   "D5",   "D6"};
const char* const kRampPatches[] = {"NEU1", "NEU2", "NEU3", "NEU4", "NEU5", "NEU6", "NEU7", "NEU8"};

void fill(cv::Mat& rgb, const PixelRect& rect, const cv::Vec3b& color) {
  rgb(cv::Rect(rect.x, rect.y, rect.width, rect.height))
      .setTo(cv::Scalar(color[0], color[1], color[2]));
}

// The 8-bit sRGB a printer is asked for: the patch's D65 Lab, clamped to the sRGB gamut.
cv::Vec3b patchColor(const ChartPatch& patch) {
  const Eigen::Vector3d srgb = labToSrgb(patch.labD65).cwiseMax(0.0).cwiseMin(1.0);
  return cv::Vec3b(static_cast<std::uint8_t>(std::lround(255.0 * srgb[0])),
                   static_cast<std::uint8_t>(std::lround(255.0 * srgb[1])),
                   static_cast<std::uint8_t>(std::lround(255.0 * srgb[2])));
}

struct FamilyDeleter {
  void operator()(apriltag_family_t* family) const { tag36h11_destroy(family); }
};

// Draws tag `id` (libapriltag's own bit pattern, quiet zone included) with its image's
// top-left corner at (x0, y0); returns the tag's outer black-border corners.
common::MarkerTag drawTag(cv::Mat& rgb, apriltag_family_t& family, int id, int x0, int y0) {
  image_u8_t* tag = apriltag_to_image(&family, id);
  if (tag == nullptr)
    throw Error(
        std::string("libapriltag could not render tag36h11 id ").append(std::to_string(id)));
  for (int my = 0; my < tag->height; ++my) {
    for (int mx = 0; mx < tag->width; ++mx) {
      const std::uint8_t value = tag->buf[my * tag->stride + mx];
      fill(rgb, {x0 + mx * kModulePx, y0 + my * kModulePx, kModulePx, kModulePx},
           cv::Vec3b(value, value, value));
    }
  }
  const int border = (family.total_width - family.width_at_border) / 2;
  image_u8_destroy(tag);
  common::MarkerTag result;
  result.id = id;
  result.size = family.width_at_border * kModulePx / CardArtwork::kPixelsPerMetre;
  const double left = x0 + border * kModulePx, top = y0 + border * kModulePx;
  const double right = left + family.width_at_border * kModulePx;
  const double bottom = top + family.width_at_border * kModulePx;
  // libapriltag maps the ideal tag's (-1, 1), (1, 1), (1, -1), (-1, -1) (x right, y down
  // in the tag image) to det->p[0..3]: bottom-left, bottom-right, top-right, top-left.
  result.corners = {
      CardArtwork::pixelEdgeToCard(left, bottom), CardArtwork::pixelEdgeToCard(right, bottom),
      CardArtwork::pixelEdgeToCard(right, top), CardArtwork::pixelEdgeToCard(left, top)};
  return result;
}

}  // namespace

Eigen::Vector2d CardArtwork::pixelCentreToCard(int u, int v) {
  return pixelEdgeToCard(u + 0.5, v + 0.5);
}

Eigen::Vector2d CardArtwork::pixelEdgeToCard(double u, double v) {
  return {u / kPixelsPerMetre - widthM() / 2.0, heightM() / 2.0 - v / kPixelsPerMetre};
}

CardArtwork CardArtwork::build(const CardSources& sources, const std::string& imageName) {
  const ColorChart chart = ColorChart::read(sources.chart);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(sources.photo, ec)) {
    throw Error(sources.photo + ": no such photograph file");
  }
  const cv::Mat photoBgr = cv::imread(sources.photo, cv::IMREAD_COLOR);
  if (photoBgr.empty()) throw Error(sources.photo + ": cannot read the photograph");
  if (photoBgr.cols < kPhotoWidth || photoBgr.rows < kPhotoHeight) {
    std::ostringstream message;
    message << sources.photo << ": the photograph is " << photoBgr.cols << "x" << photoBgr.rows
            << " px, the card needs at least " << kPhotoWidth << "x" << kPhotoHeight;
    throw Error(message.str());
  }

  CardArtwork card;
  card._rgb = cv::Mat(kHeightPx, kWidthPx, CV_8UC3, cv::Scalar(kPaper[0], kPaper[1], kPaper[2]));

  // Patch grid (ColorChecker Passport) and neutral ramp on their dark surrounds.
  fill(card._rgb,
       {kGridX, kGridY, kGridColumns * kGridPitch + kGridGap, kGridRows * kGridPitch + kGridGap},
       kSurround);
  for (int i = 0; i < kGridColumns * kGridRows; ++i) {
    const PixelRect rect{kGridX + kGridGap + (i % kGridColumns) * kGridPitch,
                         kGridY + kGridGap + (i / kGridColumns) * kGridPitch, kGridPitch - kGridGap,
                         kGridPitch - kGridGap};
    fill(card._rgb, rect, patchColor(chart.patch(kGridPatches[i])));
    card._patchRects.push_back(rect);
  }
  fill(card._rgb,
       {kRampX, kRampY, kRampColumns * kRampPitchX + kRampGap, kRampRows * kRampPitchY + kRampGap},
       kSurround);
  for (int i = 0; i < kRampColumns * kRampRows; ++i) {
    const PixelRect rect{kRampX + kRampGap + (i % kRampColumns) * kRampPitchX,
                         kRampY + kRampGap + (i / kRampColumns) * kRampPitchY,
                         kRampPitchX - kRampGap, kRampPitchY - kRampGap};
    fill(card._rgb, rect, patchColor(chart.patch(kRampPatches[i])));
    card._patchRects.push_back(rect);
  }

  // Photograph: the centred crop, one photo pixel per card pixel.
  card._photoRect = {kPhotoX, kPhotoY, kPhotoWidth, kPhotoHeight};
  const cv::Rect crop((photoBgr.cols - kPhotoWidth) / 2, (photoBgr.rows - kPhotoHeight) / 2,
                      kPhotoWidth, kPhotoHeight);
  cv::Mat photoRgb;
  cv::cvtColor(photoBgr(crop), photoRgb, cv::COLOR_BGR2RGB);
  photoRgb.copyTo(card._rgb(cv::Rect(kPhotoX, kPhotoY, kPhotoWidth, kPhotoHeight)));

  // AprilTags, drawn by libapriltag.
  std::unique_ptr<apriltag_family_t, FamilyDeleter> family(tag36h11_create());
  std::vector<common::MarkerTag> tags;
  tags.push_back(drawTag(card._rgb, *family, 0, kTagImageX0, kTagImageY0));
  tags.push_back(drawTag(card._rgb, *family, 1, kTagImageX1, kTagImageY1));

  // Equidistant sampling positions (ch. 5 §5.4).
  std::vector<SamplePlacement::Region> regions;
  for (const PixelRect& rect : card._patchRects) regions.push_back({rect, SampleRegion::Patch});
  regions.push_back({card._photoRect, SampleRegion::Photo});
  std::vector<common::CardSample> samples = SamplePlacement().place(card._rgb, regions);
  if (samples.size() < 4) throw Error("marker card: fewer than 4 sampling positions");
  card._card = common::MarkerCard(imageName, Eigen::Vector2d(widthM(), heightM()), kPixelsPerMetre,
                                  std::move(tags), kSampleWindow, std::move(samples));
  return card;
}

}  // namespace camctl::card
