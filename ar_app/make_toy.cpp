// camctl-make-ar-toy OUT.osgt: writes the AR demo object (common/ToyModel.h) for camctl-ar
// --model.
#include <osgDB/WriteFile>

#include <string>

#include "camctl/Error.h"
#include "camctl/AtomicOutput.h"
#include "common/CliApp.h"
#include "common/RunTool.h"
#include "common/ToyModel.h"

int main(int argc, char** argv) {
  return camctl::cli::runTool("camctl-make-ar-toy", [&]() -> int {
    std::string out;
    camctl::cli::CliApp app("camctl-make-ar-toy",
                            "writes the AR demo object (metres, z up) for camctl-ar --model");
    app.add_option("OUT", out, "output model (.osgt or .osgb)")->type_name("");
    if (!app.parseOrPrintHelp(argc, argv)) return 0;
    if (out.empty()) throw camctl::Error("missing OUT.osgt (see --help)");
    camctl::AtomicOutput output(out);
    if (!osgDB::writeNodeFile(*camctl::common::makeToyModel(), output.temporary().string()))
      output.fail("OSG cannot write that format (use .osgt or .osgb)");
    output.commit();
    return 0;
  });
}
