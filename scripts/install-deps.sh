#!/usr/bin/env bash
# Installs the Debian 12 packages Komorebi builds and tests with, only those missing.
# Runs as root (or through sudo when it is available).
set -euo pipefail

packages=(
  cmake ninja-build g++ ccache pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  glslang-tools glslang-dev spirv-tools
  libglfw3-dev libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev
  libopenimageio-dev openimageio-tools python3-imath
  libembree-dev libeigen3-dev libcli11-dev libimgui-dev libnova-dev libmeshoptimizer-dev
  libgtest-dev libbenchmark-dev
  xvfb xauth python3-matplotlib
  clang libclang-rt-14-dev  # scripts/sanitize.sh, scripts/fuzz.sh: ASan, UBSan, libFuzzer
  clang-format  # scripts/check-format.sh
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
