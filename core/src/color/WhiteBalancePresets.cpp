#include "camctl/color/WhiteBalancePresets.h"

#include <cmath>
#include <sstream>

#include "camctl/Error.h"
#include "camctl/color/JsonValue.h"

namespace camctl {

namespace {

[[noreturn]] void fail(const std::string& source, const JsonValue& at, const std::string& what) {
  std::ostringstream message;
  message << source << ":" << at.line() << ": " << what;
  throw Error(message.str());
}

const JsonValue& member(const std::string& source, const JsonValue& object, const char* key,
                        JsonValue::Type type, const char* context) {
  if (!object.isObject()) {
    std::string what = context;
    what += " must be an object";
    fail(source, object, what);
  }
  const JsonValue* value = object.find(key);
  if (value == nullptr) {
    std::string what = context;
    what += " has no \"";
    what += key;
    what += "\"";
    fail(source, object, what);
  }
  if (value->type() != type) {
    std::string what = "\"";
    what += key;
    what += "\" must be ";
    what += JsonValue::typeName(type);
    what += ", not ";
    what += JsonValue::typeName(value->type());
    fail(source, *value, what);
  }
  return *value;
}

}  // namespace

WhiteBalancePresets WhiteBalancePresets::read(const std::string& path) {
  return fromDocument(JsonValue::read(path), path);
}

WhiteBalancePresets WhiteBalancePresets::parse(std::string_view text,
                                               const std::string& sourceName) {
  return fromDocument(JsonValue::parse(text, sourceName), sourceName);
}

WhiteBalancePresets WhiteBalancePresets::fromDocument(const JsonValue& document,
                                                      const std::string& sourceName) {
  WhiteBalancePresets result;
  result._source = sourceName;
  using Type = JsonValue::Type;
  const JsonValue& makers = member(sourceName, document, "wb_presets", Type::Array, "the document");
  for (const JsonValue& maker : makers.items()) {
    const std::string& makerName =
        member(sourceName, maker, "maker", Type::String, "a maker entry").string();
    for (const JsonValue& model :
         member(sourceName, maker, "models", Type::Array, "a maker entry").items()) {
      const std::string& modelName =
          member(sourceName, model, "model", Type::String, "a model entry").string();
      for (const JsonValue& preset :
           member(sourceName, model, "presets", Type::Array, "a model entry").items()) {
        WhiteBalancePreset entry;
        entry.maker = makerName;
        entry.model = modelName;
        entry.name = member(sourceName, preset, "name", Type::String, "a preset").string();
        if (const JsonValue* tuning = preset.find("tuning")) {
          if (!tuning->isNumber() || tuning->number() != std::floor(tuning->number()) ||
              std::abs(tuning->number()) > 1e6) {
            fail(sourceName, *tuning, "\"tuning\" must be an integer");
          }
          entry.tuning = static_cast<int>(tuning->number());
        }
        const JsonValue& channels = member(sourceName, preset, "channels", Type::Array, "a preset");
        if (channels.items().size() < 3) {
          fail(sourceName, channels, "\"channels\" needs at least the R, G and B multipliers");
        }
        for (int c = 0; c < 3; ++c) {
          const JsonValue& value = channels.items()[static_cast<std::size_t>(c)];
          if (!value.isNumber() || !(value.number() > 0.0)) {
            fail(sourceName, value, "a white-balance multiplier must be a positive number");
          }
          entry.multipliers[c] = value.number();
        }
        entry.multipliers /= entry.multipliers[1];
        result._presets.push_back(std::move(entry));
      }
    }
  }
  if (result._presets.empty()) fail(sourceName, document, "the file holds no presets");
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
