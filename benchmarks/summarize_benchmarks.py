#!/usr/bin/env python3
"""Markdown tables of ratios from a dciso-benchmarks JSON file (benchmarks/README.md's tables).

usage: summarize_benchmarks.py RESULTS.json

Ratios are between rows of the same run, which is what holds from machine to machine:
 - surface: our hull core's voxel throughput over each peer's, the ITK filter's time over the
   core's, the conforming mode's time over the bare triangulation of its vertices;
 - per cube: ns per cube by class, pair and mode;
 - pipeline: each stage, and the pipeline over the bare triangulation;
 - anisotropic: the conforming surface on 0.5 x 0.5 x 1.25 mm voxels over the same extent on 0.5 mm.
"""
import json
import re
import sys

SURFACE = re.compile(r"^Surface/([^/]+)/([^/]+)/n:(\d+)/threads:(\d+)")
PER_CUBE = re.compile(r"^PerCube/class:([^/]+)/pair:([^/]+)/mode:(\w+)")
PIPELINE = re.compile(r"^Pipeline/([^/]+)/n:(\d+)")
ANISOTROPIC = re.compile(r"^Anisotropic/([^/]+)/voxels:([^/]+)")


def load(path):
    rows = [b for b in json.load(open(path))["benchmarks"] if b.get("run_type") != "aggregate"]
    return rows


def surface_tables(rows):
    t = {}
    for b in rows:
        m = SURFACE.match(b["name"])
        if m:
            t[(m.group(1), m.group(2), int(m.group(3)), int(m.group(4)))] = b
    print("| phantom | n | threads | triangles | hull core ms | vs flying edges | vs marching cubes | vs BinaryMask3DMeshSource "
          "| filter / core | conforming ms | conforming / triangulation |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for phantom in ("ellipsoid", "bone"):
        for n in (64, 128, 256, 384):
            for threads in (1, 2):
                core = t.get(("hull-core", phantom, n, threads))
                if not core:
                    continue

                def ratio(peer, peer_threads=threads):
                    p = t.get((peer, phantom, n, peer_threads))
                    return f"{core['items_per_second'] / p['items_per_second']:.2f}" if p else "-"

                def over(a, b):
                    x, y = t.get((a, phantom, n, threads)), t.get((b, phantom, n, threads))
                    return f"{x['real_time'] / y['real_time']:.2f}" if x and y else "-"

                conforming = t.get(("conforming-core", phantom, n, threads))
                print(f"| {phantom} | {n} | {threads} | {core['triangles']:.0f} | {core['real_time']:.1f} "
                      f"| {ratio('vtkFlyingEdges3D')} | {ratio('vtkMarchingCubes', 1)} "
                      f"| {ratio('itkBinaryMask3DMeshSource', 1)} | {over('hull-filter', 'hull-core')} "
                      f"| {conforming['real_time']:.0f} | {over('conforming-core', 'delaunay-of-vertices')} |"
                      if conforming else
                      f"| {phantom} | {n} | {threads} | {core['triangles']:.0f} | {core['real_time']:.1f} "
                      f"| {ratio('vtkFlyingEdges3D')} | {ratio('vtkMarchingCubes', 1)} "
                      f"| {ratio('itkBinaryMask3DMeshSource', 1)} | {over('hull-filter', 'hull-core')} | - | - |")


def per_cube_table(rows):
    t = {}
    for b in rows:
        m = PER_CUBE.match(b["name"])
        if m:
            t[(m.group(1), m.group(2), m.group(3))] = b["ns_per_cube"]
    classes = []
    for (c, _, _) in t:
        if c not in classes:
            classes.append(c)
    pairs = ["6,18", "6,26", "18,6", "26,6"]
    print("| class | " + " | ".join(f"{p} hull | {p} conforming" for p in pairs) + " |")
    print("|---|" + "---|" * (2 * len(pairs)))
    for c in classes:
        cells = []
        for p in pairs:
            for mode in ("hull", "conforming"):
                v = t.get((c, p, mode))
                cells.append(f"{v:.1f}" if v is not None else "-")
        print(f"| {c} | " + " | ".join(cells) + " |")


def pipeline_table(rows):
    keys = ["vertices", "triangulation_s", "surface_s", "volume_s", "skeleton_s", "pruning_s", "thickness_s",
            "reconstruction_s", "pipeline_over_triangulation", "medial_over_triangulation", "peak_rss_mb"]
    print("| phantom | n | " + " | ".join(keys) + " |")
    print("|---|---|" + "---|" * len(keys))
    for b in rows:
        m = PIPELINE.match(b["name"])
        if m:
            print(f"| {m.group(1)} | {m.group(2)} | " + " | ".join(f"{b[k]:.3g}" for k in keys) + " |")


def anisotropic_table(rows):
    t = {}
    for b in rows:
        m = ANISOTROPIC.match(b["name"])
        if m:
            t[(m.group(1), m.group(2))] = b
    print("| pair | anisotropic s | Steiner points | merges | isotropic s | Steiner points | anisotropic / isotropic |")
    print("|---|---|---|---|---|---|---|")
    for pair in ("6,18", "6,26", "18,6", "26,6"):
        a, i = t.get((pair, "0.5x0.5x1.25")), t.get((pair, "0.5x0.5x0.5"))
        if a and i:
            print(f"| {pair} | {a['real_time'] / 1000:.2f} | {a['steiner_points']:.0f} | {a['merged_patches']:.0f} "
                  f"| {i['real_time'] / 1000:.2f} | {i['steiner_points']:.0f} | {a['real_time'] / i['real_time']:.2f} |")


def main(path):
    rows = load(path)
    print("### Whole surface\n")
    surface_tables(rows)
    print("\n### Per 8-cube, ns\n")
    per_cube_table(rows)
    print("\n### Pipeline\n")
    pipeline_table(rows)
    print("\n### Anisotropic voxels\n")
    anisotropic_table(rows)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
