#!/usr/bin/env bash
# Checks that the tracked C++ sources match .clang-format (clang-format --dry-run --Werror).
#   scripts/check-format.sh                 check every tracked *.cpp, *.hpp, *.h
#   scripts/check-format.sh FILE...         check only these files
#   scripts/check-format.sh --fix [FILE...] reformat them in place (clang-format -i)
# Exits 1 when a file differs, listing it and how to fix it; 2 when clang-format or the git
# checkout is missing. scripts/test.sh runs it before the build (KOMOREBI_FORMAT_CHECK=0 skips).
# The style is clang-format 14's (Debian 12's clang-format package); other versions may
# format some constructs differently.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"

fix=0
if [ "${1:-}" = --fix ]; then
  fix=1
  shift
fi

clang_format="${CLANG_FORMAT:-clang-format}"
if ! command -v "$clang_format" >/dev/null; then
  echo "check-format: $clang_format not found; on Debian: apt-get install clang-format" \
    "(scripts/install-deps.sh installs it)" >&2
  exit 2
fi

if [ $# -gt 0 ]; then
  files=("$@")
else
  if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    echo "check-format: $root is not a git checkout; name the files to check" >&2
    exit 2
  fi
  # Tracked sources only: build folders and generated files (embedded SPIR-V, version.hpp)
  # are untracked. The fuzz corpus holds inputs, not sources.
  mapfile -t files < <(git ls-files -- '*.cpp' '*.hpp' '*.h' ':(exclude)tests/fuzz/corpus/**')
fi

for f in "${files[@]}"; do
  if [ ! -f "$f" ]; then
    echo "check-format: $f: no such file" >&2
    exit 2
  fi
done

if [ "$fix" = 1 ]; then
  printf '%s\0' "${files[@]}" | xargs -0 -r "$clang_format" -i --style=file
  echo "check-format: formatted ${#files[@]} file(s)"
  exit 0
fi

differ=()
for f in "${files[@]}"; do
  if ! "$clang_format" --dry-run --Werror --style=file "$f" >/dev/null 2>&1; then
    differ+=("$f")
  fi
done

if [ ${#differ[@]} -eq 0 ]; then
  echo "check-format: ${#files[@]} file(s) match .clang-format"
  exit 0
fi
echo "check-format: ${#differ[@]} of ${#files[@]} file(s) differ from .clang-format ($("$clang_format" --version)):" >&2
printf '  %s\n' "${differ[@]}" >&2
echo "Fix one with: clang-format -i FILE (clang-format --dry-run FILE shows the changes)," >&2
echo "or all of them with: scripts/check-format.sh --fix" >&2
exit 1
