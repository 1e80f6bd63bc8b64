#!/usr/bin/env bash
# Installs missing packages, configures with Ninja (Release) and builds into build/.
# Binaries land in build/bin/.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
# Paths under the checkout hash relative, so a clone in another folder reuses ccache's objects.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release ${KOMOREBI_CMAKE_ARGS:-} >/dev/null
cmake --build "$root/build" -j "$(nproc)"
