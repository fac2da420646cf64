#!/usr/bin/env bash
# Command 1 of the README: install what is missing, build, and run the main job on the built-in
# synthetic example. Output goes to the folder given as $1 (default: ./dciso-demo).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

OUT_DIR="${1:-$PWD/dciso-demo}"
install_missing_packages
configure_and_build
DCISO="$BUILD_DIR/bin/dciso"
mkdir -p "$OUT_DIR"
say "writing the demo into $OUT_DIR"

say "1/4 phantom: grey ellipsoid 64x64x40, spacing 0.5x0.5x1.5 mm, semi-axes 12,8,5 mm"
"$DCISO" phantom ellipsoid --size 64,64,40 --spacing 0.5,0.5,1.5 --semi-axes 12,8,5 \
  -o "$OUT_DIR/ellipsoid.nrrd" || die "dciso phantom failed"
say "2/4 info"
"$DCISO" info "$OUT_DIR/ellipsoid.nrrd" || die "dciso info failed"
say "3/4 run: conforming surface (6,18), inner tetrahedra, pruned skeleton, thickness, one report"
"$DCISO" run "$OUT_DIR/ellipsoid.nrrd" --level 100 --connectivity 6,18 -o "$OUT_DIR/run" || die "dciso run failed"
say "4/4 the written surface, read back by CGAL and triangulated again: every triangle a facet?"
"$BUILD_DIR/bin/dciso-check-written-mesh" "$OUT_DIR/run/surface.vtp" || die "the check could not read the surface"
say "analytic facts of the phantom: $OUT_DIR/ellipsoid.json; the report: $OUT_DIR/run/report.json"
say "done: $(ls "$OUT_DIR" "$OUT_DIR/run" | tr '\n' ' ')"
