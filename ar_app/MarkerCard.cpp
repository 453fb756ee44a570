#include "MarkerCard.h"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/color/JsonValue.h"

namespace camctl::ar {

namespace {

using Type = JsonValue::Type;

class Reader {
 public:
  explicit Reader(std::string path) : _path(std::move(path)) {}

  [[noreturn]] void fail(const JsonValue& at, const std::string& what) const {
    std::ostringstream message;
    message << "card '" << _path << "': line " << at.line() << ": " << what;
    throw Error(message.str());
  }

  const JsonValue& member(const JsonValue& object, const char* key, Type type) const {
    const JsonValue* value = object.find(key);
    if (!value) fail(object, std::string("missing \"").append(key).append("\""));
    if (value->type() != type) {
      fail(*value, std::string("\"")
                       .append(key)
                       .append("\" must be ")
                       .append(JsonValue::typeName(type))
                       .append(", not ")
                       .append(JsonValue::typeName(value->type())));
    }
    return *value;
  }

  double number(const JsonValue& value, const char* what) const {
    if (!value.isNumber() || !std::isfinite(value.number()))
      fail(value, std::string(what).append(" must be a finite number"));
    return value.number();
  }

  template <int N>
  Eigen::Matrix<double, N, 1> vector(const JsonValue& value, const char* what) const {
    if (!value.isArray() || value.items().size() != N) {
      fail(value, std::string(what)
                      .append(" must be an array of ")
                      .append(std::to_string(N))
                      .append(" numbers"));
    }
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = number(value.items()[i], what);
    return v;
  }

  int integer(const JsonValue& value, const char* what) const {
    const double v = number(value, what);
    if (v != std::floor(v) || std::abs(v) > 1e9)
      fail(value, std::string(what).append(" must be an integer"));
    return static_cast<int>(v);
  }

 private:
  std::string _path;
};

bool insideCard(const Eigen::Vector2d& p, const Eigen::Vector2d& size) {
  return std::abs(p.x()) <= 0.5 * size.x() + 1e-9 && std::abs(p.y()) <= 0.5 * size.y() + 1e-9;
}

}  // namespace

MarkerCard MarkerCard::load(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw Error("card '" + path + "': no such file");
  JsonValue document;
  try {
    document = JsonValue::read(path);
  } catch (const Error& e) {
    throw Error("card '" + path + "': " + e.what());
  }
  const Reader reader(path);
  if (!document.isObject()) reader.fail(document, "the document must be a JSON object");
  MarkerCard card;
  card._path = path;
  const JsonValue& format = reader.member(document, "format", Type::String);
  if (format.string() != "camctl-marker-card")
    reader.fail(format, "format must be \"camctl-marker-card\", not \"" + format.string() + "\"");
  const JsonValue& version = reader.member(document, "version", Type::Number);
  if (reader.integer(version, "version") != 1)
    reader.fail(version, "unsupported version " + std::to_string(version.number()));

  const JsonValue& image = reader.member(document, "image", Type::String);
  card._imagePath =
      (std::filesystem::path(path).parent_path() / std::filesystem::path(image.string())).string();
  const JsonValue& size = reader.member(document, "size_m", Type::Array);
  card._size = reader.vector<2>(size, "size_m");
  if (!(card._size.x() > 0.0 && card._size.y() > 0.0 && card._size.maxCoeff() < 10.0))
    reader.fail(size, "size_m must be two positive sizes in metres (below 10 m)");
  const JsonValue& ppm = reader.member(document, "pixels_per_metre", Type::Number);
  card._pixelsPerMetre = reader.number(ppm, "pixels_per_metre");
  if (card._pixelsPerMetre <= 0.0) reader.fail(ppm, "pixels_per_metre must be positive");
  const JsonValue& family = reader.member(document, "tag_family", Type::String);
  card._tagFamily = family.string();
  if (card._tagFamily != "tag36h11")
    reader.fail(family, "tag family \"" + card._tagFamily + "\" is not supported (use tag36h11)");
  const JsonValue& window = reader.member(document, "sample_window", Type::Number);
  card._sampleWindow = reader.integer(window, "sample_window");
  if (card._sampleWindow < 1 || card._sampleWindow > 63 || card._sampleWindow % 2 == 0)
    reader.fail(window, "sample_window must be an odd number of pixels in [1, 63]");

  std::set<int> tagIds;
  const JsonValue& tags = reader.member(document, "tags", Type::Array);
  if (tags.items().empty()) reader.fail(tags, "the card has no tags");
  for (const JsonValue& entry : tags.items()) {
    if (!entry.isObject()) reader.fail(entry, "each tag must be an object");
    MarkerTag tag;
    tag.id = reader.integer(reader.member(entry, "id", Type::Number), "tag id");
    if (tag.id < 0 || tag.id >= 587) reader.fail(entry, "tag36h11 ids are 0–586");
    if (!tagIds.insert(tag.id).second)
      reader.fail(entry, "duplicate tag id " + std::to_string(tag.id));
    const JsonValue& tagSize = reader.member(entry, "size_m", Type::Number);
    tag.size = reader.number(tagSize, "tag size_m");
    if (tag.size <= 0.0) reader.fail(tagSize, "tag size_m must be positive");
    const JsonValue& corners = reader.member(entry, "corners_m", Type::Array);
    if (corners.items().size() != 4) reader.fail(corners, "corners_m must hold 4 corners");
    for (int c = 0; c < 4; ++c) {
      tag.corners[c] = reader.vector<2>(corners.items()[c], "a tag corner");
      if (!insideCard(tag.corners[c], card._size))
        reader.fail(corners.items()[c], "tag corner lies outside the card");
    }
    for (int c = 0; c < 4; ++c) {
      const double edge = (tag.corners[(c + 1) % 4] - tag.corners[c]).norm();
      if (std::abs(edge - tag.size) > 0.05 * tag.size)
        reader.fail(corners, "tag corners do not form a square of side size_m");
    }
    card._tags.push_back(tag);
  }

  std::set<int> sampleIds;
  const JsonValue& samples = reader.member(document, "samples", Type::Array);
  for (const JsonValue& entry : samples.items()) {
    if (!entry.isObject()) reader.fail(entry, "each sample must be an object");
    CardSample sample;
    sample.id = reader.integer(reader.member(entry, "id", Type::Number), "sample id");
    if (!sampleIds.insert(sample.id).second)
      reader.fail(entry, "duplicate sample id " + std::to_string(sample.id));
    const JsonValue& position = reader.member(entry, "position_m", Type::Array);
    sample.position = reader.vector<2>(position, "position_m");
    if (!insideCard(sample.position, card._size))
      reader.fail(position, "sample position lies outside the card");
    const JsonValue& srgb = reader.member(entry, "srgb", Type::Array);
    sample.srgb = reader.vector<3>(srgb, "srgb");
    if (sample.srgb.minCoeff() < 0.0 || sample.srgb.maxCoeff() > 255.0)
      reader.fail(srgb, "srgb components must lie in [0, 255]");
    if (const JsonValue* region = entry.find("region"); region && region->isString())
      sample.region = region->string();
    card._samples.push_back(sample);
  }
  if (card._samples.size() < 4)
    reader.fail(samples, "the card needs at least 4 color samples, it has " +
                             std::to_string(card._samples.size()));
  return card;
}

const MarkerTag* MarkerCard::findTag(int id) const {
  for (const MarkerTag& tag : _tags)
    if (tag.id == id) return &tag;
  return nullptr;
}

std::vector<Eigen::Vector3d> MarkerCard::digitalLab() const {
  std::vector<Eigen::Vector3d> lab;
  lab.reserve(_samples.size());
  for (const CardSample& s : _samples) lab.push_back(srgbToLab(s.srgb / 255.0));
  return lab;
}

int MarkerCard::sampleIndex(int id) const {
  for (std::size_t i = 0; i < _samples.size(); ++i)
    if (_samples[i].id == id) return static_cast<int>(i);
  return -1;
}

}  // namespace camctl::ar
