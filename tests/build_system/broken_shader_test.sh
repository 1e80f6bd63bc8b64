#!/usr/bin/env bash
# A broken shader fails the build, and the message names its file and line.
set -u
src="$1/tests/build_system/broken_shader"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake -S "$src" -B "$work" -G Ninja -DKOMOREBI_SOURCE_DIR="$1" >/dev/null || { echo "configure failed"; exit 1; }
if out=$(cmake --build "$work" 2>&1); then
  echo "FAIL: the broken shader built"; exit 1
fi
if ! grep -q "broken.comp:6" <<<"$out"; then
  echo "FAIL: the build failed without naming broken.comp:6"; echo "$out"; exit 1
fi
echo "ok: $(grep -m1 'broken.comp:6' <<<"$out")"
