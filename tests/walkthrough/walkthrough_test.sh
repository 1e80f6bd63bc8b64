#!/usr/bin/env bash
# komorebi-walkthrough run as a program. Usage: walkthrough_test.sh BIN_DIR CASE
#   headless  a headless run: the PNG sequence, the contact sheet and the profile JSON
#   still     a headless run on the fixed path: frames identical without wind, different with it
#   window    a window under Xvfb: frames, a resize, a screenshot, validation clean
#   args      bad arguments exit 2 with the option named
set -uo pipefail
bin="$1/komorebi-walkthrough"
case_name="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
fail() { echo "FAIL: $*" >&2; exit 1; }

case "$case_name" in
headless)
  "$bin" --headless --frames 3 --size 160x90 --camera-path walk --out "$work/run" --require-clean-validation \
    || fail "headless run exited $?"
  n=$(ls "$work/run"/frame_*.png 2>/dev/null | wc -l)
  [ "$n" -eq 3 ] || fail "expected 3 frame PNGs, found $n"
  [ -s "$work/run/contact_sheet.png" ] || fail "no contact sheet"
  python3 - "$work/run/profile.json" <<'PY' || fail "profile JSON"
import json, sys
p = json.load(open(sys.argv[1]))
assert p["frames"] == 3, p["frames"]
for name in ("sun", "kernel", "lighting"):
    assert name in p["passes"], (name, list(p["passes"]))
    assert p["passes"][name]["gpu_ms_median"] > 0, name
assert p["total_gpu_ms_median"] > 0
assert p["facts"]["levels_computed_per_frame"] <= p["facts"]["levels_per_frame"], p["facts"]
assert p["notes"]["wind_refresh"] == "1,1,2,2", p["notes"]
print("profile:", {k: round(v["gpu_ms_median"], 2) for k, v in p["passes"].items()})
PY
  python3 - "$work/run/trace.json" <<'PY' || fail "trace JSON"
import json, sys
t = json.load(open(sys.argv[1]))
events = [e for e in t["traceEvents"] if e["ph"] == "X"]
frames = [e for e in events if e["tid"] == 1]
passes = [e for e in events if e["tid"] == 2]
assert len(frames) == 3, len(frames)
assert any(e["name"] == "sun" for e in passes) and any(e["name"].startswith("kernel.") for e in passes)
assert all(e["dur"] >= 0 and "ts" in e for e in events)
print("trace:", len(frames), "frames,", len(passes), "pass events")
PY
  ;;
still)
  "$bin" --headless --frames 3 --size 160x90 --wind 0 --out "$work/still" || fail "still run exited $?"
  "$bin" --headless --frames 3 --size 160x90 --wind 1.5 --out "$work/wind" || fail "windy run exited $?"
  cmp -s "$work/still/frame_0000.png" "$work/still/frame_0002.png" || fail "still air: frames 0 and 2 differ"
  cmp -s "$work/wind/frame_0000.png" "$work/wind/frame_0002.png" && fail "wind 1.5: frames 0 and 2 are identical"
  # Deterministic: the same run twice gives the same pixels.
  "$bin" --headless --frames 3 --size 160x90 --wind 1.5 --out "$work/again" || fail "second windy run exited $?"
  cmp -s "$work/wind/frame_0002.png" "$work/again/frame_0002.png" || fail "two identical runs differ"
  ;;
window)
  command -v xvfb-run >/dev/null || { echo "xvfb-run missing"; exit 77; }
  out=$(KOMOREBI_VALIDATION=sync xvfb-run -a -s "-screen 0 1024x768x24" "$bin" --frames 8 --size 320x180 \
    --resize-at 3:300x200 --screenshot-at 5 --screenshot-dir "$work" --require-clean-validation 2>&1)
  rc=$?
  echo "$out"
  [ $rc -eq 0 ] || fail "windowed run exited $rc"
  echo "$out" | grep -Eq "frames 8, swapchain generations [2-9], validation messages 0" || fail "frames/resize/validation"
  [ -s "$work/komorebi-0000.png" ] || fail "no screenshot"
  ;;
args)
  for a in "--camera-path loop" "--frames 0" "--size 10x" "--wind -1" "--time 25:00" "--bogus"; do
    # shellcheck disable=SC2086
    msg=$("$bin" $a 2>&1); rc=$?
    [ $rc -eq 2 ] || fail "'$a' exited $rc, expected 2"
    echo "$msg" | grep -q "komorebi-walkthrough:" || fail "'$a' printed no message"
  done
  # --animation: a folder that does not exist, not a GIF, without --headless.
  for a in "--headless --animation no/such/dir/a.gif:folder 'no/such/dir' does not exist" \
           "--headless --animation a.webp:must end in .gif" "--animation a.gif:needs --headless" \
           "--wind-refresh 1,0,2,2:--wind-refresh: each level's refresh must be a whole number of frames in [1, 60]" \
           "--wind-refresh 1,2:--wind-refresh: expected"; do
    # shellcheck disable=SC2086
    msg=$("$bin" ${a%%:*} 2>&1); rc=$?
    [ $rc -eq 2 ] || fail "'${a%%:*}' exited $rc, expected 2"
    echo "$msg" | grep -qF -- "${a#*:}" || fail "'${a%%:*}' said '$msg', expected '${a#*:}'"
  done
  ;;
*) fail "unknown case $case_name" ;;
esac
echo "ok: $case_name"
