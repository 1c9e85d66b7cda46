#!/usr/bin/env bash
# Builds the test suite with g++ and AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/
# (-O1 with debug information, benchmarks off) and runs it; any sanitizer report fails the test
# that triggered it. Leaks are reported too; the one suppression (scripts/lsan-suppressions.txt)
# is fontconfig's process-long cache.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# Warnings are not errors here: the instrumentation misleads g++'s flow analysis into false
# -Wformat-truncation warnings; scripts/build.sh keeps -Werror.
# float-cast-overflow is not part of g++'s -fsanitize=undefined; it catches a huge value cast to
# an integer.
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined,float-cast-overflow"
flags+=" -fno-sanitize-recover=all"
CC=gcc CXX=g++ cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DMMGKIT_BUILD_BENCHMARKS=OFF -DMMGKIT_TEST_EXAMPLES=OFF \
  -DMMGKIT_WARNINGS_AS_ERRORS=OFF >/dev/null
cmake --build build-asan -j"$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan-suppressions.txt:print_suppressions=0
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" --timeout 900
