#!/usr/bin/env bash
# README command 1: builds, then renders the built-in sample scene headless on the best
# Vulkan device (lavapipe on a machine without a GPU) and writes into out/ the eye-level
# picture under the maple, its ground visibility map and frame-time profile, the same view
# in a partial eclipse and under a low sun, and an animated GIF of the flicker in the wind.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/build.sh"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp}"
mkdir -p "$root/out"
# 1. The dappled shade under the maple at eye level (the default view of the built-in garden).
"$root/build/bin/komorebi-render" \
  --image-out "$root/out/komorebi.png" \
  --visibility-out "$root/out/visibility.exr" \
  --profile-out "$root/out/profile.json" \
  --trace-out "$root/out/trace.json" --frames 5 "$@"
# 2. A partial eclipse, 70 % of the sun hidden (the moon 0.0897 deg right and up of its centre):
#    every spot a crescent. The view's cascades set the picture's resolution (level 0: 1 cm).
"$root/build/bin/komorebi-render" --eclipse 0.0897,0.0897 --image-out "$root/out/komorebi_eclipse.png"
# 3. A low sun, 15 deg: spots stretched 1/sin(15 deg) = 3.9x along the sun's azimuth, 23 m from the
#    gaps.
"$root/build/bin/komorebi-render" --sun-elevation 15 --image-out "$root/out/komorebi_low_sun.png"
# The flicker: 3 s of wind at 20 frames a second (426x240: ~3.5 MB of GIF) from the walkthrough's eye-level view, as an
# animated GIF (--method sat: auto would run layered, ~3x slower a frame on lavapipe).
"$root/build/bin/komorebi-walkthrough" --headless --frames 60 --time-step 0.05 --wind 1.5 --camera-path fixed \
  --size 426x240 --method sat --out "$root/out/flicker" --animation "$root/out/flicker.gif"
echo "wrote $root/out/komorebi.png (rendered view), $root/out/visibility.exr (ground visibility),"
echo "      $root/out/profile.json and trace.json (frame-time profile; the trace opens in Perfetto),"
echo "      $root/out/komorebi_eclipse.png (crescents), $root/out/komorebi_low_sun.png (sun 15 deg),"
echo "      $root/out/flicker.gif (3 s of wind-blown light; frames and contact sheet in $root/out/flicker/)"
