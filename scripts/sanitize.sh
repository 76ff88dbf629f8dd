#!/usr/bin/env bash
# Builds Specula with AddressSanitizer + UndefinedBehaviorSanitizer (GCC, -DSPECULA_SANITIZE=ON)
# in ./build-asan (or $SPECULA_ASAN_BUILD_DIR) and runs the whole test suite there through ctest.
# Leaks are reported (LeakSanitizer) in the unit tests, except those in tests/sanitizers/lsan.supp
# (reasons in that file); the GL tests run without the leak check (see below). Any UBSan report
# stops the test (halt_on_error).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${SPECULA_ASAN_BUILD_DIR:-$root/build-asan}"
generator=()
if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  # -g1: line tables only, so reports name file:line at little compile-time cost.
  cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DSPECULA_WERROR="${SPECULA_WERROR:-OFF}" -DSPECULA_SANITIZE=ON \
    -DCMAKE_CXX_FLAGS=-g1 -DCMAKE_C_FLAGS=-g1 "$@"
fi
cmake --build "$build" -j "$(nproc)"

supp="$root/tests/sanitizers"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=0:strict_string_checks=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
ctest --test-dir "$build" -L unit --output-on-failure -j "$(nproc)" --timeout 1200
# GL tests: ASan and UBSan as above, but no leak check. Every process that creates an EGL context
# on Mesa llvmpipe leaks 112 bytes in 2 callocs from a module the driver has already dlclose()d
# when LeakSanitizer runs at exit: the stacks cannot be symbolized (LSan names a stale module),
# so no suppression can match them narrowly, and slow unwinding (fast_unwind_on_malloc=0) takes
# minutes per process. Until that is solved (README "Reliability"), leaks are checked in the unit
# label only; memory errors and undefined behaviour are still fatal in every GL test.
# The soak tests (SoakGlTest, SoakOptionsGlTest, CliSoak) are left to the normal stage: they
# assert that resident memory and glibc's heap stay flat, and under ASan the quarantine of freed
# blocks makes RSS grow by design while malloc is ASan's own (mallinfo2 reports 0).
ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" \
  ctest --test-dir "$build" -L gl -E 'Soak' --output-on-failure -j "$(nproc)" --timeout 1200
