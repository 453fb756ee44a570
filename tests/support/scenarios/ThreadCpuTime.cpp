#include "scenarios/ThreadCpuTime.h"

#include <ctime>

namespace camctl::scenarios {

double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

}  // namespace camctl::scenarios
