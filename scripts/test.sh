#!/usr/bin/env bash
# The second set-up command: installs what is missing, builds, and runs every test through ctest.
# GL tests use a headless EGL context (Mesa's surfaceless platform without a GPU); no display is needed.
# Then the reliability stages (docs/reliability.md): the whole suite again under ASan+UBSan in
# build-asan (scripts/sanitize.sh), and, when clang is installed, the fuzzer's regressions plus
# SPECULA_FUZZ_SECONDS (default 60) of fuzzing (scripts/fuzz.sh).
# SPECULA_QUICK=1 stops after the first stage (a normal build and its tests only).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
build="${SPECULA_BUILD_DIR:-$root/build}"
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" --timeout 600
if [ "${SPECULA_QUICK:-0}" = "1" ]; then exit 0; fi

stage() { echo "test.sh: $1 ($(date -u +%T))"; }
stage "sanitizers: ASan + UBSan build and the whole suite"
"$root/scripts/sanitize.sh"
stage "fuzzer: regressions and ${SPECULA_FUZZ_SECONDS:-60}s of fuzzing"
"$root/scripts/fuzz.sh"
stage "done"
