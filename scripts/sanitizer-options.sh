# Sourced by scripts/asan.sh and scripts/fuzz.sh: how the sanitizer runtimes report. Any
# finding aborts the process that made it (a test, or a tool a test runs) with a stack.
# LeakSanitizer skips only what tests/sanitizers/lsan.supp names: allocations that
# third-party libraries keep for the life of the process.
supp="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests/sanitizers/lsan.supp"
export ASAN_OPTIONS="detect_leaks=1:detect_stack_use_after_return=0:strict_init_order=1:check_initialization_order=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
unset supp
