#!/usr/bin/env bash
# The benchmark on a GPU: builds Specula in Release and runs `specula bench` headless on paper
# scenes (a)-(d) through the EGL device platform (SPECULA_EGL_PLATFORM=device: the NVIDIA
# driver's device, or Mesa's software device where there is no GPU), then copies the tables
# (bench.csv, bench.json, bench.md) and the charts (chart-paper_X.png) into the output folder.
#
#   scripts/gpu-bench.sh [WxH [OUT_DIR [BENCH OPTIONS...]]]
#
# WxH defaults to 1920x1080 and OUT_DIR to docs/bench/gpu. Every scene gets its plain row (the
# floor), the view-dependent and view-independent curved methods and the traditional and
# stencil baselines; further arguments go to `specula bench` instead of that sweep (e.g.
# --sweep method=reflection-tracing,traditional --sweep savings=on,off). The build folder is
# $SPECULA_BUILD_DIR (default ./build, as scripts/build.sh); only the specula target is built.
# References traced by the CPU ray tracer are cached in the build folder (gpu-bench/), not in
# OUT_DIR, so a rerun does not trace them again. SPECULA_BENCH_FRAMES and SPECULA_BENCH_WARMUP
# (default 30 and 10) set the frames per configuration. Prints the GL renderer it ran on.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
size="${1:-1920x1080}"
out="${2:-$root/docs/bench/gpu}"
shift $(($# < 2 ? $# : 2))
build="${SPECULA_BUILD_DIR:-$root/build}"
frames="${SPECULA_BENCH_FRAMES:-30}"
warmup="${SPECULA_BENCH_WARMUP:-10}"
if ! [[ "$size" =~ ^[0-9]+x[0-9]+$ ]]; then
  echo "gpu-bench.sh: expected a size WxH as the first argument, got '$size'" >&2
  exit 2
fi

# ---- Build: configured as scripts/build.sh does, the command-line tool only.
generator=()
if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DSPECULA_WERROR="${SPECULA_WERROR:-OFF}"
fi
cmake --build "$build" -j "$(nproc)" --target specula

# ---- Bench: the device platform only, so that a run that did not reach the GPU fails or says
# so in its renderer string rather than falling back to another platform silently.
work="$build/gpu-bench"
mkdir -p "$work" "$out"
sweep=(--sweep curved=view-dependent,view-independent)
if [ $# -gt 0 ]; then sweep=("$@"); fi
scenes=()
for s in a b c d; do scenes+=("$root/assets/scenes/paper_$s.gltf"); done
log="$work/bench.log"
start=$(date +%s)
SPECULA_EGL_PLATFORM=device "$build/app/specula" bench "${scenes[@]}" \
  --size "$size" --frames "$frames" --warmup "$warmup" \
  --out-dir "$work" --force "${sweep[@]}" | tee "$log"
seconds=$(($(date +%s) - start))

for f in bench.csv bench.json bench.md chart-paper_a.png chart-paper_b.png chart-paper_c.png \
         chart-paper_d.png; do
  cp "$work/$f" "$out/$f"
done
renderer="$(sed -n 's/^GL: //p' "$work/bench.md" | head -n 1)"
echo "gpu-bench.sh: GL renderer: $renderer"
case "$renderer" in
  *llvmpipe*|*softpipe*) echo "gpu-bench.sh: a software rasteriser, not a GPU: do not commit these tables as GPU results" ;;
esac
echo "gpu-bench.sh: $size, $frames timed frames after $warmup, ${seconds} s; tables and charts in $out"
