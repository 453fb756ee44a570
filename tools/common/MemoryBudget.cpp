#include "common/MemoryBudget.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "camctl/Error.h"
#include "camctl/planning/RoadmapEstimate.h"
#include "common/CliApp.h"

namespace camctl::cli {

namespace {

double& currentLimit() {
  static double limit = MemoryBudget::machineDefault();
  return limit;
}

}  // namespace

double MemoryBudget::machineDefault() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || pageSize <= 0) return 0x1p32;  // unknown: 4 GiB
  return 0.5 * static_cast<double>(pages) * static_cast<double>(pageSize);
}

double MemoryBudget::limit() {
  return currentLimit();
}

void MemoryBudget::setLimit(double bytes) {
  currentLimit() = bytes;
}

std::string MemoryBudget::format(double bytes) {
  static constexpr const char* kUnits[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int unit = 0;
  while (bytes >= 1024.0 && unit + 1 < int(std::size(kUnits))) bytes /= 1024.0, ++unit;
  char text[64];
  std::snprintf(text, sizeof text, bytes < 10.0 && unit > 0 ? "%.1f %s" : "%.0f %s", bytes,
                kUnits[unit]);
  return text;
}

void MemoryBudget::require(double bytes, std::string_view what, std::string_view advice) {
  if (!(bytes > limit())) return;
  throw camctl::Error(std::string(what) + " would need about " + format(bytes) +
                      ", more than the memory limit of " + format(limit()) + "; " +
                      std::string(advice) + " or raise the limit with --max-memory");
}

void MemoryBudget::requireRoadmap(const camctl::Aabb& region,
                                  const camctl::RoadmapSettings& settings) {
  const camctl::RoadmapEstimate estimate = camctl::RoadmapEstimate::of(region, settings);
  char what[200];
  std::snprintf(what, sizeof what, "the roadmap at Δx %g (%.3g grid cells, about %.3g spheres)",
                settings.cellSize, estimate.cells, estimate.spheres);
  require(estimate.bytes, what, "choose a larger --dx");
}

void MemoryBudget::addOption(CLI::App& app) {
  CliApp::addValue(
      app, "--max-memory",
      [](const std::string& option, const std::string& text) {
        setLimit(parseByteSize(option, text));
      },
      "refuse work estimated to need more memory than SIZE (e.g. 512M, 8G; default half "
      "the machine's RAM, here " +
          format(machineDefault()) + ")")
      ->type_name("SIZE");
}

}  // namespace camctl::cli
