#!/usr/bin/env bash
# Esso Osaka 3 m model, free-running pond runs (dataset FRT-DS-ESSO, NAOE-5thLab, CC BY-NC-SA 4.0;
# cite Wakita et al. 2022, doi:10.1007/s00773-021-00867-1, and Miyauchi et al. 2022,
# doi:10.1007/s00773-022-00889-3): the published low-speed MMG model (data/ships/esso_osaka.yaml)
# and one fitted here on a training subset, both validated on the runs held out
# (docs/validation.md). The data are read in place from ../shared beside the clone.
#   scripts/esso-osaka-study.sh [OUTPUT_DIR]   (default mmgkit-output/EssoOsaka; about 3 min)
set -euo pipefail
cd "$(dirname "$0")/.."
D=../shared/data/esso_osaka_frt
if [ ! -d "$D" ]; then
  echo "the Esso Osaka pond data are not at $D" >&2
  exit 1
fi
bash scripts/build.sh
out=${1:-mmgkit-output/EssoOsaka}
mkdir -p "$out"
# Training: the 14-Sep turns, four zig-zags and one random run; held out: the 14-Oct turns (another
# day), the other zig-zags, the other random runs and every berthing run (low speed, astern).
# turn_cut_14-Sep-2020_15_58_08 repeats the first 287 s of turn_14-Sep-2020_15_58_08: not used.
train=(turning/turn_14-Sep-2020_13_39_32 turning/turn_14-Sep-2020_14_16_04
  turning/turn_14-Sep-2020_15_58_08 turning/turn_cut_14-Sep-2020_16_09_02
  zigzag/zigzag_31-Jul-2020_13_04_24 zigzag/zigzag_31-Jul-2020_13_22_52
  zigzag/zigzag_31-Jul-2020_13_50_28 zigzag/zigzag_31-Jul-2020_13_57_45
  random/random_06-Aug-2020_16_24_25_5)
held=(turning/turn_14-Oct-2020_14_08_51 turning/turn_14-Oct-2020_14_29_49
  turning/turn_14-Oct-2020_14_56_07 turning/turn_14-Oct-2020_15_21_57
  zigzag/zigzag_31-Jul-2020_13_14_21 zigzag/zigzag_31-Jul-2020_13_29_19
  zigzag/zigzag_31-Jul-2020_14_03_39 random/random_06-Aug-2020_16_24_25_4
  random/random_06-Aug-2020_16_24_25_6 berthing/berthing_12-Nov-2020_11_07_23
  berthing/berthing_12-Nov-2020_11_14_47 berthing/berthing_12-Nov-2020_13_37_05)
logs=() validate=() held_logs=()
for r in "${train[@]}"; do logs+=(--log "$D/$r.csv"); done
for r in "${held[@]}"; do validate+=(--validate "$D/$r.csv"); held_logs+=(--log "$D/$r.csv"); done
# Yaw damping, the cross-flow yaw term and the rudder: the coefficients the turns and zig-zags
# determine (docs/validation.md has the other sets tried).
./build/apps/mmgkit identify trials esso_osaka --dt 0.3 --prior 0.3 "${logs[@]}" \
  --fit low_speed_hull.N_v,low_speed_hull.N_r,low_speed_hull.C_rN,interaction.gamma_R_pos,interaction.gamma_R_neg,rudder.f_alpha \
  "${validate[@]}" -o "$out/esso_osaka_fitted.yaml" | grep -v '^iteration' | tee "$out/fit.txt"
./build/apps/mmgkit validate esso_osaka "${held_logs[@]}" -o "$out/published" \
  --title "Esso Osaka 3 m model, published low-speed MMG (Miyauchi et al. 2022): held-out pond runs"
./build/apps/mmgkit validate "$out/esso_osaka_fitted.yaml" "${held_logs[@]}" -o "$out/fitted" \
  --title "Esso Osaka 3 m model, fitted to the training runs: held-out pond runs"
echo "wrote $out/published/report.html and $out/fitted/report.html"
