#!/usr/bin/python3
"""Plots the skeleton's convergence to the ellipsoid's medial sheet from the CSV that
`dciso-validate-skeleton --csv FILE` writes: both one-sided Hausdorff distances, in mm, against
the voxel size. Needs Debian's python3-matplotlib (run with /usr/bin/python3).

usage: plot_skeleton_convergence.py CONVERGENCE.csv OUT.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    rows = list(csv.DictReader(open(sys.argv[1])))
    h = [float(r["voxel_mm"]) for r in rows]
    out = [float(r["skeleton_to_sheet_voxels"]) * float(r["voxel_mm"]) for r in rows]
    back = [float(r["sheet_to_skeleton_voxels"]) * float(r["voxel_mm"]) for r in rows]
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.loglog(h, out, "o-", label="skeleton to sheet (max)")
    ax.loglog(h, back, "s-", label="sheet to skeleton (max)")
    ax.loglog(h, h, "k:", label="one voxel")
    for x, r in zip(h, rows):
        ax.annotate(r["across"], (x, max(out[h.index(x)], back[h.index(x)])), textcoords="offset points",
                    xytext=(0, 6), ha="center", fontsize=8)
    ax.set_xlabel("voxel size (mm); labels: voxels across")
    ax.set_ylabel("Hausdorff distance (mm)")
    ax.set_title("Pruned skeleton vs. analytic medial sheet,\nellipsoid 12 x 8 x 5 mm", fontsize=10)
    ax.invert_xaxis()
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=120)


if __name__ == "__main__":
    main()
