#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz with clang, ASan and UBSan in build-fuzz/ and runs
# each for SECONDS (default 60) on build-fuzz/corpus/TARGET, a copy of its seed corpus (the one in
# the repository is never changed; what the fuzzer adds stays for the next run). Fails on any
# crash, uncaught exception, leak, hang (one input > 1 s) or sanitizer report; the input is kept
# in build-fuzz/findings/ and the log in build-fuzz/logs/. See docs/fuzzing.md.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET ...]   (targets: tests/fuzz/fuzz_*.cc)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
[ $# -gt 0 ] && shift
bash scripts/install-deps.sh

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for f in tests/fuzz/fuzz_*.cc; do targets+=("$(basename "$f" .cc)"); done
fi

CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMMGKIT_FUZZ=ON \
  -DMMGKIT_BUILD_TESTS=OFF >/dev/null
cmake --build build-fuzz --target "${targets[@]}" -j"$(nproc)"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:symbolize=1
[ -x /usr/lib/llvm-14/bin/llvm-symbolizer ] &&
  export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
mkdir -p build-fuzz/logs build-fuzz/findings

run() {
  local t=$1 corpus=build-fuzz/corpus/$1 dict=()
  mkdir -p "$corpus"
  cp tests/fuzz/corpus/"$t"/* "$corpus"/
  # The bundled ship files seed the ship-file target too (every optional section is in one).
  [ "$t" = fuzz_ship_file ] && cp data/ships/*.yaml "$corpus"/
  [ "$t" = fuzz_scenario_file ] && cp data/scenarios/*.yaml "$corpus"/
  [ "$t" = fuzz_study_file ] && cp data/studies/*.yaml "$corpus"/
  [ -f tests/fuzz/dict/"$t".dict ] && dict=(-dict=tests/fuzz/dict/"$t".dict)
  # -timeout=1: an input that takes a second is a hang (a normal one takes well under 10 ms).
  build-fuzz/tests/fuzz/"$t" -max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix=build-fuzz/findings/"$t"- "${dict[@]}" "$corpus" \
    >build-fuzz/logs/"$t".log 2>&1
}

# As many targets at a time as there are cores.
declare -A pid_of
for t in "${targets[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$(nproc)" ]; do wait -n || true; done
  run "$t" &
  pid_of[$t]=$!
done

failed=0
printf '%-24s %12s %8s %10s\n' target executions seconds "exec/s"
for t in "${targets[@]}"; do
  status=0
  wait "${pid_of[$t]}" || status=$?
  log=build-fuzz/logs/$t.log
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  time=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
  printf '%-24s %12s %8s %10s\n' "$t" "${execs:-?}" "${time:-?}" \
    "$([ -n "${execs:-}" ] && [ -n "${time:-}" ] && [ "$time" -gt 0 ] && echo $((execs / time)))"
  if [ "$status" -ne 0 ]; then
    failed=1
    echo "---- $t FAILED (exit $status); log: $log" >&2
    grep -E "==ERROR|==mmgkit-fuzz==|runtime error|SUMMARY|ALARM|Test unit written|Base64" \
      "$log" | head -20 >&2 || tail -30 "$log" >&2
  fi
done
exit $failed
