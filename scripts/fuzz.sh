#!/usr/bin/env bash
# Builds the glTF loader fuzzer with clang (libFuzzer + ASan + UBSan) in ./build-fuzz (or
# $SPECULA_FUZZ_BUILD_DIR), replays every regression input in tests/fuzz/regressions, then fuzzes
# for SPECULA_FUZZ_SECONDS (default 60) seeded from the corpus and the committed scenes.
# Usage: scripts/fuzz.sh [extra libFuzzer flags]. New crash inputs land in build-fuzz/artifacts/.
# Exits 0 when clang++ is missing (the fuzzer is optional; CI says so and moves on).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${SPECULA_FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${SPECULA_FUZZ_SECONDS:-60}"
if ! command -v clang++ >/dev/null 2>&1; then
  echo "fuzz: clang++ not found; skipping the fuzzer (install clang and libclang-rt-dev)"
  exit 0
fi
generator=()
if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DSPECULA_FUZZ=ON >/dev/null
fi
cmake --build "$build" -j "$(nproc)"
fuzzer="$build/tests/fuzz/specula_gltf_fuzzer"

# Leaks are errors here: the loader uses no GL driver, so nothing needs suppressing.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"

# 1. Every input that ever crashed must now load or fail cleanly.
mapfile -t regressions < <(find "$root/tests/fuzz/regressions" -type f ! -name '*.md' | sort)
if [ ${#regressions[@]} -gt 0 ]; then
  "$fuzzer" -runs=0 "${regressions[@]}" 2>&1 | tail -n 2
fi

# 2. Seeds: the corpus' .gltf/.glb files and the committed scenes (a fresh copy each run, so the
# working corpus below only ever grows with what the fuzzer itself finds).
seeds="$build/seeds"
work="$build/corpus"
rm -rf "$seeds"
mkdir -p "$seeds" "$work" "$build/artifacts"
corpus="${SPECULA_CORPUS_DIR:-$root/tests/data/corpus}"
if [ ! -d "$corpus" ]; then
  echo "fuzz: corpus directory not found: $corpus (it ships in tests/data/corpus)" >&2
  exit 1
fi
n=0
for f in $(find "$corpus" "$root/assets/scenes" -type f \( -name '*.gltf' -o -name '*.glb' \) 2>/dev/null | sort); do
  n=$((n + 1))
  cp "$f" "$seeds/$n-$(basename "$f")"
done
echo "fuzz: $n seed files; fuzzing for ${seconds}s"
"$fuzzer" "$work" "$seeds" -dict="$root/tests/fuzz/gltf.dict" -max_total_time="$seconds" \
  -max_len=262144 -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$build/artifacts/" "$@"
