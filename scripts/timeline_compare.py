#!/usr/bin/env python3
"""Slice by slice, the RTL array's frame against erp sim's on one design point, from the two
reports' frame.slice_end_cycles (erp cosim --rtl array and erp sim): prints the frame cycles,
the difference, and the slices whose time differs most; with a third argument, plots both
timelines' slice times into that PNG. A measurement: it asserts nothing.

usage: timeline_compare.py RTL_REPORT.json SIM_REPORT.json [PLOT.png]"""
import json
import sys


def slice_times(ends):
    """The time each slice took: from the slice before's end (the first from the frame's start)."""
    return [end - (ends[k - 1] if k else 0) for k, end in enumerate(ends)]


def main(rtl_path, sim_path, plot_path=None):
    with open(rtl_path) as f:
        rtl = json.load(f)
    with open(sim_path) as f:
        sim = json.load(f)
    pes = rtl["design"]["pes"]
    rtl_cycles, sim_cycles = rtl["frame"]["cycles"], sim["frame"]["cycles"]
    rtl_ends, sim_ends = rtl["frame"]["slice_end_cycles"], sim["frame"]["slice_end_cycles"]
    if len(rtl_ends) != len(sim_ends):
        sys.exit(f"timeline_compare: {len(rtl_ends)} slices in the RTL report, "
                 f"{len(sim_ends)} in erp sim's")
    rtl_times, sim_times = slice_times(rtl_ends), slice_times(sim_ends)
    print(f"{pes} PE(s): RTL {rtl_cycles:,} cycles, erp sim {sim_cycles:,} "
          f"({100 * (sim_cycles - rtl_cycles) / rtl_cycles:+.2f}%)")
    gaps = sorted(range(len(rtl_times)), key=lambda k: -abs(sim_times[k] - rtl_times[k]))
    for k in gaps[:3]:
        print(f"    slice {k:>3}: RTL {rtl_times[k]:>7,}  erp sim {sim_times[k]:>7,}  "
              f"({sim_times[k] - rtl_times[k]:+,})")
    if plot_path:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6.5, 4.0))
        ax.plot(range(len(rtl_times)), rtl_times, "o-", ms=3, label="RTL array (erp cosim)")
        ax.plot(range(len(sim_times)), sim_times, "s--", ms=3, label="structural TLM (erp sim)")
        ax.set_xlabel("slice, in the order composited")
        ax.set_ylabel("cycles")
        ax.set_title(f"Slice times at P = {pes}: RTL {rtl_cycles:,}, erp sim {sim_cycles:,} cycles")
        ax.legend()
        ax.grid(True, alpha=0.3)
        fig.tight_layout()
        fig.savefig(plot_path, dpi=110)
        plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    main(*sys.argv[1:])
