#!/usr/bin/env bash
# Builds komorebi-bench and runs the full benchmark (or --quick) with validation off, then
# splices the run's section into BENCHMARKS.md (between the bench:begin/end markers) and
# copies the CSV, JSON and plots to benchmarks/results/. Extra arguments go to komorebi-bench.
#   bash scripts/bench.sh            # full run, about an hour on 2 lavapipe cores
#   bash scripts/bench.sh --quick    # the smoke-test sweep, a minute or two
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release ${KOMOREBI_CMAKE_ARGS:-} >/dev/null
cmake --build "$root/build" --target komorebi-bench -j "$(nproc)"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp}"
export KOMOREBI_VALIDATION=off # timings must not include the validation layer
out="$root/out/bench"
"$root/build/bin/komorebi-bench" --out "$out" "$@"

results="$root/benchmarks/results"
mkdir -p "$results"
cp "$out"/bench.csv "$out"/bench.json "$results"/
cp "$out"/*.png "$results"/ 2>/dev/null || true
# The section links its plots relative to the top level.
sed 's#](time_vs#](benchmarks/results/time_vs#g' "$out/BENCHMARKS.section.md" > "$out/section.md"
/usr/bin/env python3 - "$root/BENCHMARKS.md" "$out/section.md" <<'PY'
import sys
doc, section = sys.argv[1], open(sys.argv[2]).read()
text = open(doc).read()
begin, end = "<!-- bench:begin -->", "<!-- bench:end -->"
head, rest = text.split(begin, 1)
_, tail = rest.split(end, 1)
open(doc, "w").write(head + begin + "\n" + section + end + tail)
PY
echo "updated $root/BENCHMARKS.md and $results"
