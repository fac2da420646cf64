#!/usr/bin/env bash
# Peak resident memory after each stage of `dciso run` (the report's peak_memory_mb), and the
# whole run's peak per voxel and per surface vertex, on the benchmark phantoms, one process per
# run (so each peak is that run's own). Prints a Markdown table.
# usage: benchmarks/measure_memory.sh [BUILD_DIR] [SIZES]   (defaults: build "128 256")
set -euo pipefail
build=${1:-build}
sizes=${2:-"128 256"}
dciso="$build/bin/dciso"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "| phantom | n | vertices | peak MB after: read | surface | volume | skeleton | thickness | pruning | reconstruction | write | bytes per voxel | kB per vertex |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for n in $sizes; do
  for phantom in ellipsoid bone; do
    image="$work/$phantom$n.nrrd"
    if [ "$phantom" = ellipsoid ]; then
      half=$(echo "$n" | awk '{print 0.45*$1","0.35*$1","0.25*$1}')
      "$dciso" phantom ellipsoid --size "$n,$n,$n" --semi-axes "$half" -o "$image" > /dev/null
    else
      radius=$(echo "$n" | awk '{print 0.48*$1}')
      period=$(echo "$n" | awk '{print $1/8}')
      "$dciso" phantom bone --size "$n,$n,$n" --radius "$radius" --period "$period" --porosity 0.7 \
        --blur 0.7 --noise 2 -o "$image" > /dev/null
    fi
    "$dciso" run "$image" --level 100 --threads 1 --quiet -o "$work/out" > /dev/null
    /usr/bin/python3 - "$work/out/report.json" "$phantom" "$n" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
n = int(sys.argv[3])
vertices = r["vertices"]
peak = r["peak_memory_mb"]
stages = ["read", "surface", "volume", "skeleton", "thickness", "pruning", "reconstruction", "write"]
top = max(peak.values())
print(f"| {sys.argv[2]} | {n} | {vertices} | " + " | ".join(f"{peak.get(s, float('nan')):.0f}" for s in stages)
      + f" | {top * 2**20 / n**3:.1f} | {top * 1024 / vertices:.2f} |")
PY
  done
done
