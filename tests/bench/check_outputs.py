#!/usr/bin/env python3
"""Smoke check of a komorebi-bench --quick run: python3 check_outputs.py OUT_DIR BOUNDS_JSON

Checks that bench.csv, bench.json, skip.csv and BENCHMARKS.section.md exist and are well formed,
that the plots exist when matplotlib is importable, that validation reported nothing, that
every method's error stays inside its documented bound (benchmarks/error_bounds.json), and
that every skip rule left its picture unchanged.
Asserts no timings beyond their being finite and positive.
"""
import csv
import importlib.util
import json
import math
import os
import sys

COLUMNS = ["slice", "scene", "method", "family", "params", "map_size", "radius_texels", "elevation", "shape",
           "gpu_ms_median", "gpu_ms_p95", "rmse", "p99_abs", "bias", "ref_noise", "frames"]
FAMILIES = {"brute", "sat", "auto", "separable", "layered", "pcss"}
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL:", msg)


def main():
    out, bounds_path = sys.argv[1], sys.argv[2]
    bounds = json.load(open(bounds_path))["families"]
    with open(os.path.join(out, "bench.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        fail("bench.csv has no rows")
    missing = [c for c in COLUMNS if rows and c not in rows[0]]
    if missing:
        fail(f"bench.csv lacks columns {missing}")
    families = set()
    for r in rows:
        name = f"{r['slice']}/{r['scene']}/{r['map_size']}/r{r['radius_texels']}/e{r['elevation']}/{r['shape']}/{r['method']}"
        families.add(r["family"])
        nums = {k: float(r[k]) for k in ("gpu_ms_median", "gpu_ms_p95", "rmse", "p99_abs", "bias", "ref_noise")}
        if not all(math.isfinite(v) for v in nums.values()):
            fail(f"{name}: non-finite value in {nums}")
            continue
        if nums["gpu_ms_median"] <= 0 or nums["gpu_ms_p95"] < nums["gpu_ms_median"] or int(r["frames"]) < 1:
            fail(f"{name}: timings not well formed ({nums['gpu_ms_median']}, {nums['gpu_ms_p95']}, {r['frames']} frames)")
        b = bounds.get(r["family"])
        if b is None:
            fail(f"{name}: no documented bound for family {r['family']}")
            continue
        excess = math.sqrt(max(0.0, nums["rmse"] ** 2 - nums["ref_noise"] ** 2))
        if excess > b["excess_rmse"]:
            fail(f"{name}: excess RMSE {excess:.4f} > bound {b['excess_rmse']}")
        if abs(nums["bias"]) > b["abs_bias"]:
            fail(f"{name}: |bias| {abs(nums['bias']):.4f} > bound {b['abs_bias']}")
    if not FAMILIES <= families:
        fail(f"families missing from the sweep: {sorted(FAMILIES - families)}")

    j = json.load(open(os.path.join(out, "bench.json")))
    for key in ("device", "date", "bandwidth", "targets", "whole_frame", "rows", "validation"):
        if key not in j:
            fail(f"bench.json lacks '{key}'")
    if j.get("validation", {}).get("mode") == "off":
        fail("the smoke run must run with validation on")
    if j.get("validation", {}).get("errors", 1) or j.get("validation", {}).get("warnings", 1):
        fail(f"validation messages: {j.get('validation')}")
    if len(j.get("rows", [])) != len(rows):
        fail("bench.json and bench.csv disagree on the number of runs")
    if not j.get("bandwidth", {}).get("copy_gbps", 0) > 0:
        fail("no copy bandwidth measured")
    if not j.get("whole_frame", {}).get("frames", 0) > 0:
        fail("no whole frame measured")

    # The skip slice: every rule has a row, and with the rules on the picture is the one they
    # give off (max_abs_diff < 0: the sun-down rule, which cannot be turned off).
    skip = j.get("skip_rules", [])
    rules = {r["rule"] for r in skip}
    if len(rules) != 6:
        fail(f"bench.json skip_rules covers {len(rules)} rules, not 6: {sorted(rules)}")
    for r in skip:
        if r["max_abs_diff"] > 0:
            fail(f"skip rule '{r['rule']}' ({r['scene']}): the picture changed by {r['max_abs_diff']}")
        if not (r["on_ms"]["median"] > 0 and r["off_ms"]["median"] > 0):
            fail(f"skip rule '{r['rule']}': timings not well formed")
    if not os.path.exists(os.path.join(out, "skip.csv")):
        fail("skip.csv is missing")

    # The view slice: a computed frame and a still one, whose levels are all kept (no texel
    # computed) while the computed frame computes every level it lists.
    view = j.get("view_rows", [])
    computed = [r for r in view if not r["still"]]
    still = [r for r in view if r["still"]]
    if not computed or not still:
        fail(f"bench.json view_rows needs a computed and a still row, has {len(computed)} and {len(still)}")
    for r in computed:
        if r["levels_reused"] != 0 or not r["level_mtexels"] > 0 or not r["frame_ms_median"] > 0:
            fail(f"view row '{r['scene']}' {r['view']}: a computed frame must compute its levels: {r}")
    for r in still:
        levels = len(r["levels"].split(", "))
        if r["levels_reused"] != levels or r["level_mtexels"] != 0:
            fail(f"view row '{r['scene']}' still: {r['levels_reused']} of {levels} levels kept, "
                 f"{r['level_mtexels']} M texels computed")
    if not os.path.exists(os.path.join(out, "view.csv")):
        fail("view.csv is missing")
    # The glade frame pass by pass: the sun rasters, a kernel and the per-pixel pass, each
    # timed by the clock, and the bytes they write.
    passes = {r["pass"]: r for r in j.get("view_passes", [])}
    for name in ("sun", "view_tiles", "view_visibility"):
        if name not in passes:
            fail(f"bench.json view_passes lacks '{name}': has {sorted(passes)}")
        if not passes[name]["clock_ms_median"] > 0 or not passes[name]["mib_written"] > 0:
            fail(f"view pass '{name}' has no clock time or writes nothing: {passes[name]}")
    if not any(p.startswith("kernel.") for p in passes):
        fail(f"bench.json view_passes has no kernel: {sorted(passes)}")

    # The view's run time against its error: every setting has an error at every kind of
    # receiver of its scene, and some setting of each is on the front.
    pareto = j.get("view_pareto", [])
    if not pareto:
        fail("bench.json has no view_pareto rows")
    for r in pareto:
        if not (r["frame_ms_median"] > 0 and math.isfinite(r["rmse"]) and r["rmse"] >= 0 and r["pixels"] > 0):
            fail(f"view_pareto row not well formed: {r}")
    for key in {(r["scene"], r["receivers"]) for r in pareto}:
        if not any(r["on_front"] for r in pareto if (r["scene"], r["receivers"]) == key):
            fail(f"view_pareto {key}: no setting on the front")
    if not os.path.exists(os.path.join(out, "view_pareto.csv")):
        fail("view_pareto.csv is missing")

    # The walk with wind: with every level refreshed each frame every level is computed every
    # frame; with the default refresh the far levels stand in on alternate frames (a count).
    walk = {(r["scene"], r["wind_refresh"]): r for r in j.get("walk_rows", [])}
    for (scene, refresh), r in walk.items():
        if not (r["frame_ms_median"] > 0 and r["levels_per_frame"] > 0):
            fail(f"walk row not well formed: {r}")
        if refresh == "1,1,1,1" and r["levels_computed_per_frame"] != r["levels_per_frame"]:
            fail(f"walk {scene} every frame: {r['levels_computed_per_frame']} of {r['levels_per_frame']} computed")
        if refresh == "default" and (scene, "1,1,1,1") in walk and not (
                r["levels_computed_per_frame"] < walk[(scene, "1,1,1,1")]["levels_computed_per_frame"]):
            fail(f"walk {scene}: the default refresh computes as many levels as every frame: {r}")
    if not walk:
        fail("bench.json has no walk_rows")

    section = open(os.path.join(out, "BENCHMARKS.section.md")).read()
    for heading in ("#### Targets", "#### Whole frame", "#### Skip rules", "#### The per-pixel view",
                    "#### Where the glade's eye-level frame goes", "#### The view's run time against its error",
                    "#### Plots"):
        if heading not in section:
            fail(f"BENCHMARKS.section.md lacks '{heading}'")
    if importlib.util.find_spec("matplotlib"):
        for png in ("time_vs_rmse.png", "time_vs_pixels.png", "time_vs_radius.png", "view_pareto.png"):
            p = os.path.join(out, png)
            if not os.path.exists(p) or open(p, "rb").read(8) != b"\x89PNG\r\n\x1a\n":
                fail(f"{png} missing or not a PNG")
    print(f"checked {len(rows)} runs, {len(families)} method families: {'FAILED' if failures else 'ok'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
