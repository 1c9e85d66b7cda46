#!/usr/bin/env bash
# Installs the Debian packages mmgkit needs to build and test (idempotent: exits at
# once when every package is already present). Run as root or with sudo available.
set -euo pipefail

packages=(
  build-essential cmake          # compiler and build system
  libeigen3-dev                  # small fixed-size linear algebra in the model
  libceres-dev                   # identification (autodiff Jets, least squares)
  libsuitesparse-dev             # sparse solvers used by Ceres for multiple shooting
  libboost-program-options-dev   # the mmgkit command line
  libyaml-cpp-dev                # ship files (line/column marks for errors)
  nlohmann-json3-dev             # JSON summaries
  libgtest-dev libgmock-dev      # unit tests
  libbenchmark-dev               # tests/bench timings
  clang                          # scripts/fuzz.sh: libFuzzer needs clang
  libclang-rt-14-dev             # libFuzzer and the clang sanitizer runtimes (only recommended by
                                 # clang, and recommends are not installed here)
  llvm-14                        # llvm-symbolizer: source lines in sanitizer reports
  libopenmpi-dev openmpi-bin     # mmgkit batch across the ranks of a cluster (mpirun)
  python3-dev pybind11-dev       # the Python package (import mmgkit) over the C++ library
  python3-numpy python3-pytest   # its arrays and its tests
  python3-matplotlib             # the Python example's figures
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
