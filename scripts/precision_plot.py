#!/usr/bin/env python3
"""The plot of `erp precision`, from the PREFIX.json it wrote: one panel per swept format, PSNR
against width, the budget line, each width green when it meets the whole budget (PSNR and max
error) and red when not, the joint choice as a blue line. Writes PREFIX.png."""
import json
import math
import os
import sys
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TOP_DB = 100  # identical images (infinite PSNR, stored as 999) sit on the top edge


def main(prefix):
    with open(f"{prefix}.json") as f:
        report = json.load(f)
    by_format = OrderedDict()
    for p in report["sweep"]:
        by_format.setdefault(p["format"], []).append(p)
    columns = 3
    panels = max(1, len(by_format))
    rows = math.ceil(panels / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(4.2 * columns, 3.0 * rows + 0.6),
                             squeeze=False)
    budget = report["budget"]
    fig.suptitle(f"fixed vs float: PSNR against width; budget PSNR >= {budget['psnr_db']:g} dB "
                 f"and max error <= {budget['max_abs']}/255", fontsize=11)
    joint = report["joint"]["formats"]
    alone = report.get("narrowest_alone", {})
    for i, (name, points) in enumerate(by_format.items()):
        ax = axes[i // columns][i % columns]
        bits = [p["bits"] for p in points]
        db = [min(p["psnr_db"], TOP_DB) for p in points]
        ax.plot(bits, db, "-", color="black", linewidth=1)
        ax.scatter(bits, db, c=["tab:green" if p["meets"] else "tab:red" for p in points],
                   zorder=3, s=18)
        ax.axhline(budget["psnr_db"], color="grey", linewidth=1)
        if name in joint:
            ax.axvline(joint[name], color="tab:blue", linewidth=1)
        narrowest = alone.get(name)
        ax.set_title(f"{name}  alone {'none' if narrowest is None or narrowest < 0 else narrowest}"
                     f", joint {joint.get(name, '?')}", fontsize=9)
        ax.set_ylim(0, TOP_DB + 2)
        ax.set_xlabel("bits", fontsize=8)
        ax.set_ylabel("PSNR (dB)", fontsize=8)
        ax.grid(True, alpha=0.3)
    for j in range(len(by_format), rows * columns):
        axes[j // columns][j % columns].axis("off")
    fig.tight_layout()
    # Complete or not at all: written beside the target, then moved into place.
    fig.savefig(f"{prefix}.png.partial", dpi=100, format="png")
    plt.close(fig)
    os.replace(f"{prefix}.png.partial", f"{prefix}.png")


if __name__ == "__main__":
    main(sys.argv[1])
