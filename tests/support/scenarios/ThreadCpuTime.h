#pragma once
// CPU time of the calling thread, for the scenarios' cost figures (the planning thread of
// thesis ch. 3 §3.1 is measured apart from the main thread).

namespace camctl::scenarios {

// Milliseconds of CPU the calling thread has used (CLOCK_THREAD_CPUTIME_ID).
double threadCpuMs();

}  // namespace camctl::scenarios
