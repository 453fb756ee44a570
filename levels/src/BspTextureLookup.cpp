#include "osgCamCtl/levels/BspTextureLookup.h"

#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgDB/Registry>

#include <algorithm>
#include <cctype>
#include <string_view>

namespace osgCamCtl {
namespace fs = std::filesystem;

// Resolves a texture name to the extension that exists; records the names without one.
class BspTextureLookup::ImageCallback : public osgDB::ReadFileCallback {
 public:
  explicit ImageCallback(osgDB::ReadFileCallback* previous) : _previous(previous) {}

  osgDB::ReaderWriter::ReadResult readImage(const std::string& file,
                                            const osgDB::Options* options) override {
    // Quake's names are case-insensitive; some archives' files are not lower case.
    std::string found = osgDB::findDataFile(file, options, osgDB::CASE_INSENSITIVE);
    const std::string base = osgDB::getNameLessExtension(file);
    for (const char* extension : kExtensions) {
      if (!found.empty()) break;
      found = osgDB::findDataFile(base + extension, options, osgDB::CASE_INSENSITIVE);
    }
    if (found.empty()) {
      std::lock_guard<std::mutex> lock(_mutex);
      _missing.insert(base);
      return osgDB::ReaderWriter::ReadResult::FILE_NOT_FOUND;
    }
    return _previous ? _previous->readImage(found, options)
                     : osgDB::Registry::instance()->readImageImplementation(found, options);
  }

  bool isMissing(const std::string& file) const {
    std::lock_guard<std::mutex> lock(_mutex);
    return _missing.count(osgDB::getNameLessExtension(file)) > 0;
  }
  std::vector<std::string> missing() const {
    std::lock_guard<std::mutex> lock(_mutex);
    return {_missing.begin(), _missing.end()};
  }

 protected:
  ~ImageCallback() override = default;

 private:
  osg::ref_ptr<osgDB::ReadFileCallback> _previous;
  mutable std::mutex _mutex;
  std::set<std::string> _missing;
};

// Passes every message on, except osgDB's "Error reading file NAME: file not found" for
// the names ImageCallback found no image for (they are reported once, by missing()).
class BspTextureLookup::QuietNotify : public osg::NotifyHandler {
 public:
  QuietNotify(osg::NotifyHandler* next, const ImageCallback& images)
      : _next(next), _images(images) {}

  void notify(osg::NotifySeverity severity, const char* message) override {
    if (!isMissingImage(message) && _next) _next->notify(severity, message);
  }

 protected:
  ~QuietNotify() override = default;

 private:
  bool isMissingImage(std::string_view message) const {
    constexpr std::string_view prefix = "Error reading file ", suffix = ": file not found";
    while (!message.empty() && (message.back() == '\n' || message.back() == '\r'))
      message.remove_suffix(1);
    if (!message.starts_with(prefix) || !message.ends_with(suffix)) return false;
    message.remove_prefix(prefix.size());
    message.remove_suffix(suffix.size());
    return _images.isMissing(std::string(message));
  }

  osg::ref_ptr<osg::NotifyHandler> _next;
  const ImageCallback& _images;
};

std::mutex& BspTextureLookup::mutex() {
  static std::mutex m;
  return m;
}

fs::path BspTextureLookup::levelRoot(const fs::path& bsp) {
  const fs::path folder = fs::absolute(bsp).lexically_normal().parent_path();
  std::string name = folder.filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return name == "maps" ? folder.parent_path() : folder;
}

BspTextureLookup::BspTextureLookup(const fs::path& bsp)
    : _lock(mutex()), _root(levelRoot(bsp)), _pathEntry(_root.string()) {
  osgDB::Registry& registry = *osgDB::Registry::instance();
  registry.getDataFilePathList().push_front(_pathEntry);
  _previousCallback = registry.getReadFileCallback();
  _callback = new ImageCallback(_previousCallback.get());
  registry.setReadFileCallback(_callback.get());
  _previousNotify = osg::getNotifyHandler();
  _notify = new QuietNotify(_previousNotify.get(), *_callback);
  osg::setNotifyHandler(_notify.get());
}

BspTextureLookup::~BspTextureLookup() {
  osg::setNotifyHandler(_previousNotify.get());
  osgDB::Registry& registry = *osgDB::Registry::instance();
  registry.setReadFileCallback(_previousCallback.get());
  auto& list = registry.getDataFilePathList();
  if (auto it = std::find(list.begin(), list.end(), _pathEntry); it != list.end()) list.erase(it);
}

std::vector<std::string> BspTextureLookup::missing() const {
  return _callback->missing();
}

std::string BspTextureLookup::missingSummary(std::size_t maxNames) const {
  const std::vector<std::string> names = missing();
  if (names.empty()) return {};
  std::string text = std::to_string(names.size()) + (names.size() == 1 ? " texture" : " textures") +
                     " of the level have no image file (";
  for (std::size_t i = 0; i < names.size() && i < maxNames; ++i) text += (i ? ", " : "") + names[i];
  return text + (names.size() > maxNames ? ", ...)" : ")");
}

}  // namespace osgCamCtl
