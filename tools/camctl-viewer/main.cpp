// camctl-viewer: osgviewer with the camctl kit (see ViewerOptions::usage()).
#include <osg/Notify>

#include <cstdio>
#include <cstdlib>

#include "ViewerOptions.h"
#include "ViewerSession.h"
#include "camctl/Error.h"
#include "common/RunTool.h"

using camctl::viewer::ViewerOptions;

int main(int argc, char** argv) {
  // OSG's notices would bury our one-line errors; its warnings stay (OSG_NOTIFY_LEVEL wins).
  if (!std::getenv("OSG_NOTIFY_LEVEL")) osg::setNotifyLevel(osg::WARN);
  return camctl::cli::runTool("camctl-viewer", [&] {
    const ViewerOptions options = ViewerOptions::parse(argc, argv);
    if (options.help) {
      std::fputs(ViewerOptions::usage().c_str(), stdout);
      return 0;
    }
    const char* display = std::getenv("DISPLAY");
    if (!options.headless && (!display || !*display))
      throw camctl::Error(
          "no DISPLAY; use --headless --frames N --out F.png to render without a window, or run "
          "under an X server (e.g. xvfb-run)");
    return camctl::viewer::ViewerSession(options).run();
  });
}
