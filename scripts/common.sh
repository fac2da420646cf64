#!/usr/bin/env bash
# Shared by demo.sh and test.sh: install what is missing (Debian 12, as root) and build.
set -euo pipefail

REPO_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${DCISO_BUILD_DIR:-$REPO_ROOT/build}"
JOBS="${DCISO_JOBS:-$(nproc)}"

DEBIAN_PACKAGES=(
  cmake g++ make ninja-build pkg-config
  libinsighttoolkit5-dev libcgal-dev libvtk9-dev libtbb-dev libgmp-dev libmpfr-dev libeigen3-dev
  nlohmann-json3-dev libgtest-dev libbenchmark-dev zlib1g-dev
)

say() { printf '\033[1m[dciso]\033[0m %s\n' "$*" >&2; }
die() { printf '[dciso] error: %s\n' "$*" >&2; exit 1; }

install_missing_packages() {
  local missing=()
  for p in "${DEBIAN_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ "${#missing[@]}" -eq 0 ]; then
    say "all ${#DEBIAN_PACKAGES[@]} Debian packages are installed"
    return
  fi
  say "installing missing Debian packages: ${missing[*]}"
  [ "$(id -u)" -eq 0 ] || die "installing packages needs root; run this script as root (or install: ${missing[*]})"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q || die "apt-get update failed"
  apt-get install -y -q --no-install-recommends "${missing[@]}" || die "apt-get install failed"
}

configure_and_build() {
  local generator=()
  command -v ninja >/dev/null 2>&1 && generator=(-G Ninja)
  if [ -f "$BUILD_DIR/CMakeCache.txt" ]; then
    say "reusing build folder $BUILD_DIR"
  else
    say "configuring into $BUILD_DIR (Release)"
    cmake -S "$REPO_ROOT" -B "$BUILD_DIR" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release || die "cmake configure failed"
  fi
  say "building with $JOBS jobs"
  cmake --build "$BUILD_DIR" --parallel "$JOBS" || die "build failed"
}
