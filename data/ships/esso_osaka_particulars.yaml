# Esso Osaka 3 m free-running model (Osaka University), MODEL SCALE, fresh water, by its
# principal particulars (/work/shared/reference/ships/esso_osaka_particulars.csv, key ESSOref;
# the same values as data/ships/esso_osaka.yaml). The propeller's blade number and blade area
# ratio are NOT in the reference: assumed, labelled so. The published low-speed MMG set of this
# model is data/ships/esso_osaka.yaml; the comparison is in docs/estimators_across_ships.md.
# The estimate runs at this length (no --scale): Holtrop & Mennen then works at the model's
# Reynolds number, with the correlation allowance of a 3 m "ship" (small at this length).
format: mmgkit-particulars/1
name: Esso Osaka 3 m model (particulars)
description: Esso Osaka 3 m model, model scale, fresh water, estimated model
references:
  ESSOref: >-
    /work/shared/reference/ships/esso_osaka_particulars.csv: NAOE-5thLab/FRT-DS-ESSO README
    (Wakita et al. 2022) and NAOE-5thLab/mmg-1p1r-simulator principal_particulars.csv
    (Miyauchi et al. 2022)

hull:
  L_pp: {value: 3.0, unit: m, source: "ESSOref (FRT-DS-ESSO README; principal_particulars.csv)"}
  B: {value: 0.48925, unit: m, source: "ESSOref (principal_particulars.csv)"}
  d: {value: 0.20114, unit: m, source: "ESSOref (principal_particulars.csv), even keel"}
  displacement: {value: 0.24509, unit: m3, source: "ESSOref mass 244.6 kg / 998 kg/m3 (as esso_osaka.yaml)"}
  x_G: {value: 0.09357, unit: m, source: "ESSOref x_lcg 0.03119 L (principal_particulars.csv)"}
  k_zz: {value: 0.25, source: "assumed: the usual tanker value; the reference gives only I'_zz + J'_zz (as esso_osaka.yaml)"}
  water_density: {value: 998, unit: kg/m3, source: "ESSOref (fresh water, Inukai pond)"}
  water_temperature: {value: 20, unit: degC, source: "assumed: a pond in the test season (not in the reference)"}

propeller:
  D_P: {value: 0.084, unit: m, source: "ESSOref (FRT-DS-ESSO README; principal_particulars.csv)"}
  P_D: {value: 0.7151, source: "ESSOref (principal_particulars.csv pitchr)"}
  Ae_A0: {value: 0.50, source: "assumed: not in the reference; typical of a VLCC propeller"}
  blades: {value: 4, source: "assumed: not in the reference; usual for a VLCC"}

rudder:
  A_R: {value: 0.01063, unit: m2, source: "ESSOref (principal_particulars.csv)"}
  H_R: {value: 0.12790, unit: m, source: "sqrt(A_R Lambda), Lambda 1.539 (principal_particulars.csv; as esso_osaka.yaml)"}
  rate: {value: 20, unit: deg/s, source: "the NAOE simulator's actuator limit (as esso_osaka.yaml)"}
  max_angle: {value: 35, unit: deg, source: "the NAOE simulator's actuator bounds (as esso_osaka.yaml)"}

service:
  approach_speed: {value: 0.38, unit: m/s, source: "the pond turning runs at 10 rps (as esso_osaka.yaml)"}
