#pragma once
// Small file helpers of the tests: a temporary folder, a file's text, a folder's names.
#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace camctl_test {

// A fresh folder under the system temp dir (mkdtemp: unique, also across concurrent test
// processes), removed with its contents at the end, even where a test took its permissions.
class TempFolder {
 public:
  explicit TempFolder(const std::string& tag = "test") {
    std::string pattern =
        (std::filesystem::temp_directory_path() / ("camctl-" + tag + "-XXXXXX")).string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
    _path = pattern;
  }
  ~TempFolder() {
    std::error_code ignored;
    std::filesystem::permissions(_path, std::filesystem::perms::owner_all,
                                 std::filesystem::perm_options::add, ignored);
    std::filesystem::remove_all(_path, ignored);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return _path; }

 private:
  std::filesystem::path _path;
};

inline std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The rows of a comma-separated file (no quoting), blank lines and '#' comments left out:
// the diagnostics and truth CSVs the tools write.
inline std::vector<std::vector<std::string>> readCsv(const std::filesystem::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream stream(line);
    for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
    rows.push_back(fields);
  }
  return rows;
}

// The names in `folder`, sorted (what a test finds left behind in an output folder).
inline std::vector<std::string> listing(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace camctl_test
