#!/usr/bin/env bash
# The main job on the bundled example: KVLCC2 standard manoeuvres (35 deg turns both ways,
# 10/10 and 20/20 zig-zags both ways, the crash stop and the spiral), analysed against IMO
# MSC.137(76), with a report.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/apps/mmgkit standard kvlcc2 -o mmgkit-output/KVLCC2
# Its wheelhouse poster and pilot card (IMO A.601(15)), printable.
./build/apps/mmgkit poster kvlcc2 -o mmgkit-output/KVLCC2/poster.pdf
# The validation report beside it: KVLCC2 against MARIN's free-running runs (SIMMAN 2008), read
# in place from the shared data beside the clone when they are there (docs/validation.md).
MARIN=../shared/data/kvlcc2_simman2008
if [ -d "$MARIN" ]; then
  ./build/apps/mmgkit validate kvlcc2 "$MARIN"/MARIN_FREE_KVLCC2_{tc_35,tc_-35,zz_10,zz_-10}_m.dat \
    -o mmgkit-output/KVLCC2-validation --title "KVLCC2 (Yasukawa & Yoshimura 2015) against MARIN free-running tests"
else
  echo "no validation report: the SIMMAN 2008 data are not at $MARIN"
fi
