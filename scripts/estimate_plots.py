#!/usr/bin/env python3
"""The plots of `erp estimate --html DIR`, from the DIR/estimate.csv it wrote (one row per design
point). A plot is drawn when the points vary along its x axis; the others hold still, and a
second varying column becomes the series. DIR/plots.json lists what was drawn and why the rest
was not."""
import csv
import json
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402


def number(text):
    try:
        return float(text)
    except ValueError:
        return None


DESIGN = ["volume_x", "volume_y", "volume_z", "pes", "slice_path", "clock_mhz", "target_fps",
          "alpha_bits", "accum_bits", "voxel_bits"]
NAMES = {"pes": "P", "slice_path": "W", "clock_mhz": "MHz", "target_fps": "target fps"}


def volume_label(row):
    x, y, z = row["volume_x"], row["volume_y"], row["volume_z"]
    return f"{x}^3" if x == y == z else f"{x}x{y}x{z}"


def series_of(rows, x_columns):
    """The label of a row's series: the design columns that vary, other than the x axis's."""
    varying = [c for c in DESIGN if c not in x_columns and len({r[c] for r in rows}) > 1]
    if all(r["slice_path"] == r["pes"] for r in rows) and "slice_path" in varying:
        varying.remove("slice_path")  # W = P, the default: P says it

    def label(row):
        parts = []
        if any(c.startswith("volume_") for c in varying):
            parts.append(volume_label(row))
        for c in varying:
            if not c.startswith("volume_"):
                parts.append(f"{NAMES.get(c, c)} = {row[c]}")
        return ", ".join(parts) or "this design point"
    return label


def save(fig, ax, path):
    ax.grid(True, which="both", alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def series_plot(rows, x_key, y_key, series_key, xlabel, ylabel, title, path, y_scale=1.0,
                log_x=False):
    """y against x, one line per value of series_key; None if x never varies in a series."""
    groups = defaultdict(list)
    for r in rows:
        x, y = number(r[x_key]), number(r[y_key])
        if x is not None and y is not None:
            groups[series_key(r)].append((x, y * y_scale))
    groups = {k: sorted(v) for k, v in groups.items() if len({p[0] for p in v}) > 1}
    if not groups:
        return None
    return line_plot(groups, xlabel, ylabel, title, path, log_x)


def line_plot(groups, xlabel, ylabel, title, path, log_x=False):
    """One line of (x, y) points per named group, the x values as ticks."""
    fig, ax = plt.subplots(figsize=(6.0, 4.0))
    for name, pts in sorted(groups.items()):
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=name)
    if log_x:
        ax.set_xscale("log", base=2)
    xs = sorted({p[0] for pts in groups.values() for p in pts})
    ax.set_xticks(xs, [f"{x:g}" for x in xs])
    ax.xaxis.set_minor_locator(matplotlib.ticker.NullLocator())
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    save(fig, ax, path)
    return path


def area_plot(rows, series_key, path):
    """Area against P. With one series and synthesised logic, its two parts are drawn beside the
    total: the logic grows with P, the SRAM (the same rays, split over more PEs) hardly does."""
    names = {series_key(r) for r in rows}
    with_logic = all((number(r["logic_um2"]) or 0) > 0 for r in rows)
    if len(names) != 1 or not with_logic:
        return series_plot(rows, "pes", "total_um2", series_key, "PEs (P)", "area (mm^2)",
                           "Logic + SRAM area against P", path, 1e-6, True)
    pts = sorted(((number(r["pes"]), r) for r in rows), key=lambda t: t[0])
    if len({p for p, _ in pts}) < 2:
        return None
    groups = {label: [(p, number(r[key]) * 1e-6) for p, r in pts]
              for key, label in [("total_um2", "logic + SRAM"), ("sram_um2", "SRAM (estimate)"),
                                 ("logic_um2", "logic (synthesised)")]}
    name = next(iter(names))
    where = volume_label(pts[0][1]) + ("" if name == "this design point" else f", {name}")
    return line_plot(groups, "PEs (P)", "area (mm^2)", f"Area against P ({where})", path, True)


def main(folder):
    with open(f"{folder}/estimate.csv") as f:
        # A failed point of a distributed sweep has a row, but nothing to plot.
        rows = [r for r in csv.DictReader(f) if r.get("status", "ok") == "ok"]
    drawn, missing = [], []

    def add(name, path, caption, needs):
        if path:
            drawn.append({"name": name, "file": path.split("/")[-1], "caption": caption})
        else:
            missing.append({"name": name, "needs": needs})

    add("fps_vs_pes",
        series_plot(rows, "pes", "fps", series_of(rows, ["pes", "slice_path"]), "PEs (P)", "frames/s at the clock",
                    "Frame rate against P (the structural model's cycles)",
                    f"{folder}/fps_vs_pes.png", log_x=True),
        "Frames per second at the design clock, from the model's cycles per frame.",
        "a sweep over pes")
    add("area_vs_pes",
        area_plot(rows, series_of(rows, ["pes", "slice_path"]), f"{folder}/area_vs_pes.png"),
        "Logic (Yosys onto the liberty) and SRAM (bits x density) area.",
        "a sweep over pes with --units all")
    add("memory_vs_volume",
        series_plot(rows, "volume_x", "memory_bits_total",
                    series_of(rows, ["volume_x", "volume_y", "volume_z"]),
                    "volume side (voxels)", "on-chip memory (Mbit)",
                    "On-chip memory against volume size", f"{folder}/memory_vs_volume.png",
                    1e-6, True),
        "Every on-chip structure's capacity, summed.", "a sweep over volume")
    # Opacity width: the shader's tables hold alpha (SRAM); the kernels' datapaths (logic).
    label = series_of(rows, ["alpha_bits"])
    sram = series_plot(rows, "alpha_bits", "sram_um2", lambda r: "SRAM, " + label(r),
                       "alpha_bits", "area (mm^2)", "", f"{folder}/area_vs_alpha_bits.png", 1e-6)
    if sram:
        fig, ax = plt.subplots(figsize=(6.0, 4.0))
        for key, what in (("sram_um2", "SRAM"), ("kernels_logic_um2", "kernels' logic")):
            groups = defaultdict(list)
            for r in rows:
                x, y = number(r["alpha_bits"]), number(r[key])
                if x is not None and y is not None:
                    groups[label(r)].append((x, y * 1e-6))
            for name, pts in sorted(groups.items()):
                pts.sort()
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-" if key == "sram_um2" else
                        "s--", label=f"{what}, {name}")
        ax.set_xlabel("alpha_bits")
        ax.set_ylabel("area (mm^2)")
        ax.set_title("Area against the opacity width", fontsize=10)
        save(fig, ax, f"{folder}/area_vs_alpha_bits.png")
    add("area_vs_alpha_bits", sram,
        "SRAM (the shader's tables hold alpha) and the logic of the kernels among --units.",
        "a sweep over alpha_bits")

    # DRAM bandwidth against the frame rate: each point's bytes per frame times the rate, up to
    # the rate the point reaches (marked), or its target if higher.
    points = [r for r in rows if number(r["dram_bytes_per_frame"]) and number(r["fps"])]
    if points:
        fig, ax = plt.subplots(figsize=(6.0, 4.0))
        for r in points:
            b, top = number(r["dram_bytes_per_frame"]), number(r["fps"])
            end = max(top, number(r["target_fps"]) or 0)
            label = series_of(points, [])(r)
            line, = ax.plot([0, end], [0, b * end / 1e9], "-", label=label)
            ax.plot([top], [b * top / 1e9], "o", color=line.get_color())
        ax.set_xlabel("frames/s")
        ax.set_ylabel("DRAM GB/s")
        ax.set_title("DRAM bandwidth against frame rate (dot: the rate reached)", fontsize=10)
        save(fig, ax, f"{folder}/dram_vs_fps.png")
        add("dram_vs_fps", f"{folder}/dram_vs_fps.png",
            "Bytes per frame (reads, writes and over-fetch) times the frame rate.", "")
    else:
        add("dram_vs_fps", None, "", "a simulated design point")
    with open(f"{folder}/plots.json", "w") as f:
        json.dump({"drawn": drawn, "missing": missing}, f, indent=2)


if __name__ == "__main__":
    main(sys.argv[1])
