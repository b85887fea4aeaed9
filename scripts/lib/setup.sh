# Sourced by scripts/run and scripts/test: installs the Debian packages the
# project needs when any is missing, then configures and builds into build/
# (not with BRDF_SETUP_INSTALL_ONLY=1: a script with a build tree of its own).
set -euo pipefail

BRDF_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
BRDF_BUILD=${BRDF_ROOT}/build

brdf_packages=(
  cmake ninja-build g++ clang libclang-rt-14-dev pkg-config
  verilator libsystemc-dev catch2 nlohmann-json3-dev libcli11-dev
  libbenchmark-dev libpng-dev libtinyobjloader-dev libembree-dev srecord yosys iverilog gtkwave
  nextpnr-ice40 fpga-icestorm gnuplot-nox python3-yaml python3-skimage z3 sollya
  slurm-wlm munge time
)

brdf_install_missing() {
  local missing=() p
  for p in "${brdf_packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "setup: installing ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

source "${BRDF_ROOT}/scripts/lib/configure.sh"

brdf_build() {
  brdf_configure "${BRDF_BUILD}"
  cmake --build "${BRDF_BUILD}" --parallel "$(nproc)" "$@"
}

brdf_install_missing
[ "${BRDF_SETUP_INSTALL_ONLY:-0}" = 1 ] || brdf_build
