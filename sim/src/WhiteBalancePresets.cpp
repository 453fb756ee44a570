#include "camctl/sim/WhiteBalancePresets.h"

#include <cmath>
#include <sstream>

#include "JsonDocument.h"
#include "camctl/Error.h"

namespace camctl {

namespace {

using Json = nlohmann::json;
using Pointer = Json::json_pointer;

std::string typeName(Json::value_t type) {
  switch (type) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::boolean:
      return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return "a number";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::object:
      return "an object";
    default:
      return "binary data";
  }
}

// A value of the document and where it is, for error messages.
struct Node {
  const Json& value;
  Pointer at;

  Node item(std::size_t index) const { return {value[index], at / index}; }
};

// The member `key` of the object `object` (a "context" in messages), of type `type`.
Node member(const JsonDocument& document, const Node& object, const char* key, Json::value_t type,
            const char* context) {
  if (!object.value.is_object())
    document.fail(object.at, std::string(context) + " must be an object");
  const auto found = object.value.find(key);
  if (found == object.value.end())
    document.fail(object.at, std::string(context) + " has no \"" + key + "\"");
  const Node value{*found, object.at / key};
  if (value.value.type() != type) {
    document.fail(value.at, std::string("\"") + key + "\" must be " + typeName(type) + ", not " +
                                typeName(value.value.type()));
  }
  return value;
}

WhiteBalancePreset readPreset(const JsonDocument& document, const Node& preset) {
  WhiteBalancePreset entry;
  entry.name =
      member(document, preset, "name", Json::value_t::string, "a preset").value.get<std::string>();
  if (const auto tuning = preset.value.find("tuning"); tuning != preset.value.end()) {
    if (!tuning->is_number() || tuning->get<double>() != std::floor(tuning->get<double>()) ||
        std::abs(tuning->get<double>()) > 1e6) {
      document.fail(preset.at / "tuning", "\"tuning\" must be an integer");
    }
    entry.tuning = static_cast<int>(tuning->get<double>());
  }
  const Node channels = member(document, preset, "channels", Json::value_t::array, "a preset");
  if (channels.value.size() < 3)
    document.fail(channels.at, "\"channels\" needs at least the R, G and B multipliers");
  for (int c = 0; c < 3; ++c) {
    const Node value = channels.item(static_cast<std::size_t>(c));
    if (!value.value.is_number() || !(value.value.get<double>() > 0.0))
      document.fail(value.at, "a white-balance multiplier must be a positive number");
    entry.multipliers[c] = value.value.get<double>();
  }
  entry.multipliers /= entry.multipliers[1];
  return entry;
}

}  // namespace

WhiteBalancePresets WhiteBalancePresets::read(const std::string& path) {
  return fromDocument(JsonDocument::read(path));
}

WhiteBalancePresets WhiteBalancePresets::parse(std::string_view text,
                                               const std::string& sourceName) {
  return fromDocument(JsonDocument(std::string(text), sourceName));
}

WhiteBalancePresets WhiteBalancePresets::fromDocument(const JsonDocument& document) {
  WhiteBalancePresets result;
  result._source = document.sourceName();
  const Node root{document.root(), Pointer()};
  const Node makers = member(document, root, "wb_presets", Json::value_t::array, "the document");
  for (std::size_t m = 0; m < makers.value.size(); ++m) {
    const Node maker = makers.item(m);
    const std::string makerName =
        member(document, maker, "maker", Json::value_t::string, "a maker entry")
            .value.get<std::string>();
    const Node models = member(document, maker, "models", Json::value_t::array, "a maker entry");
    for (std::size_t k = 0; k < models.value.size(); ++k) {
      const Node model = models.item(k);
      const std::string modelName =
          member(document, model, "model", Json::value_t::string, "a model entry")
              .value.get<std::string>();
      const Node presets =
          member(document, model, "presets", Json::value_t::array, "a model entry");
      for (std::size_t p = 0; p < presets.value.size(); ++p) {
        WhiteBalancePreset entry = readPreset(document, presets.item(p));
        entry.maker = makerName;
        entry.model = modelName;
        result._presets.push_back(std::move(entry));
      }
    }
  }
  if (result._presets.empty()) document.fail(Pointer(), "the file holds no presets");
  return result;
}

std::vector<std::string> WhiteBalancePresets::makers() const {
  std::vector<std::string> names;
  for (const WhiteBalancePreset& preset : _presets) {
    if (names.empty() || names.back() != preset.maker) names.push_back(preset.maker);
  }
  return names;
}

std::vector<std::string> WhiteBalancePresets::models(std::string_view maker) const {
  std::vector<std::string> names;
  for (const WhiteBalancePreset& preset : _presets) {
    if (preset.maker == maker && (names.empty() || names.back() != preset.model)) {
      names.push_back(preset.model);
    }
  }
  return names;
}

std::vector<WhiteBalancePreset> WhiteBalancePresets::presets(std::string_view maker,
                                                             std::string_view model) const {
  std::vector<WhiteBalancePreset> result;
  for (const WhiteBalancePreset& preset : _presets) {
    if (preset.maker == maker && preset.model == model) result.push_back(preset);
  }
  return result;
}

const WhiteBalancePreset& WhiteBalancePresets::find(std::string_view maker, std::string_view model,
                                                    std::string_view name, int tuning) const {
  for (const WhiteBalancePreset& preset : _presets) {
    if (preset.maker == maker && preset.model == model && preset.name == name &&
        preset.tuning == tuning) {
      return preset;
    }
  }
  std::ostringstream message;
  message << _source << ": no white-balance preset \"" << name << "\" (tuning " << tuning
          << ") for " << maker << " " << model;
  throw Error(message.str());
}

}  // namespace camctl
