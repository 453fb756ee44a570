#pragma once
// What camctl-make-sample-video needs of a marker card: card.json (the format of
// media/marker/README.md, written by camctl-make-marker-card) and its image.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace camctl::samplevideo {

struct CardTag {
  int id = 0;
  double sizeM = 0.0;
  std::array<Eigen::Vector2d, 4> cornersM;  // card frame, libapriltag corner order
};

struct CardSampleRef {
  int id = 0;
  Eigen::Vector2d positionM;
  Eigen::Vector3d srgb;  // 0-255
};

struct CardDescription {
  std::string jsonPath;
  std::string imagePath;  // resolved relative to the json
  Eigen::Vector2d sizeM = Eigen::Vector2d::Zero();
  double pixelsPerMetre = 0.0;
  int sampleWindow = 7;
  std::vector<CardTag> tags;
  std::vector<CardSampleRef> samples;

  // Throws camctl::Error("card 'PATH': …") for a missing or malformed file or image.
  static CardDescription read(const std::string& path);
};

}  // namespace camctl::samplevideo
