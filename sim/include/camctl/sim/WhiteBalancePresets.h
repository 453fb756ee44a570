#pragma once
// Per-camera white-balance presets from darktable's wb_presets.json
// (/usr/share/darktable/wb_presets.json, Debian package darktable):
//
//   { "version": 1, "wb_presets": [ { "maker": "Canon", "models": [ { "model": "EOS 5D",
//     "presets": [ { "name": "Daylight", "tuning": 0, "channels": [2.0, 1, 1.5, 0] } … ] …
//
// "channels" are the camera's raw channel multipliers (R, G, B, G2) for that preset, measured
// from the camera's own metadata; "tuning" (optional, default 0) is the camera's fine-tune
// step. Malformed files (bad JSON, missing or mistyped fields, non-positive multipliers)
// throw camctl::Error naming the file and the line.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace camctl {

class JsonDocument;

struct WhiteBalancePreset {
  std::string maker;
  std::string model;
  std::string name;  // "Daylight", "Tungsten", "Cloudy", …
  int tuning = 0;
  // Raw (R, G, B) multipliers, normalized so that G = 1.
  Eigen::Vector3d multipliers = Eigen::Vector3d::Ones();

  // Multipliers relative to `neutral` (component-wise quotient): what a camera set to this
  // preset does to a scene that `neutral` renders neutral. E.g. Tungsten relative to
  // Daylight in daylight: R < 1, B > 1, a blue cast.
  Eigen::Vector3d relativeTo(const WhiteBalancePreset& neutral) const {
    return multipliers.cwiseQuotient(neutral.multipliers);
  }
};

class WhiteBalancePresets {
 public:
  static WhiteBalancePresets read(const std::string& path);
  static WhiteBalancePresets parse(std::string_view text, const std::string& sourceName);

  std::span<const WhiteBalancePreset> all() const { return _presets; }
  // Makers in file order, and the models of one maker.
  std::vector<std::string> makers() const;
  std::vector<std::string> models(std::string_view maker) const;
  // All presets of a camera, in file order; empty for an unknown camera.
  std::vector<WhiteBalancePreset> presets(std::string_view maker, std::string_view model) const;
  // The preset `name` with `tuning` of a camera; throws camctl::Error when there is none.
  const WhiteBalancePreset& find(std::string_view maker, std::string_view model,
                                 std::string_view name, int tuning = 0) const;

 private:
  static WhiteBalancePresets fromDocument(const JsonDocument& document);

  std::string _source;
  std::vector<WhiteBalancePreset> _presets;
};

}  // namespace camctl
