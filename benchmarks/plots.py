#!/usr/bin/env python3
"""Charts of a komorebi-bench run: python3 plots.py OUT_DIR (reads OUT_DIR/bench.csv).

time_vs_rmse.png   kernel time against RMSE per method, one panel per setting of the
                   radius and shape slices, the Pareto front of each panel drawn as a line
time_vs_pixels.png kernel time against sun-map texels (size slice), slope-1 guide
time_vs_radius.png kernel time against kernel radius (radius slice)
forest.png         frame time, peak RSS and device memory against the tree count (forest slice)
view_pareto.png    the view's frame time against the RMSE of V per setting, one panel per scene
                   and kind of receiver, the front drawn as a line and auto ringed (pareto slice)
"""
import csv
import math
import os
import sys
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FAMILY_STYLE = {"brute": ("tab:red", "s"), "sat": ("tab:blue", "o"), "auto": ("tab:cyan", "D"),
                "separable": ("tab:green", "^"), "layered": ("tab:purple", "v"), "pcss": ("tab:orange", "x")}


def read_rows(path):
    """The rows of a CSV the benchmark wrote, or None when that slice did not run."""
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def style(row):
    return FAMILY_STYLE.get(row["family"], ("gray", "."))


def pareto(points):
    """Indices of the points no other point beats on both time and error."""
    front = []
    for i, (t, e) in enumerate(points):
        if not any((t2 <= t and e2 <= e) and (t2 < t or e2 < e) for j, (t2, e2) in enumerate(points) if j != i):
            front.append(i)
    return sorted(front, key=lambda i: points[i][0])


def setting_key(r):
    return (r["slice"], r["scene"], r["map_size"], r["radius_texels"], r["elevation"], r["shape"])


def time_vs_rmse(rows, out):
    settings = OrderedDict()
    for r in rows:
        if r["slice"] in ("radius", "shape", "stacked", "thesis"):
            settings.setdefault(setting_key(r), []).append(r)
    if not settings:
        return
    n = len(settings)
    cols = min(4, n)
    rows_n = math.ceil(n / cols)
    fig, axes = plt.subplots(rows_n, cols, figsize=(4.2 * cols, 3.4 * rows_n), squeeze=False)
    for ax, (key, runs) in zip(axes.flat, settings.items()):
        pts = [(max(float(r["kernel_wall_ms"]), 1e-3), float(r["rmse"])) for r in runs]
        seen = set()
        for r, (t, e) in zip(runs, pts):
            color, marker = style(r)
            label = r["family"] if r["family"] not in seen else None
            seen.add(r["family"])
            ax.scatter(t, max(e, 1e-5), c=color, marker=marker, label=label, s=28)
            if r["family"] in ("separable", "layered", "pcss"):
                ax.annotate(r["params"].split("=")[-1], (t, max(e, 1e-5)), fontsize=6, xytext=(2, 2),
                            textcoords="offset points")
        front = pareto(pts)
        ax.plot([pts[i][0] for i in front], [max(pts[i][1], 1e-5) for i in front], "k--", lw=0.8,
                label="Pareto front")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(f"{key[0]}: {key[1]} {key[2]}² r={key[3]} e={key[4]} {key[5]}", fontsize=8)
        ax.set_xlabel("kernel ms (median, CPU clock)", fontsize=8)
        ax.set_ylabel("RMSE vs reference", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(True, which="both", alpha=0.2)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    axes.flat[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(f"{out}/time_vs_rmse.png", dpi=90)
    plt.close(fig)


def series(rows, slice_name, x_of, scene=None):
    by_method = OrderedDict()
    for r in rows:
        if r["slice"] == slice_name and (scene is None or r["scene"] == scene):
            by_method.setdefault(r["method"], []).append((x_of(r), max(float(r["kernel_wall_ms"]), 1e-3), r))
    return by_method


def line_chart(by_method, out, name, xlabel, guide_slope):
    if not by_method:
        return
    fig, ax = plt.subplots(figsize=(7.5, 5))
    for method, pts in by_method.items():
        pts.sort(key=lambda p: p[0])
        color, marker = style(pts[0][2])
        ax.plot([p[0] for p in pts], [p[1] for p in pts], marker=marker, color=color, lw=1, ms=4, label=method,
                alpha=0.9 if pts[0][2]["family"] in ("brute", "sat", "pcss") else 0.45)
    xs = sorted({p[0] for pts in by_method.values() for p in pts})
    ys = [p[1] for pts in by_method.values() for p in pts]
    if len(xs) > 1 and guide_slope is not None:
        y0 = min(ys)
        ax.plot(xs, [y0 * (x / xs[0]) ** guide_slope for x in xs], "k:", lw=0.8, label=f"slope {guide_slope}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("kernel ms (median, CPU clock)")
    ax.grid(True, which="both", alpha=0.2)
    ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(f"{out}/{name}", dpi=90)
    plt.close(fig)


def forest_chart(out):
    """Frame time and memory of the forest slice against the tree count, the garden as a guide."""
    rows = read_rows(f"{out}/forest.csv")
    if rows is None:
        return
    garden = [r for r in rows if r["scene"] == "garden"]
    forests = [r for r in rows if r["scene"] != "garden"]
    if not forests:
        return
    trees = [int(r["trees"]) for r in forests]
    fig, ax = plt.subplots(figsize=(6, 3.6))
    ax.plot(trees, [float(r["frame_ms_median"]) for r in forests], "o-", color="tab:green", label="frame ms")
    if garden:
        ax.axhline(float(garden[0]["frame_ms_median"]) * 1.5, color="tab:green", ls=":", lw=1,
                   label="1.5x the garden's frame")
    ax.set_xscale("log")
    ax.set_xlabel("instanced card-built trees (one per 100 m², eye level, 1280x720)")
    ax.set_ylabel("frame ms (CPU clock, median)")
    mem = ax.twinx()
    mem.plot(trees, [float(r["peak_rss_mib"]) for r in forests], "s--", color="tab:blue", label="peak RSS MiB")
    mem.plot(trees, [float(r["device_mib"]) for r in forests], "^--", color="tab:purple", label="device MiB")
    mem.set_ylabel("MiB")
    mem.set_ylim(bottom=0)
    ax.set_ylim(bottom=0)
    lines = ax.get_legend_handles_labels()[0] + mem.get_legend_handles_labels()[0]
    ax.legend(lines, [l.get_label() for l in lines], fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(f"{out}/forest.png", dpi=90)
    plt.close(fig)


def view_pareto_chart(out):
    """Frame ms against RMSE at the view, one panel per scene and receivers (pareto slice)."""
    rows = read_rows(f"{out}/view_pareto.csv")
    if rows is None:
        return
    panels = OrderedDict()
    for r in rows:
        panels.setdefault((r["scene"], r["receivers"]), []).append(r)
    if not panels:
        return
    cols = min(3, len(panels))
    lines = math.ceil(len(panels) / cols)
    fig, axes = plt.subplots(lines, cols, figsize=(4.2 * cols, 3.4 * lines), squeeze=False)
    for ax, ((scene, receivers), group) in zip(axes.flat, panels.items()):
        for r in group:
            family = r["method"].split(" ")[0]
            color, marker = FAMILY_STYLE.get(family, ("black", "P"))
            x, y = float(r["frame_ms_median"]), float(r["rmse"])
            ax.scatter([x], [y], color=color, marker=marker, s=28)
            ax.annotate(r["method"], (x, y), fontsize=6, xytext=(3, 2), textcoords="offset points")
            if r["method"] == "auto":
                ax.scatter([x], [y], s=140, facecolors="none", edgecolors="black", linewidths=1)
        front = sorted((r for r in group if r["on_front"] == "1"), key=lambda r: float(r["frame_ms_median"]))
        ax.plot([float(r["frame_ms_median"]) for r in front], [float(r["rmse"]) for r in front], "-", color="gray",
                lw=0.8, zorder=0)
        ax.set_title(f"{scene}: {receivers}", fontsize=8)
        ax.set_xlabel("frame ms (CPU clock, median)", fontsize=7)
        ax.set_ylabel("RMSE of V vs Embree", fontsize=7)
        ax.set_yscale("log")
        ax.tick_params(labelsize=6)
    for ax in list(axes.flat)[len(panels):]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(f"{out}/view_pareto.png", dpi=90)
    plt.close(fig)


def main():
    out = sys.argv[1]
    forest_chart(out)
    view_pareto_chart(out)
    rows = read_rows(f"{out}/bench.csv")
    if rows is None:
        return
    time_vs_rmse(rows, out)
    line_chart(series(rows, "size", lambda r: int(r["map_w"]) * int(r["map_h"])), out, "time_vs_pixels.png",
               "sun-map texels (random plate, fixed radius)", 1)
    line_chart(series(rows, "radius", lambda r: float(r["radius_texels"]), "random_plate"), out, "time_vs_radius.png",
               "kernel radius, texels (random plate, 1024² in full runs)", 2)


if __name__ == "__main__":
    main()
