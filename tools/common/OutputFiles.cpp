#include "common/OutputFiles.h"

#include <string>
#include <system_error>

#include "camctl/AtomicOutput.h"
#include "camctl/Error.h"

namespace camctl::cli {

namespace fs = std::filesystem;

void makeOutputDirectory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw camctl::Error(std::string("cannot use output directory '") + dir.string() +
                        "': " + (ec ? ec.message() : std::string("not a directory")));
  }
}

void writeFileAtomically(const fs::path& path, std::string_view bytes) {
  camctl::AtomicOutput output(path.string());
  output.write(bytes);
  output.commit();
}

}  // namespace camctl::cli
