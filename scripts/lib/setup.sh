# SPDX-License-Identifier: MIT
# Shared set-up for scripts/quickstart and scripts/test, sourced, not run: installs the Debian 12 packages
# seacable needs (when run as root and something is missing), then configures and builds Release in build/.
# Idempotent: with everything installed and built it costs a few seconds.

SEACABLE_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
SEACABLE_BUILD="$SEACABLE_ROOT/build"
SEACABLE_JOBS=$(nproc 2>/dev/null || echo 2)

# The packages, one per dependency named in CMakeLists (cmake/SeacableDependencies.cmake).
SEACABLE_PACKAGES=(
  build-essential cmake ninja-build pkg-config git lld
  libeigen3-dev libopenmpi-dev openmpi-bin libnlopt-cxx-dev libhdf5-dev catch2 libtomlplusplus-dev
  libcli11-dev libfftw3-dev librandom123-dev libboost-dev
  python3 python3-numpy python3-h5py python3-matplotlib
)

seacable_missing_packages() {
  local p
  for p in "${SEACABLE_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || echo "$p"
  done
}

seacable_install_packages() {
  local missing
  mapfile -t missing < <(seacable_missing_packages)
  ((${#missing[@]} == 0)) && return 0
  if [[ $(id -u) -ne 0 ]]; then
    echo "seacable: missing Debian packages: ${missing[*]}" >&2
    echo "seacable: run this script as root, or: sudo apt-get install ${missing[*]}" >&2
    return 1
  fi
  echo "seacable: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# seacable_build DIR [cmake options...]: configures DIR once (again if CMakeLists changed: cmake decides),
# then builds the targets named in SEACABLE_TARGETS (default: all of them).
seacable_build() {
  local dir=$1
  shift
  if [[ ! -f "$dir/CMakeCache.txt" ]]; then
    cmake -S "$SEACABLE_ROOT" -B "$dir" -G Ninja "$@"
  fi
  local targets=()
  if [[ -n ${SEACABLE_TARGETS:-} ]]; then
    read -ra targets <<< "$SEACABLE_TARGETS"
    targets=(--target "${targets[@]}")
  fi
  cmake --build "$dir" --parallel "$SEACABLE_JOBS" "${targets[@]}"
}

# seacable_setup: the packages, then the Release build in build/ (configured with the extra cmake options in
# the array SEACABLE_CONFIGURE, if any, when build/ is first configured).
seacable_setup() {
  seacable_install_packages
  seacable_build "$SEACABLE_BUILD" -DCMAKE_BUILD_TYPE=Release ${SEACABLE_CONFIGURE[@]+"${SEACABLE_CONFIGURE[@]}"}
}
