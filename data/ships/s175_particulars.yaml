# S-175 container ship, full scale, by its principal particulars (Son & Nomoto 1981 as coded in
# MSS, via /work/shared/reference/ships/s175_particulars.csv, key S175ref). The propeller's pitch
# ratio, blade area ratio and blade number are NOT in the reference: assumed, labelled so. The
# published set (converted to MMG primes) is data/ships/s175.yaml; the comparison is in
# docs/estimators_across_ships.md.
format: mmgkit-particulars/1
name: S-175 (particulars)
description: S-175 container ship, full scale, estimated model
references:
  S175ref: >-
    /work/shared/reference/ships/s175_particulars.csv: K. Son, K. Nomoto (1981/1982) as coded in
    MSS (cybergalactic/MSS@736a3d1, CRAFT/SHIP/models/container.m, SIMcontainer.m)

hull:
  L_pp: {value: 175.0, unit: m, source: "S175ref (container.m)"}
  B: {value: 25.40, unit: m, source: "S175ref (container.m)"}
  d_fore: {value: 8.00, unit: m, source: "S175ref (container.m d_F)"}
  d_aft: {value: 9.00, unit: m, source: "S175ref (container.m d_A)"}
  displacement: {value: 21222, unit: m3, source: "S175ref (container.m)"}
  x_G: {value: 0.0, unit: m, source: "S175ref (container.m x_G = 0)"}
  k_zz: {value: 0.2399, source: "S175ref: sqrt(I'_z/m') = sqrt(0.000456/0.00792) (as data/ships/s175.yaml)"}
  water_density: {value: 1025, unit: kg/m3, source: "S175ref (container.m rho)"}

propeller:
  D_P: {value: 6.533, unit: m, source: "S175ref (container.m)"}
  P_D: {value: 1.0, source: "assumed: not in the reference (NOT FOUND there); a typical container-ship value"}
  Ae_A0: {value: 0.70, source: "assumed: not in the reference; typical of a container-ship propeller"}
  blades: {value: 5, source: "assumed: not in the reference; usual for a container ship"}

rudder:
  A_R: {value: 33.0376, unit: m2, source: "S175ref (container.m)"}
  H_R: {value: 7.758, unit: m, source: "sqrt(Lambda A_R) with container.m's aspect ratio 1.8219 (no span published; as s175.yaml)"}
  rate: {value: 5.0, unit: deg/s, source: "S175ref (container.m Ddelta_max, as modelled; as s175.yaml)"}
  max_angle: {value: 35, unit: deg, source: "assumed: SOLAS II-1/29.3.2 (container.m saturates at 10 deg, the range of its data; as s175.yaml)"}

service:
  approach_speed: {value: 13.607, unit: kn, source: "S175ref (SIMcontainer.m U = 7.0 m/s)"}
