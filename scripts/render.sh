#!/usr/bin/env bash
# README command 1: builds, then renders the built-in sample scene headless on the best
# Vulkan device (lavapipe on a machine without a GPU) and writes a picture, the ground
# visibility map and a frame-time profile into out/.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/build.sh"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp}"
mkdir -p "$root/out"
"$root/build/bin/komorebi-render" \
  --image-out "$root/out/komorebi.png" \
  --visibility-out "$root/out/visibility.exr" \
  --profile-out "$root/out/profile.json" \
  --frames 5 "$@"
echo "wrote $root/out/komorebi.png (rendered view), $root/out/visibility.exr (ground visibility) and $root/out/profile.json (frame-time profile)"
