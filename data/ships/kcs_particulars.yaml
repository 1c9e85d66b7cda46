# KCS (KRISO container ship), full scale, by its principal particulars, as typed into
# /work/shared/reference/ships/kcs_particulars.csv (key KCSref). The propeller's pitch ratio,
# blade area ratio and blade number are NOT in the reference (nor any windage): they are
# assumed, labelled so, and `mmgkit estimate` estimates everything else. The published MMG set
# of the same hull is data/ships/kcs.yaml; docs/estimators_across_ships.md compares the two.
format: mmgkit-particulars/1
name: KCS (particulars)
description: KRISO container ship, full scale, estimated model
references:
  KCSref: >-
    /work/shared/reference/ships/kcs_particulars.csv: KCS MMG code files (public copies; RPM and
    coefficients "from Yoshimura's SIMMAN study", SIMMAN 2008 proceedings) and the SIMMAN 2020
    test cases 3.2 and 4.2 (simman2020.kr)

hull:
  L_pp: {value: 230.0, unit: m, source: "KCSref (KCS MMG code files; SIMMAN 2020 ship data)"}
  B: {value: 32.2, unit: m, source: "KCSref (KCS MMG code files; SIMMAN 2020 ship data)"}
  d: {value: 10.8, unit: m, source: "KCSref (even keel; SIMMAN 2020 case 3.2)"}
  displacement: {value: 52030, unit: m3, source: "KCSref (SIMMAN 2020 ship data summary, secondary; C_B 0.651 gives 52067)"}
  x_G: {value: -3.404, unit: m, source: "KCSref (KCS MMG code files, + forward)"}
  k_zz: {value: 0.25, source: "KCSref (KCS MMG code files; SIMMAN 2020 in air 0.258)"}
  water_density: {value: 1025, unit: kg/m3, source: "sea water, standard value"}

propeller:
  D_P: {value: 7.9, unit: m, source: "KCSref (KCS MMG code files)"}
  P_D: {value: 1.0, source: "assumed: not in the reference; a typical fixed-pitch container-ship value"}
  Ae_A0: {value: 0.80, source: "assumed: not in the reference; typical of a 5-bladed container-ship propeller"}
  blades: {value: 5, source: "assumed: not in the reference; usual for a container ship of this size"}

rudder:
  A_R: {value: 45.28, unit: m2, source: "KCSref (KCS MMG code files: L d / 54.86)"}
  H_R: {value: 9.90, unit: m, source: "sqrt(Lambda A_R) with the code files' aspect ratio Lambda 2.164 (= D_P/eta with eta 0.7979)"}
  type: mariner (semi-balanced horn)
  rate: {value: 2.32, unit: deg/s, source: "KCSref (SIMMAN 2020 case 3.2, full scale)"}
  max_angle: {value: 35, unit: deg, source: "assumed: the usual hard-over angle (SOLAS II-1/29.3.2)"}

service:
  approach_speed: {value: 24, unit: kn, source: "KCSref (SIMMAN 2020 case 3.2, Fn 0.26)"}
