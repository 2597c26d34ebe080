#!/usr/bin/env python3
"""The plots of `erp report`, from the report.json it wrote in DIR: Figure 9 (work against eye
distance, measured and the paper's equations; samples per slice) and the 5/256 study."""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def save(fig, ax, path, legend_size):
    ax.legend(fontsize=legend_size)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(folder):
    with open(f"{folder}/report.json") as f:
        report = json.load(f)
    n = report["volume_size"]
    rows = report["work"]["rows"]
    e = [r["e"] for r in rows]

    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for key, label, marker in (("under", "undersampling", "v"), ("er", "ER-Perspective", "o"),
                               ("over", "oversampling", "^")):
        pts = [(r["e"], r[key]) for r in rows if r[key] is not None]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], marker, label=f"{label} (measured)")
    ax.plot(e, [r["eq11"] for r in rows], "--", label="eq. 11")
    ax.plot(e, [r["eq10"] for r in rows], "--", label="eq. 10")
    ax.plot(e, [r["eq13"] for r in rows], ":", label="eq. 13 (ER upper bound, 4N^3)")
    ax.plot(e, [r["eq14"] for r in rows], ":", label="eq. 14 (ER lower bound, N^3)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(f"eye distance from the front face (voxels, N = {n})")
    ax.set_ylabel("in-volume samples per frame")
    save(fig, ax, f"{folder}/{report['plots']['work']}", 7)

    per_slice = report["work"]["per_slice"]
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for key, label in (("under", "undersampling"), ("er", "ER-Perspective"),
                       ("over", "oversampling")):
        if key in per_slice:
            ax.plot(range(len(per_slice[key])), per_slice[key], label=label)
    ax.axhline(n * n, color="grey", linestyle=":", label="N^2")
    ax.axhline(4 * n * n, color="grey", linestyle="--", label="4 N^2")
    ax.set_yscale("log")
    ax.set_xlabel("slice (from the front)")
    ax.set_ylabel("in-volume samples")
    ax.set_title(f"eye {per_slice['e']:.0f} voxels in front")
    save(fig, ax, f"{folder}/{report['plots']['per_slice']}", 8)

    claim = report["claim"]["rows"]
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    ppv = [r["pixels_per_voxel"] for r in claim]
    ax.plot(ppv, [r["max_grey"] for r in claim], "o-", label="largest grey difference")
    ax.plot(ppv, [r["mean_grey"] for r in claim], "s-", label="mean grey difference")
    ax.axhline(5, color="red", linestyle=":", label="the paper's 5/256")
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("image pixels per voxel")
    ax.set_ylabel("grey levels of 256")
    ax.set_title("ER against oversampling, paper's Figure 7 scene")
    save(fig, ax, f"{folder}/{report['plots']['claim']}", 8)


if __name__ == "__main__":
    main(sys.argv[1])
