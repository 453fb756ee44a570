#pragma once
// The serializer tests' common ground: osgDB pointed at this build's plugins
// (osgdb_serializers_osgcamctl, osgdb_camroadmap in CAMCTL_OSG_LIBRARY_DIR, a compile
// definition that the camctl_test_plugins target gives), scratch files in the temp folder,
// and writing a node or object through osgDB and reading it back.
#include <unistd.h>

#include <gtest/gtest.h>
#include <osg/Node>
#include <osg/Object>
#include <osg/ref_ptr>
#include <osgDB/ReadFile>
#include <osgDB/Registry>
#include <osgDB/WriteFile>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

#include "RequiredTestData.h"

namespace camctl_test {

#ifdef CAMCTL_OSG_LIBRARY_DIR
inline constexpr bool kBuildPlugins = true;
#else
inline constexpr bool kBuildPlugins = false;
#endif

// Puts this build's plugin folder first on osgDB's library path (once), so that osgDB
// loads the plugins just built rather than installed ones. Nothing without kBuildPlugins.
inline void useBuildPlugins() {
#ifdef CAMCTL_OSG_LIBRARY_DIR
  osgDB::FilePathList& paths = osgDB::Registry::instance()->getLibraryFilePathList();
  if (paths.empty() || paths.front() != CAMCTL_OSG_LIBRARY_DIR)
    paths.push_front(CAMCTL_OSG_LIBRARY_DIR);
#endif
}

// A fixture (on ::testing::Test or TestWithParam<…>) whose tests require the plugin
// (RequiredTestData.h: they fail without it unless test data is optional); path(ext) is the scratch
// file <temp>/<stem><pid><ext>, removed when the test ends.
template <typename Base = ::testing::Test>
class SerializerTest : public Base {
 protected:
  explicit SerializerTest(std::string stem)
      : _base(std::filesystem::temp_directory_path() / (stem + std::to_string(::getpid()))) {}

  void SetUp() override {
    CAMCTL_REQUIRE_TEST_DATA(kBuildPlugins, "the serializer plugin osgdb_serializers_osgcamctl",
                             "build it (the plugin/ folder of this project)");
    useBuildPlugins();
  }
  void TearDown() override {
    std::error_code error;
    for (const std::string& ext : _used) std::filesystem::remove(_base.string() + ext, error);
  }

  std::string path(const std::string& ext) {
    _used.insert(ext);
    return _base.string() + ext;
  }

 private:
  std::filesystem::path _base;
  std::set<std::string> _used;
};

// Reads `file` through osgDB (readRefNodeFile for nodes, readRefObjectFile otherwise) as a
// T: null where the read or the cast fails.
template <typename T>
osg::ref_ptr<T> readBack(const std::string& file) {
  if constexpr (std::is_base_of_v<osg::Node, T>) {
    osg::ref_ptr<osg::Node> read = osgDB::readRefNodeFile(file);
    return dynamic_cast<T*>(read.get());
  } else {
    osg::ref_ptr<osg::Object> read = osgDB::readRefObjectFile(file);
    return dynamic_cast<T*>(read.get());
  }
}

// Writes `object` to `file` through osgDB (writeNodeFile for nodes, writeObjectFile
// otherwise; the extension picks .osgt or .osgb) and reads it back as a T. A failed write
// fails the test; the result is null where the write, read or cast fails.
template <typename T>
osg::ref_ptr<T> roundTrip(const T& object, const std::string& file) {
  bool written = false;
  if constexpr (std::is_base_of_v<osg::Node, T>)
    written = osgDB::writeNodeFile(object, file);
  else
    written = osgDB::writeObjectFile(object, file);
  EXPECT_TRUE(written) << "cannot write " << file;
  if (!written) return nullptr;
  return readBack<T>(file);
}

// Replaces the first `from` of each pair in the text of `file` by its `to` (a test's hand
// edit of a written .osgt); a `from` that is not there fails the test.
inline void editText(const std::string& file,
                     std::initializer_list<std::pair<std::string, std::string>> edits) {
  std::stringstream text;
  text << std::ifstream(file).rdbuf();
  std::string s = text.str();
  for (const auto& [from, to] : edits) {
    const std::size_t at = s.find(from);
    if (at == std::string::npos) {
      ADD_FAILURE() << from << " not in\n" << s;
      continue;
    }
    s.replace(at, from.size(), to);
  }
  std::ofstream(file) << s;
}

}  // namespace camctl_test
