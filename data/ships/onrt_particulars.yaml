# ONR Tumblehome model (ONRT), MODEL SCALE (1:48.935), by its principal particulars
# (/work/shared/reference/ships/onrt_particulars.csv, key ONRTref; the values of
# data/ships/onrt.yaml). The ship is TWIN SCREW, TWIN RUDDER; a particulars file describes a
# single-screw ship, so this file holds ONE propeller of the model's diameter and ONE rudder of
# the model's total rudder area (2 x 0.012 m2, span as one of them): its hull and added-mass
# estimates can be compared with the published set, its propeller, rudder and interaction
# estimates and its manoeuvres cannot (docs/estimators_across_ships.md).
format: mmgkit-particulars/1
name: ONRT (particulars)
description: ONR Tumblehome model, model scale, single-screw stand-in, estimated model
references:
  ONRTref: >-
    /work/shared/reference/ships/onrt_particulars.csv: SIMMAN 2020 case 5.2 instructions and
    WangziMax/Alongside-replenishment-control ONRT.m (LOW confidence)

hull:
  L_pp: {value: 3.147, unit: m, source: "ONRTref (SIMMAN 2020; ONRT.m)"}
  B: {value: 0.384, unit: m, source: "ONRTref (ONRT.m)"}
  d: {value: 0.112, unit: m, source: "ONRTref (ONRT.m), even keel assumed"}
  displacement: {value: 0.0726, unit: m3, source: "ONRTref mass 72.6 kg / 1000 kg/m3 (C_B 0.535)"}
  x_G: {value: 0.0, unit: m, source: "assumed 0: ONRT.m has no x_G term (as onrt.yaml)"}
  k_zz: {value: 0.246, source: "ONRTref (SIMMAN 2020; ONRT.m)"}
  water_density: {value: 1000, unit: kg/m3, source: "ONRTref (ONRT.m, fresh water)"}
  water_temperature: {value: 20, unit: degC, source: "assumed: a model basin (not in the reference)"}

propeller:
  D_P: {value: 0.1066, unit: m, source: "ONRTref (ONRT.m, each of two)"}
  P_D: {value: 1.2, source: "assumed: not in the reference; the published K_T reaches zero near J 1.7, a high pitch"}
  Ae_A0: {value: 0.70, source: "assumed: not in the reference"}
  blades: {value: 5, source: "assumed: not in the reference"}

rudder:
  A_R: {value: 0.024, unit: m2, source: "ONRTref 2 x 0.012 m2 (twin rudders as one: single-screw stand-in)"}
  H_R: {value: 0.1191, unit: m, source: "sqrt(Lambda A_R) of one rudder, Lambda 1.1814 (as onrt.yaml)"}
  rate: {value: 35.0, unit: deg/s, source: "ONRTref (SIMMAN 2020, model scale)"}
  max_angle: {value: 35, unit: deg, source: "assumed: the usual steering-gear limit (as onrt.yaml)"}

service:
  approach_speed: {value: 1.11, unit: m/s, source: "ONRTref (SIMMAN 2020, Fr 0.20)"}
