#include "common/MarkerCard.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"
#include "common/OutputFiles.h"

namespace camctl::common {

namespace {

using Json = nlohmann::json;

// Validating accessors; every failure names the file and the field ("tags[1].size_m").
class Reader {
 public:
  explicit Reader(std::string path) : _path(std::move(path)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw Error("card '" + _path + "': " + (where.empty() ? "" : "at " + where + ": ") + what);
  }

  const Json& member(const Json& object, const std::string& where, const char* key,
                     Json::value_t type) const {
    const auto found = object.find(key);
    if (found == object.end()) fail(where, std::string("missing \"").append(key).append("\""));
    if (!sameType(found->type(), type)) {
      fail(field(where, key), std::string("\"")
                                  .append(key)
                                  .append("\" must be ")
                                  .append(Json(type).type_name())
                                  .append(", not ")
                                  .append(found->type_name()));
    }
    return *found;
  }

  double number(const Json& value, const std::string& where, const char* what) const {
    if (!value.is_number() || !std::isfinite(value.get<double>()))
      fail(where, std::string(what).append(" must be a finite number"));
    return value.get<double>();
  }

  template <int N>
  Eigen::Matrix<double, N, 1> vector(const Json& value, const std::string& where,
                                     const char* what) const {
    if (!value.is_array() || value.size() != N) {
      fail(where, std::string(what)
                      .append(" must be an array of ")
                      .append(std::to_string(N))
                      .append(" numbers"));
    }
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = number(value[i], item(where, i), what);
    return v;
  }

  int integer(const Json& value, const std::string& where, const char* what) const {
    const double v = number(value, where, what);
    if (v != std::floor(v) || std::abs(v) > 1e9)
      fail(where, std::string(what).append(" must be an integer"));
    return static_cast<int>(v);
  }

  static std::string field(const std::string& where, const char* key) {
    return where.empty() ? std::string(key) : where + "." + key;
  }
  static std::string item(const std::string& where, std::size_t index) {
    return where + "[" + std::to_string(index) + "]";
  }

 private:
  // JSON has one number type; nlohmann tells integers from floats.
  static bool sameType(Json::value_t actual, Json::value_t wanted) {
    const auto number = [](Json::value_t t) {
      return t == Json::value_t::number_integer || t == Json::value_t::number_unsigned ||
             t == Json::value_t::number_float;
    };
    return actual == wanted || (number(actual) && number(wanted));
  }

  std::string _path;
};

bool insideCard(const Eigen::Vector2d& p, const Eigen::Vector2d& size) {
  return std::abs(p.x()) <= 0.5 * size.x() + 1e-9 && std::abs(p.y()) <= 0.5 * size.y() + 1e-9;
}

std::string readFile(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw Error("card '" + path + "': no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("card '" + path + "': cannot open it");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error("card '" + path + "': read error");
  return text.str();
}

Json parseJson(std::string_view text, const std::string& path) {
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {
    // "[json.exception.parse_error.101] parse error at line 1, column 12: ..." (or
    // out_of_range.406 for a number like 1e999) without the library's tag.
    const std::string what = e.what();
    const std::size_t tag = what.find("] ");
    throw Error("card '" + path + "': " + (tag == std::string::npos ? what : what.substr(tag + 2)));
  }
}

MarkerTag readTag(const Reader& reader, const Json& entry, const std::string& where,
                  const Eigen::Vector2d& cardSize, std::set<int>& ids) {
  if (!entry.is_object()) reader.fail(where, "each tag must be an object");
  MarkerTag tag;
  const std::string idField = Reader::field(where, "id");
  tag.id = reader.integer(reader.member(entry, where, "id", Json::value_t::number_float), idField,
                          "tag id");
  if (tag.id < 0 || tag.id >= 587) reader.fail(idField, "tag36h11 ids are 0–586");
  if (!ids.insert(tag.id).second)
    reader.fail(idField, "duplicate tag id " + std::to_string(tag.id));
  const std::string sizeField = Reader::field(where, "size_m");
  tag.size = reader.number(reader.member(entry, where, "size_m", Json::value_t::number_float),
                           sizeField, "tag size_m");
  if (tag.size <= 0.0) reader.fail(sizeField, "tag size_m must be positive");
  const std::string cornersField = Reader::field(where, "corners_m");
  const Json& corners = reader.member(entry, where, "corners_m", Json::value_t::array);
  if (corners.size() != 4) reader.fail(cornersField, "corners_m must hold 4 corners");
  for (int c = 0; c < 4; ++c) {
    const std::string cornerField = Reader::item(cornersField, c);
    tag.corners[c] = reader.vector<2>(corners[c], cornerField, "a tag corner");
    if (!insideCard(tag.corners[c], cardSize))
      reader.fail(cornerField, "tag corner lies outside the card");
  }
  for (int c = 0; c < 4; ++c) {
    const double edge = (tag.corners[(c + 1) % 4] - tag.corners[c]).norm();
    if (std::abs(edge - tag.size) > 0.05 * tag.size)
      reader.fail(cornersField, "tag corners do not form a square of side size_m");
  }
  return tag;
}

CardSample readSample(const Reader& reader, const Json& entry, const std::string& where,
                      const Eigen::Vector2d& cardSize, std::set<int>& ids) {
  if (!entry.is_object()) reader.fail(where, "each sample must be an object");
  CardSample sample;
  const std::string idField = Reader::field(where, "id");
  sample.id = reader.integer(reader.member(entry, where, "id", Json::value_t::number_float),
                             idField, "sample id");
  if (!ids.insert(sample.id).second)
    reader.fail(idField, "duplicate sample id " + std::to_string(sample.id));
  const std::string positionField = Reader::field(where, "position_m");
  sample.position = reader.vector<2>(
      reader.member(entry, where, "position_m", Json::value_t::array), positionField, "position_m");
  if (!insideCard(sample.position, cardSize))
    reader.fail(positionField, "sample position lies outside the card");
  const std::string srgbField = Reader::field(where, "srgb");
  sample.srgb = reader.vector<3>(reader.member(entry, where, "srgb", Json::value_t::array),
                                 srgbField, "srgb");
  if (sample.srgb.minCoeff() < 0.0 || sample.srgb.maxCoeff() > 255.0)
    reader.fail(srgbField, "srgb components must lie in [0, 255]");
  if (const auto region = entry.find("region"); region != entry.end() && region->is_string())
    sample.region = region->get<std::string>();
  return sample;
}

// Fixed decimals, and "0.0000" rather than "-0.0000".
std::string number(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string result = text;
  if (result[0] == '-' && result.find_first_not_of("-0.") == std::string::npos) result.erase(0, 1);
  return result;
}

}  // namespace

MarkerCard::MarkerCard(std::string image, const Eigen::Vector2d& size, double pixelsPerMetre,
                       std::vector<MarkerTag> tags, int sampleWindow,
                       std::vector<CardSample> samples)
    : _image(image),
      _imagePath(std::move(image)),
      _size(size),
      _pixelsPerMetre(pixelsPerMetre),
      _tags(std::move(tags)),
      _sampleWindow(sampleWindow),
      _samples(std::move(samples)) {}

MarkerCard MarkerCard::load(const std::string& path) {
  return parse(readFile(path), path);
}

MarkerCard MarkerCard::parse(std::string_view text, const std::string& path) {
  const Json document = parseJson(text, path);
  const Reader reader(path);
  if (!document.is_object()) reader.fail("", "the document must be a JSON object");
  MarkerCard card;
  card._path = path;
  const std::string format =
      reader.member(document, "", "format", Json::value_t::string).get<std::string>();
  if (format != "camctl-marker-card")
    reader.fail("format", "format must be \"camctl-marker-card\", not \"" + format + "\"");
  const Json& version = reader.member(document, "", "version", Json::value_t::number_float);
  if (reader.integer(version, "version", "version") != 1)
    reader.fail("version", "unsupported version " + std::to_string(version.get<double>()));

  card._image = reader.member(document, "", "image", Json::value_t::string).get<std::string>();
  card._imagePath =
      (std::filesystem::path(path).parent_path() / std::filesystem::path(card._image)).string();
  card._size = reader.vector<2>(reader.member(document, "", "size_m", Json::value_t::array),
                                "size_m", "size_m");
  if (!(card._size.x() > 0.0 && card._size.y() > 0.0 && card._size.maxCoeff() < 10.0))
    reader.fail("size_m", "size_m must be two positive sizes in metres (below 10 m)");
  card._pixelsPerMetre =
      reader.number(reader.member(document, "", "pixels_per_metre", Json::value_t::number_float),
                    "pixels_per_metre", "pixels_per_metre");
  if (card._pixelsPerMetre <= 0.0)
    reader.fail("pixels_per_metre", "pixels_per_metre must be positive");
  card._tagFamily =
      reader.member(document, "", "tag_family", Json::value_t::string).get<std::string>();
  if (card._tagFamily != "tag36h11")
    reader.fail("tag_family",
                "tag family \"" + card._tagFamily + "\" is not supported (use tag36h11)");
  card._sampleWindow =
      reader.integer(reader.member(document, "", "sample_window", Json::value_t::number_float),
                     "sample_window", "sample_window");
  if (card._sampleWindow < 1 || card._sampleWindow > 63 || card._sampleWindow % 2 == 0)
    reader.fail("sample_window", "sample_window must be an odd number of pixels in [1, 63]");

  std::set<int> tagIds;
  const Json& tags = reader.member(document, "", "tags", Json::value_t::array);
  if (tags.empty()) reader.fail("tags", "the card has no tags");
  for (std::size_t i = 0; i < tags.size(); ++i)
    card._tags.push_back(readTag(reader, tags[i], Reader::item("tags", i), card._size, tagIds));

  std::set<int> sampleIds;
  const Json& samples = reader.member(document, "", "samples", Json::value_t::array);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    card._samples.push_back(
        readSample(reader, samples[i], Reader::item("samples", i), card._size, sampleIds));
  }
  if (card._samples.size() < 4)
    reader.fail("samples", "the card needs at least 4 color samples, it has " +
                               std::to_string(card._samples.size()));
  return card;
}

std::string MarkerCard::toJson() const {
  std::ostringstream out;
  out << "{\n";
  out << "  \"format\": \"camctl-marker-card\",\n  \"version\": 1,\n";
  out << "  \"image\": " << Json(_image).dump() << ",\n";
  out << "  \"size_m\": [" << number(_size.x(), 3) << ", " << number(_size.y(), 3) << "],\n";
  out << "  \"pixels_per_metre\": " << number(_pixelsPerMetre, 0) << ",\n";
  out << "  \"tag_family\": " << Json(_tagFamily).dump() << ",\n";
  out << "  \"tags\": [\n";
  for (std::size_t i = 0; i < _tags.size(); ++i) {
    const MarkerTag& tag = _tags[i];
    out << "    {\"id\": " << tag.id << ", \"size_m\": " << number(tag.size, 4)
        << ", \"corners_m\": [";
    for (int c = 0; c < 4; ++c) {
      out << (c ? ", " : "") << "[" << number(tag.corners[c].x(), 4) << ", "
          << number(tag.corners[c].y(), 4) << "]";
    }
    out << "]}" << (i + 1 < _tags.size() ? "," : "") << "\n";
  }
  out << "  ],\n";
  out << "  \"sample_window\": " << _sampleWindow << ",\n";
  out << "  \"samples\": [\n";
  for (std::size_t i = 0; i < _samples.size(); ++i) {
    const CardSample& s = _samples[i];
    out << "    {\"id\": " << s.id << ", \"position_m\": [" << number(s.position.x(), 4) << ", "
        << number(s.position.y(), 4) << "], \"srgb\": [" << number(s.srgb[0], 3) << ", "
        << number(s.srgb[1], 3) << ", " << number(s.srgb[2], 3)
        << "], \"region\": " << Json(s.region).dump() << "}" << (i + 1 < _samples.size() ? "," : "")
        << "\n";
  }
  out << "  ]\n}\n";
  return out.str();
}

void MarkerCard::save(const std::filesystem::path& path) const {
  cli::writeFileAtomically(path, toJson());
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

}  // namespace camctl::common
