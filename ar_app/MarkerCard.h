#pragma once
// The printed marker card of the AR app (thesis ch. 5 §5, Fig. 19: a known surface whose
// colors are tracked): its AprilTags, physical size and the equidistant color sampling
// positions with their digital reference colors (ch. 5 §5.2 step 1, §5.4), read from the
// card.json written by camctl-make-marker-card.
//
// Card frame: the card lies in z = 0, origin at its centre, +x right, +y up, +z out of the
// printed face toward the viewer, metres.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace camctl::ar {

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
  // Reads and validates card.json; throws camctl::Error("card 'PATH': line N: what") for
  // a missing or malformed file, a wrong format or version, an unknown tag family, tags or
  // samples outside the card, duplicate ids, or fewer than four samples.
  static MarkerCard load(const std::string& path);

  const std::string& path() const { return _path; }
  // The card image (image path resolved relative to the json); may not exist.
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
  std::string _path, _imagePath, _tagFamily = "tag36h11";
  Eigen::Vector2d _size = Eigen::Vector2d::Zero();
  double _pixelsPerMetre = 0.0;
  std::vector<MarkerTag> _tags;
  int _sampleWindow = 7;
  std::vector<CardSample> _samples;
};

}  // namespace camctl::ar
