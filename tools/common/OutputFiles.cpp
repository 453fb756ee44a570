#include "common/OutputFiles.h"

#include <fstream>
#include <string>
#include <system_error>

#include "camctl/Error.h"
#include "camctl/AtomicOutput.h"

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
  {
    std::ofstream out(output.temporary(), std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) output.fail("write failed");
  }
  output.commit();
}

}  // namespace camctl::cli
