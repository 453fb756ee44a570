// camctl-make-ar-toy OUT.osgt: writes the AR demo object (ToyModel.h) for camctl-ar --model.
#include <osgDB/WriteFile>

#include <cstdio>
#include <filesystem>

#include "AtomicOutput.h"
#include "CommandLine.h"
#include "ToyModel.h"
#include "camctl/Error.h"

int main(int argc, char** argv) {
  return camctl::cli::runTool("camctl-make-ar-toy", [&]() -> int {
    camctl::cli::CommandLine line(argc, argv);
    std::string out;
    while (line.next()) {
      if (line.is("-h") || line.is("--help")) {
        line.flag();
        std::puts("usage: camctl-make-ar-toy OUT.osgt  (the AR demo object, metres, z up)");
        return 0;
      }
      if (!line.positional()) line.unknown();
      if (!out.empty()) throw camctl::Error("give one output file");
      out = line.argument();
    }
    if (out.empty()) throw camctl::Error("missing OUT.osgt (see --help)");
    camctl::ar::AtomicOutput output(out);
    if (!osgDB::writeNodeFile(*camctl::ar::makeToyModel(), output.temporary().string()))
      output.fail("OSG cannot write that format (use .osgt or .osgb)");
    output.commit();
    return 0;
  });
}
