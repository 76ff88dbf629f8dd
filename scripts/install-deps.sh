#!/usr/bin/env bash
# Installs the Debian 12 packages Specula builds, runs and tests with; skips what is present.
# Run as root, or as a user with sudo (it prefixes apt-get with sudo when not root).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libglfw3-dev libglm-dev libtinygltf-dev nlohmann-json3-dev
  libopenimageio-dev openimageio-tools
  libepoxy-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libgles-dev
  libembree-dev libtbb-dev libmeshoptimizer-dev libcli11-dev
  libgtest-dev libgmock-dev libstb-dev fonts-dejavu-core
  glslang-tools  # glslangValidator checks every shader file while building
  clang libclang-rt-14-dev  # the fuzzer (scripts/fuzz.sh): clang 14 and its libFuzzer runtime
  xvfb xauth
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
