#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs (run as root).
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
PACKAGES=(
  build-essential cmake pkg-config ccache
  libeigen3-dev coinor-libipopt-dev libnlopt-cxx-dev libcgal-dev libosmesa6-dev libglu1-mesa-dev
  libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev libcairo2-dev libpng-dev fonts-dejavu-core
  libgtest-dev libgmock-dev libbenchmark-dev
)
PACKAGES+=(libopenmpi-dev openmpi-bin)  # momav design/sweep over MPI ranks (optional at build time)
PACKAGES+=(libcpp-httplib-dev libjs-three chromium)  # monitor web server, its 3D view, the browser test
PACKAGES+=(pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib)  # Python module momav, its pytest suite, examples/paper_fig2.py
PACKAGES+=(clang libclang-rt-14-dev llvm)  # libFuzzer targets (scripts/fuzz.sh), llvm-symbolizer for sanitizer stacks
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
