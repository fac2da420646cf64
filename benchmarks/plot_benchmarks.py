#!/usr/bin/env python3
"""Throughput against volume size for every surface method, from a Google Benchmark JSON file.

usage: plot_benchmarks.py RESULTS.json OUTPUT.png

Reads the Surface/<method>/<phantom>/n:<size>/threads:<t> rows and draws, per phantom, voxels per
second against n^3 (log-log), one line per method and thread count (dashed: 2 threads).
Needs Debian's python3-matplotlib.
"""
import json
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROW = re.compile(r"^Surface/([^/]+)/([^/]+)/n:(\d+)/threads:(\d+)")


def main(results, output):
    rows = {}
    for b in json.load(open(results))["benchmarks"]:
        m = ROW.match(b["name"])
        if not m or b.get("run_type") == "aggregate":
            continue
        method, phantom, n, threads = m.group(1), m.group(2), int(m.group(3)), int(m.group(4))
        rows.setdefault(phantom, {}).setdefault((method, threads), []).append((n, b["items_per_second"]))
    phantoms = sorted(rows)
    figure, axes = plt.subplots(1, len(phantoms), figsize=(6 * len(phantoms), 4.5), squeeze=False)
    methods = sorted({method for phantom in rows for (method, _) in rows[phantom]})
    colour = {m: plt.get_cmap("tab10")(k % 10) for k, m in enumerate(methods)}  # one per method
    for axis, phantom in zip(axes[0], phantoms):
        for (method, threads), points in sorted(rows[phantom].items()):
            points.sort()
            axis.plot([n for n, _ in points], [v for _, v in points], marker="o", color=colour[method],
                      linestyle="-" if threads == 1 else "--", label=f"{method}, {threads} thread{'s' * (threads > 1)}")
        axis.set_xscale("log", base=2)
        axis.set_yscale("log")
        axis.set_xlabel("n (volume n^3)")
        axis.set_ylabel("voxels per second")
        axis.set_title(phantom)
        axis.grid(True, which="both", alpha=0.3)
    axes[0][-1].legend(fontsize=7, loc="lower right")
    figure.tight_layout()
    figure.savefig(output, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
