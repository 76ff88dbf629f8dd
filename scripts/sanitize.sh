#!/usr/bin/env bash
# Builds Specula with AddressSanitizer + UndefinedBehaviorSanitizer (GCC, -DSPECULA_SANITIZE=ON)
# in ./build-asan (or $SPECULA_ASAN_BUILD_DIR) and runs the whole test suite there through ctest.
# Leaks are reported (LeakSanitizer) in every test, except those in tests/sanitizers/lsan.supp
# (reasons in that file; none for the GL driver, see below). Any UBSan report stops the test
# (halt_on_error).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${SPECULA_ASAN_BUILD_DIR:-$root/build-asan}"
generator=()
if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  # -O1 -g1: line tables only and light optimisation, so reports name file:line and the build
  # takes about half the time of -O3 (ASan finds the same errors at -O1).
  cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DSPECULA_WERROR="${SPECULA_WERROR:-OFF}" -DSPECULA_SANITIZE=ON \
    -DCMAKE_CXX_FLAGS=-g1 -DCMAKE_C_FLAGS=-g1 \
    "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELEASE=-O1 -DNDEBUG" "$@"
fi
cmake --build "$build" -j "$(nproc)"

supp="$root/tests/sanitizers"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=0:strict_string_checks=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
ctest --test-dir "$build" -L unit --output-on-failure -j "$(nproc)" --timeout 1200
# GL tests: the same checks, leaks included. Mesa dlclose()s a driver module at exit while two
# blocks it allocated are referenced only from that module's globals; in sanitizer builds the
# GL test binary and the specula executable keep every module mapped instead
# (tests/sanitizers/keep_modules_loaded.cpp), so those blocks stay reachable and no suppression
# is needed for the driver at all.
# The soak tests (SoakGlTest, SoakOptionsGlTest, CliSoak) are left to the normal stage: they
# assert that resident memory and glibc's heap stay flat, and under ASan the quarantine of freed
# blocks makes RSS grow by design while malloc is ASan's own (mallinfo2 reports 0).
# LeakSanitizer's own stop-the-world tracer sometimes crashes at exit ("Tracer caught signal 11",
# "LeakSanitizer has encountered a fatal error") in GL processes that also ran the reference
# tracer: llvmpipe's and TBB's worker threads are being torn down while it suspends them; 3 of 124
# GL tests in one run here, 0 and 1 in two others, each passing when run again. The test has
# passed by then and no leak was reported, so a failing GL test gets up to two more runs; a real
# leak or a real failure fails every run. The CLI tests' children meet the same failure at
# their exit: tests/support/process.cpp runs such a child again (up to twice).
ctest --test-dir "$build" -L gl -E 'Soak' --output-on-failure -j "$(nproc)" --timeout 1200 \
  --repeat until-pass:3
