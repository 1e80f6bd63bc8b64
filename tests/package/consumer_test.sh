#!/usr/bin/env bash
# Installs the build tree into a temporary prefix and checks the module's boundary as a host
# sees it, then configures, builds and runs a consumer project that only knows
# find_package(komorebi). Usage: consumer_test.sh BUILD SRC
set -eu
build="$1" src="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
fail() { echo "consumer_test: $*" >&2; exit 1; }

# The public API is a handful of headers directly under include/komorebi (the libraries below
# it, vk/, graph/, scene/, sun/, base/, have their own folders).
public=$(find "$prefix/include/komorebi" -maxdepth 1 -type f | sort)
count=$(echo "$public" | wc -l)
echo "installed public headers ($count):" $(basename -a $public)
[ "$count" -le 7 ] || fail "$count files directly under include/komorebi, at most 7 wanted"
# The core reads no image files: nothing installed names OpenImageIO.
if grep -rli "openimageio\|OIIO" "$prefix" >/dev/null; then
  fail "installed files name OpenImageIO: $(grep -rli 'openimageio\|OIIO' "$prefix" | tr '\n' ' ')"
fi
# What one translation unit that includes only komorebi/komorebi.hpp pulls in of ours.
echo '#include "komorebi/komorebi.hpp"' > "$work/one.cpp"
pulled=$(c++ -std=c++20 -M -I"$prefix/include" "$work/one.cpp" | tr ' \\' '\n\n' | grep "^$prefix/include/" | sort -u)
pulled_count=$(echo "$pulled" | wc -l)
echo "komorebi.hpp pulls in $pulled_count of the package's headers:" $(echo "$pulled" | sed "s|$prefix/include/||")
[ "$pulled_count" -le 12 ] || fail "komorebi.hpp pulls in $pulled_count of the package's headers, at most 12 wanted"
# The integration samples include what a host can: the public API, the scene and base libraries,
# and the render graph (whose executor runs on a vk::Context made from the host's device).
internal=$(grep -h '^#include "' "$src"/samples/integration/*.cpp "$src"/samples/integration/*.hpp |
  grep -v -E '"komorebi/(komorebi\.hpp|scene/|base/|graph/|vk/context\.hpp)' | grep '"komorebi/\|"\(plan\|frame\|passes\|module\|methods\|casters\)/' || true)
[ -z "$internal" ] || fail "samples/integration includes headers a host cannot: $internal"

# A host's forward shader compiles against the installed GLSL alone (its includes and limits.h).
glslangValidator --target-env vulkan1.3 -I"$prefix/share/komorebi/glsl" -o "$work/forward.spv" \
  "$src/tests/komorebi/shaders/forward_cascades.frag" >/dev/null ||
  fail "tests/komorebi/shaders/forward_cascades.frag does not compile against the installed GLSL"

# The exported targets name their dependencies by target, never by a path of the machine that
# built them (a consumer's libstb and libnova may live elsewhere: they are found by name).
if absolute=$(grep -hoE '([";]|^)/[A-Za-z][^;" ]*' "$prefix"/lib*/cmake/komorebi/komorebiTargets*.cmake); then
  fail "the exported targets name absolute paths: $(echo $absolute | tr '\n' ' ')"
fi

# The consumer's configure and build output shows (ctest --output-on-failure) when it fails.
cmake -S "$src/tests/package/consumer" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix"
cmake --build "$work/build"
"$work/build/consumer"
