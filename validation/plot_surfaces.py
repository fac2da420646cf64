#!/usr/bin/python3
"""Summary tables (Markdown, on stdout) and plots (PNG) of dciso-validate-surfaces' CSV.

usage: plot_surfaces.py SURFACES.csv FIGURE_DIR

Needs Debian's python3-matplotlib (run it with /usr/bin/python3).
"""
import csv
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(text):
    try:
        value = float(text)
    except ValueError:
        return math.nan
    return value


def label(row):
    if row["method"] == "ours":
        return "ours, %s %s" % (row["mode"], row["pair"])
    return row["method"]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    rows = list(csv.DictReader(open(sys.argv[1])))
    out = sys.argv[2]
    os.makedirs(out, exist_ok=True)

    # Checks, per method: how many surfaces are closed oriented manifolds with the expected chi,
    # and how many have every triangle a Delaunay facet.
    totals = defaultdict(lambda: [0, 0, 0, 0, 0])
    for r in rows:
        t = totals[label(r)]
        t[0] += 1
        t[1] += r["closed_oriented_manifold"] == "1"
        t[2] += r["expected_euler"] != "" and r["euler"] == r["expected_euler"]
        t[4] += r["expected_euler"] != ""
        t[3] += number(r["facet_share"]) == 1.0
    print("## Summary\n")
    print("Over all %d cases (expected chi: the digital-topology formula of the pair for ours, the" %
          len({r["case"] for r in rows}))
    print("analytic one for the peers where it is known).\n")
    print("| method | surfaces | closed oriented manifolds | chi as expected (of those known) | "
          "all triangles Delaunay facets |")
    print("|---|---|---|---|---|")
    for name, t in totals.items():
        print("| %s | %d | %d | %d of %d | %d |" % (name, t[0], t[1], t[2], t[4], t[3]))

    # Convergence of the area and volume errors, ours (conforming, 6,18) against the peers.
    families = ["ellipsoid grey", "ellipsoid binary", "ellipsoid partial-volume", "ellipsoid anisotropic",
                "ellipsoid oblique", "prolate spheroid", "oblate spheroid", "torus", "label map"]
    methods = [("ours", "conforming", "6,18"), ("vtkMarchingCubes", "-", "-"), ("vtkFlyingEdges3D", "-", "-")]
    print("\n## Convergence (ours: conforming, 6,18)\n")
    print("| family | method | voxels across | area error | volume error | max distance (voxels) |")
    print("|---|---|---|---|---|---|")
    figure, axes = plt.subplots(1, 3, figsize=(15, 4.5))
    for family in families:
        for method in methods:
            series = sorted((int(r["resolution"]), number(r["area_error"]), number(r["volume_error"]),
                             number(r["max_distance_mm"]) / number(r["largest_spacing_mm"]))
                            for r in rows
                            if r["family"] == family and (r["method"], r["mode"], r["pair"]) == method
                            and not r["case"].endswith("label 2"))
            for n, a, v, d in series:
                print("| %s | %s | %d | %+.3f %% | %+.3f %% | %.3f |" % (family, method[0], n, 100 * a, 100 * v, d))
            if family.startswith("ellipsoid grey") or family == "torus":
                style = "-o" if method[0] == "ours" else "--s"
                name = "%s, %s" % (family, method[0])
                axes[0].loglog([s[0] for s in series], [abs(s[1]) for s in series], style, label=name)
                axes[1].loglog([s[0] for s in series], [abs(s[2]) for s in series], style, label=name)
    axes[0].set_title("|area error|")
    axes[1].set_title("|volume error|")
    for a in axes[:2]:
        a.set_xlabel("voxels across")
        a.legend(fontsize=7)
        a.grid(True, which="both", alpha=0.3)

    # Smallest-angle histograms at the finest resolution of the grey ellipsoid.
    finest = max(int(r["resolution"]) for r in rows if r["family"] == "ellipsoid grey")
    bins = [k for k in rows[0].keys() if k.startswith("angles_")]
    for method in methods:
        for r in rows:
            if r["family"] == "ellipsoid grey" and int(r["resolution"]) == finest and \
                    (r["method"], r["mode"], r["pair"]) == method:
                counts = [int(r[b]) for b in bins]
                total = sum(counts)
                axes[2].plot([5 * k + 2.5 for k in range(len(bins))], [c / total for c in counts], "-o",
                             label=label(r))
    axes[2].set_title("smallest angle of the triangles, grey ellipsoid %d across" % finest)
    axes[2].set_xlabel("degrees")
    axes[2].set_ylabel("share of the triangles")
    axes[2].legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(os.path.join(out, "surfaces-convergence.png"), dpi=110)
    print("\n![Area and volume errors against the resolution, and the smallest angles]"
          "(figures/surfaces-convergence.png)")


if __name__ == "__main__":
    main()
