#!/usr/bin/env bash
# Command 2 of the README: install what is missing, build, and run the whole test suite with ctest.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

install_missing_packages
configure_and_build
say "running ctest"
cd "$BUILD_DIR"
ctest --output-on-failure --parallel "$JOBS" "$@" || die "some tests failed"
say "all tests passed"
if [ "${DCISO_SKIP_SANITIZERS:-0}" != 1 ]; then
  bash "$REPO_ROOT/scripts/sanitize.sh"
fi
