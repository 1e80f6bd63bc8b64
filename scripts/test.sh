#!/usr/bin/env bash
# README command 2: builds everything and runs the whole ctest suite (unit, vk, golden,
# stress, bench-smoke tiers) on lavapipe with validation and synchronization validation.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/build.sh"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp}"
cd "$root/build"
ctest --output-on-failure -j "$(nproc)" "$@"
