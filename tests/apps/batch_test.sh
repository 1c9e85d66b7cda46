#!/usr/bin/env bash
# mmgkit batch end to end: an interrupted study resumes to the table of an uninterrupted one, a
# changed study is refused over an old journal, and (given mpiexec) two MPI ranks write the
# table of one process, byte for byte.
# Usage: batch_test.sh MMGKIT_BINARY [MPIEXEC]
set -euo pipefail
mmgkit=$1
mpiexec=${2:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
cat > study.yaml <<'YAML'
format: mmgkit-study/1
name: turns for the batch test
command: turn kvlcc2 --heading-change 360
seed: 3
runs: 2500
parameters:
  - name: --rudder
    unit: deg
    values: [15, 35]
  - name: --speed
    unit: kn
    uniform: {min: 10, max: 16}
outputs: [advance_L, tactical_diameter_L]
exceedance:
  - {output: tactical_diameter_L, above: 3.5}
YAML

"$mmgkit" batch study.yaml -o whole -q --threads 2 > /dev/null 2>&1
test "$(wc -l < whole/results.csv)" -eq 5001 || { echo "FAIL: expected 5000 rows"; exit 1; }

# Interrupted part-way (SIGTERM: a background job of a script ignores SIGINT, and the batch
# keeps a signal its caller ignores): the exit status is 130 and the journal keeps the runs done.
"$mmgkit" batch study.yaml -o cut -q --threads 2 > cut.out 2> cut.err &
pid=$!
for _ in $(seq 1 100); do
  [ -s cut/journal/rank0-0.csv ] && break
  sleep 0.02
done
kill -TERM "$pid"
status=0
wait "$pid" || status=$?
if [ "$status" -eq 130 ]; then
  grep -q "interrupted after" cut.err || { echo "FAIL: no interruption message"; exit 1; }
  done_before=$(cat cut/journal/rank0-*.csv | wc -l)
  echo "interrupted after $done_before runs"
elif [ "$status" -ne 0 ]; then
  echo "FAIL: interrupted batch exited $status"; cat cut.err; exit 1
else
  echo "note: the study finished before the interrupt arrived"
fi
"$mmgkit" batch study.yaml -o cut -q --threads 1 > /dev/null 2> resume.err
cmp whole/results.csv cut/results.csv || { echo "FAIL: resumed table differs"; exit 1; }
grep -q "done before (resumed)" resume.err || [ "$status" -eq 0 ] || {
  echo "FAIL: the second run did not resume"; cat resume.err; exit 1; }

# A journal torn by a hard kill: a line cut short, and a cut line joined to the next row (run
# 10's row after a torn "1" reads as run 110 with run 10's parameters): both are dropped and
# their runs done again, to the uninterrupted table.
mkdir -p torn/journal
cp whole/journal/study.txt torn/journal/
cat whole/journal/rank0-*.csv | sort -t, -k1,1n > all.csv
head -n 10 all.csv > torn/journal/rank0-0.csv
printf '1' >> torn/journal/rank0-0.csv
sed -n 11p all.csv >> torn/journal/rank0-0.csv
printf '12,ok,15' >> torn/journal/rank0-0.csv
"$mmgkit" batch study.yaml -o torn -q > /dev/null 2> torn.err
cmp whole/results.csv torn/results.csv || { echo "FAIL: a torn journal changed the table"; exit 1; }

# A changed study over the old journal is refused (exit 2), --fresh starts again.
sed -i 's/seed: 3/seed: 4/' study.yaml
if "$mmgkit" batch study.yaml -o cut -q > /dev/null 2> changed.err; then
  echo "FAIL: a changed study resumed an old journal"; exit 1
fi
grep -q "is of another study" changed.err || { echo "FAIL: message"; cat changed.err; exit 1; }
"$mmgkit" batch study.yaml -o cut -q --fresh > /dev/null 2>&1
sed -i 's/seed: 4/seed: 3/' study.yaml

if [ -n "$mpiexec" ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  "$mpiexec" -n 2 --oversubscribe "$mmgkit" batch study.yaml -o mpi -q --threads 1 > mpi.out 2>&1 ||
    { echo "FAIL: mpiexec"; cat mpi.out; exit 1; }
  cmp whole/results.csv mpi/results.csv || { echo "FAIL: 2 MPI ranks gave another table"; exit 1; }
  cmp whole/summary.json mpi/summary.json || { echo "FAIL: 2 MPI ranks gave another summary"; exit 1; }
  echo "2 MPI ranks: the same table"
fi
echo PASS
