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
# intercept_tls_get_addr=0: up to GCC 13 the sanitizer runtime's __tls_get_addr interceptor takes
# a dynamic TLS block whose start lies 16 bytes past a page boundary for one with glibc 2.19's
# header, and reads the two words before it as an address and a length; since glibc 2.25 there is
# no such header, and LeakSanitizer's tracer then dies at exit ("Tracer caught signal 11") in a
# process whose test had passed. Which block lands there depends on the process's layout, so a
# process that meets it meets it on every run. Off, LeakSanitizer still scans the static TLS and
# every heap block; Mesa's and LLVM's dynamic TLS, which it no longer sees as roots, reported
# nothing in the whole suite.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=0:strict_string_checks=1:check_initialization_order=1:intercept_tls_get_addr=0"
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
# Before intercept_tls_get_addr=0 (above), LeakSanitizer's tracer crashed at exit in a few GL
# processes a run (3 of 124 GL tests once, 0 and 1 in two other runs), and in every run of two
# PassTimingGlTest tests once OpenImageIO was no longer loaded at start-up, which moved the
# processes' layout (docs/reliability.md). A failing GL test still gets up to two more
# runs, and tests/support/process.cpp still runs a CLI test's child again (up to twice) when the
# tracer fails: a real leak or a real failure fails every run.
ctest --test-dir "$build" -L gl -E 'Soak' --output-on-failure -j "$(nproc)" --timeout 1200 \
  --repeat until-pass:3
