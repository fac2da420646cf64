#!/usr/bin/env bash
# The unit tests again, built with AddressSanitizer and UndefinedBehaviorSanitizer
# (-fsanitize=address,undefined, any undefined behaviour fatal), into build-sanitize/.
# scripts/test.sh runs it after the main suite; DCISO_SKIP_SANITIZERS=1 skips it.
#
# The subset, to stay well within CI's time: every unit test executable except
#  - DcisoSurfaceSidednessTests and DcisoWrittenConformityTests (labelled validation; minutes of
#    surfaces under every direction matrix), and
#  - CommandLine.ConformsWhereAMergeReachesAWholeComponentOfTheSurface (32 s unsanitised, its
#    refinement path is covered by the conforming-mode tests).
# Leak detection is off: ITK's and VTK's singletons are reported at exit, and what is looked for
# here is out-of-bounds access, use after free and undefined behaviour.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

SANITIZE_DIR="$REPO_ROOT/build-sanitize"
TESTS=(DcisoCommonTests DcisoDelaunayTests DcisoIsoSurfaceTableTests DcisoSubdividedPatchTests
       DcisoIsoSurfaceFilterTests DcisoConformingModeTests DcisoSyntheticDatasetsTests DcisoImageIOTests
       DcisoMeshBridgeTests DcisoMeshAnalysisTests DcisoDigitalTopologyTests DcisoVolumeTests
       DcisoSkeletonTests DcisoUnpaintedVoxelsTests DcisoBadInputTests DcisoCommandLineTests)
FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"

generator=()
command -v ninja >/dev/null 2>&1 && generator=(-G Ninja)
if [ ! -f "$SANITIZE_DIR/CMakeCache.txt" ]; then
  say "configuring the sanitizer build into $SANITIZE_DIR"
  cmake -S "$REPO_ROOT" -B "$SANITIZE_DIR" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS="$FLAGS" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" || die "sanitizer configure failed"
fi
say "building ${#TESTS[@]} test programs and dciso with sanitizers"
cmake --build "$SANITIZE_DIR" --parallel "$JOBS" --target dciso "${TESTS[@]}" || die "sanitizer build failed"
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=()
for t in "${TESTS[@]}"; do
  say "sanitized: $t"
  "$SANITIZE_DIR/bin/$t" --gtest_brief=1 \
    --gtest_filter='-CommandLine.ConformsWhereAMergeReachesAWholeComponentOfTheSurface' || failed+=("$t")
done
[ "${#failed[@]}" -eq 0 ] || die "under the sanitizers, failed: ${failed[*]}"
say "all sanitized unit tests passed"
