#pragma once
// The printed marker card of the AR app (thesis ch. 5 §5, Fig. 19: a known surface whose
// colors are tracked, "like the cover of a book", §5.3): its AprilTags, physical size and
// the equidistant color sampling positions with their digital reference colors (ch. 5
// §5.2 step 1, §5.4), as card.json (format "camctl-marker-card", version 1; see
// media/marker/README.md). camctl-make-marker-card writes it, camctl-ar and the sample
// video generator read it.
//
// Card frame: the card lies in z = 0, origin at its centre, +x right, +y up, +z out of the
// printed face toward the viewer, metres.
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace camctl::common {

struct MarkerTag {
  int id = 0;
  double size = 0.0;  // outer edge of the black border, metres
  // Card-frame (x, y) of the four outer border corners, in libapriltag's detection order
  // (apriltag_detection_t::p[0..3]).
  std::array<Eigen::Vector2d, 4> corners;
};

struct CardSample {
  int id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // card frame, metres
  Eigen::Vector3d srgb = Eigen::Vector3d::Zero();      // digital color, sRGB 0–255
  std::string region;                                  // "patch" or "photo"
};

class MarkerCard {
 public:
  MarkerCard() = default;
  // A card as its generator describes it; `image` is the card image's name relative to
  // the card.json it will be written to.
  MarkerCard(std::string image, const Eigen::Vector2d& size, double pixelsPerMetre,
             std::vector<MarkerTag> tags, int sampleWindow, std::vector<CardSample> samples);

  // Reads and validates card.json; throws camctl::Error("card 'PATH': at FIELD: what") for
  // a missing or malformed file, a wrong format or version, an unknown tag family, tags or
  // samples outside the card, duplicate ids, or fewer than four samples.
  static MarkerCard load(const std::string& path);
  // load() of card.json text already in memory; `path` names it in errors and locates the
  // image.
  static MarkerCard parse(std::string_view text, const std::string& path);
  // card.json text: one tag or sample per line, sizes with 3 decimals, positions 4, sRGB 3.
  std::string toJson() const;
  // Writes toJson() to `path` atomically (common/OutputFiles.h).
  void save(const std::filesystem::path& path) const;

  // The file it was read from (empty for a generated card).
  const std::string& path() const { return _path; }
  // The card image as card.json names it, and resolved relative to the json (may not
  // exist; for a generated card, the name itself).
  const std::string& image() const { return _image; }
  const std::string& imagePath() const { return _imagePath; }
  const Eigen::Vector2d& size() const { return _size; }  // width, height in metres
  double pixelsPerMetre() const { return _pixelsPerMetre; }
  const std::string& tagFamily() const { return _tagFamily; }
  const std::vector<MarkerTag>& tags() const { return _tags; }
  const MarkerTag* findTag(int id) const;
  int sampleWindow() const { return _sampleWindow; }
  const std::vector<CardSample>& samples() const { return _samples; }
  // The samples' digital colors in CIE Lab (D65).
  std::vector<Eigen::Vector3d> digitalLab() const;
  // Index of the sample with this id, or -1.
  int sampleIndex(int id) const;

 private:
  std::string _path, _image, _imagePath, _tagFamily = "tag36h11";
  Eigen::Vector2d _size = Eigen::Vector2d::Zero();
  double _pixelsPerMetre = 0.0;
  std::vector<MarkerTag> _tags;
  int _sampleWindow = 7;
  std::vector<CardSample> _samples;
};

}  // namespace camctl::common
