#include "OutputFiles.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "camctl/Error.h"

namespace camctl::cli {

namespace fs = std::filesystem;

namespace {

std::string cannotWrite(const fs::path& path, const std::string& why) {
  return std::string("cannot write '") + path.string() + "': " + why;
}

}  // namespace

void makeOutputDirectory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw camctl::Error(std::string("cannot use output directory '") + dir.string() +
                        "': " + (ec ? ec.message() : std::string("not a directory")));
  }
}

void writeFileAtomically(const fs::path& path, std::string_view bytes) {
  fs::path temporary = path;
  temporary += ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw camctl::Error(cannotWrite(path, std::strerror(errno)));
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::error_code ignored;
      fs::remove(temporary, ignored);
      throw camctl::Error(cannotWrite(path, "write failed"));
    }
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) {
    std::error_code ignored;  // keep the rename's error for the message
    fs::remove(temporary, ignored);
    throw camctl::Error(cannotWrite(path, ec.message()));
  }
}

}  // namespace camctl::cli
