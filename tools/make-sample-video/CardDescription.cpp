#include "CardDescription.h"

#include <filesystem>

#include "camctl/Error.h"
#include "camctl/color/JsonValue.h"

namespace camctl::samplevideo {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw Error(std::string("card '").append(path).append("': ").append(why));
}

const JsonValue& member(const JsonValue& object, const char* key, JsonValue::Type type,
                        const std::string& path) {
  const JsonValue* value = object.find(key);
  if (value == nullptr || value->type() != type) {
    fail(path, std::string("line ")
                   .append(std::to_string(object.line()))
                   .append(": missing or mistyped \"")
                   .append(key)
                   .append("\""));
  }
  return *value;
}

Eigen::Vector2d pair(const JsonValue& value, const std::string& path) {
  if (!value.isArray() || value.items().size() != 2 || !value.items()[0].isNumber() ||
      !value.items()[1].isNumber()) {
    fail(path,
         std::string("line ").append(std::to_string(value.line())).append(": expected [x, y]"));
  }
  return {value.items()[0].number(), value.items()[1].number()};
}

}  // namespace

CardDescription CardDescription::read(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail(path, "no such file");
  JsonValue doc;
  try {
    doc = JsonValue::read(path);
  } catch (const Error& error) {
    fail(path, error.what());
  }
  using Type = JsonValue::Type;
  if (!doc.isObject()) fail(path, "not a JSON object");
  if (member(doc, "format", Type::String, path).string() != "camctl-marker-card") {
    fail(path, "format is not \"camctl-marker-card\"");
  }
  if (member(doc, "version", Type::Number, path).number() != 1.0) fail(path, "not version 1");
  if (member(doc, "tag_family", Type::String, path).string() != "tag36h11") {
    fail(path, "tag_family is not tag36h11");
  }
  CardDescription card;
  card.jsonPath = path;
  card.imagePath = (std::filesystem::path(path).parent_path() /
                    member(doc, "image", Type::String, path).string())
                       .string();
  card.sizeM = pair(member(doc, "size_m", Type::Array, path), path);
  card.pixelsPerMetre = member(doc, "pixels_per_metre", Type::Number, path).number();
  card.sampleWindow = static_cast<int>(member(doc, "sample_window", Type::Number, path).number());
  if (!(card.sizeM.minCoeff() > 0.0) || !(card.pixelsPerMetre > 0.0) || card.sampleWindow < 1) {
    fail(path, "size_m, pixels_per_metre and sample_window must be positive");
  }
  for (const JsonValue& t : member(doc, "tags", Type::Array, path).items()) {
    CardTag tag;
    tag.id = static_cast<int>(member(t, "id", Type::Number, path).number());
    tag.sizeM = member(t, "size_m", Type::Number, path).number();
    const JsonValue& corners = member(t, "corners_m", Type::Array, path);
    if (corners.items().size() != 4) fail(path, "a tag needs 4 corners_m");
    for (int c = 0; c < 4; ++c) tag.cornersM[c] = pair(corners.items()[c], path);
    card.tags.push_back(tag);
  }
  for (const JsonValue& s : member(doc, "samples", Type::Array, path).items()) {
    CardSampleRef sample;
    sample.id = static_cast<int>(member(s, "id", Type::Number, path).number());
    sample.positionM = pair(member(s, "position_m", Type::Array, path), path);
    const JsonValue& rgb = member(s, "srgb", Type::Array, path);
    if (rgb.items().size() != 3) fail(path, "srgb needs 3 values");
    for (int k = 0; k < 3; ++k) sample.srgb[k] = rgb.items()[k].number();
    card.samples.push_back(sample);
  }
  if (card.tags.empty()) fail(path, "no tags");
  if (card.samples.empty()) fail(path, "no samples");
  if (!std::filesystem::is_regular_file(card.imagePath, ec)) {
    fail(path, std::string("image '").append(card.imagePath).append("' does not exist"));
  }
  return card;
}

}  // namespace camctl::samplevideo
