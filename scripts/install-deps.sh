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
  libcairo2-dev                  # mmgkit poster: one drawing for the PDF and the SVG
  libcpp-httplib-dev             # mmgkit serve: the interactive simulator's local web server
  poppler-utils                  # pdftoppm, pdfinfo: the poster PDF checked in the tests
)
# Best effort: without them the browser tests are skipped with a message saying so.
browser_packages=(
  chromium                       # the report, poster and simulator tested in headless Chromium
)

missing_of() {
  local p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || echo "$p"
  done
}
mapfile -t missing < <(missing_of "${packages[@]}")
mapfile -t missing_browser < <(missing_of "${browser_packages[@]}")
command -v npm >/dev/null || missing_browser+=(npm)

SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
if [ ${#missing[@]} -gt 0 ] || [ ${#missing_browser[@]} -gt 0 ]; then
  $SUDO apt-get update -qq
fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
if [ ${#missing_browser[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing_browser[*]}"
  $SUDO apt-get install -y -qq --no-install-recommends "${missing_browser[@]}" ||
    echo "install-deps: WARNING: could not install ${missing_browser[*]}; the browser tests will be skipped"
fi

# playwright-core drives Debian's Chromium in the browser tests (tests/browser; it downloads no
# browser of its own). The versions are those of tests/browser/package-lock.json.
browser_dir="$(dirname "$0")/../tests/browser"
if [ ! -d "$browser_dir/node_modules/playwright-core" ] && command -v npm >/dev/null; then
  echo "install-deps: npm ci in tests/browser (playwright-core)"
  (cd "$browser_dir" && npm ci --no-audit --no-fund --loglevel=error) ||
    echo "install-deps: WARNING: npm ci failed; the browser tests will be skipped"
fi
