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
  --trace-out "$root/out/trace.json" --frames 5 "$@"
# The flicker: the walkthrough's fixed view for 8 frames in the wind, and their contact sheet.
"$root/build/bin/komorebi-walkthrough" --headless --frames 8 --wind 1.5 --camera-path fixed --size 640x360 \
  --out "$root/out/flicker"
echo "wrote $root/out/komorebi.png (rendered view), $root/out/visibility.exr (ground visibility),"
echo "      $root/out/profile.json and trace.json (frame-time profile; the trace opens in Perfetto),"
echo "      $root/out/flicker/ (8 wind-blown frames, contact_sheet.png, profile.json, trace.json)"
