# A generic pure car and truck carrier (all particulars ASSUMED, see pcc_particulars.yaml): the
# output of `mmgkit estimate pcc_particulars.yaml` with two changes made by hand (written when
# `--hull auto` took Yoshimura & Masumoto (2012) below C_B 0.70, so its hull derivatives are
# those of `--hull yoshimura2012`; auto now takes Kijima's, docs/estimators_across_ships.md):
# - wind method blendermann:car_carrier instead of Isherwood (1972): the box-shaped car decks
#   (A_SS/A_L = 0.84) lie outside the merchant ships of Isherwood's regression, while Blendermann
#   (1994) gives parameters measured on car carriers;
# - an assumed bow thruster (lateral_thrusters), as such ships have for berthing in wind.
# It illustrates wind studies (mmgkit checkhelm pcc, data/scenarios/car_carrier_beam_wind.yaml);
# it is not a prediction for any real ship.
# Written by mmgkit. Every value names its source.
format: mmgkit-ship/1
name: "PCTC (assumed)"
description: "generic pure car and truck carrier, full scale, all particulars assumed"
references:
  "assumed": "typical of 6 000-car PCTCs of 190-200 m; not any real ship"

particulars:
  L_pp: {value: 190, unit: m, source: "given: assumed"}
  B: {value: 32.26, unit: m, source: "given: assumed (the old Panama limit, usual for the type)"}
  d: {value: 9, unit: m, source: "given: assumed design draught"}
  displacement: {value: 31443.822, unit: m3, source: "C_B L_pp B d with the given C_B"}
  x_G: {value: -3, unit: m, source: "given: assumed"}
  k_zz: {value: 0.25, source: "given: assumed"}
  water_density: {value: 1025, unit: kg/m3, source: "given: sea water, standard value"}
  D_P: {value: 6.6, unit: m, source: "given: assumed"}
  A_R: {value: 42, unit: m2, source: "given: assumed: L d / 40"}
  H_R: {value: 8.4, unit: m, source: "given: assumed"}
  rudder_rate: {value: 2.32, unit: deg/s, source: "given: assumed: SOLAS, 35 to 30 deg in 28 s"}
  rudder_max: {value: 35, unit: deg, source: "given: assumed"}

wind:
  L_oa: {value: 199.9, unit: m, source: "given: assumed"}
  A_F: {value: 1000, unit: m2, source: "given: assumed: 32 m beam x 31 m above water, rounded corners"}
  A_L: {value: 5800, unit: m2, source: "given: assumed: 199.9 m x 29 m mean height above water"}
  A_SS: {value: 4900, unit: m2, source: "given: assumed: the car decks' box above the freeboard deck"}
  S_P: {value: 470, unit: m, source: "given: assumed: the outline of a box 200 m x 33 m less the waterline"}
  C: {value: 98, unit: m, source: "given: assumed: centroid near the middle of L_oa"}
  masts: 1
  method: "blendermann:car_carrier"

hull:
  R_0: {value: 0.009592978583526252, source: "estimated: Holtrop & Mennen (1984), Schoenherr (ATTC-1947) friction, at 19.50 kn, full scale"}
  X_vv: {value: -0.06870300000000001, source: "estimated: Yoshimura & Masumoto (2012)"}
  X_vr: {value: 0.04220682417278919, source: "estimated: Yoshimura & Masumoto (2012)"}
  X_rr: {value: 0.002095646697465092, source: "estimated: Yoshimura & Masumoto (2012)"}
  X_vvvv: {value: 0.4535096000000002, source: "estimated: Yoshimura & Masumoto (2012)"}
  Y_v: {value: -0.28430428359109544, source: "estimated: Yoshimura & Masumoto (2012) (chosen for C_B < 0.7: medium/high-speed hulls)"}
  Y_r: {value: 0.05559760840628824, source: "estimated: Yoshimura & Masumoto (2012) (chosen for C_B < 0.7: medium/high-speed hulls)"}
  Y_vvv: {value: -0.6095846249225048, source: "estimated: Yoshimura & Masumoto (2012) (chosen for C_B < 0.7: medium/high-speed hulls)"}
  Y_vvr: {value: -0.75, source: "estimated: Yoshimura & Masumoto (2012) (chosen for C_B < 0.7: medium/high-speed hulls)"}
  Y_vrr: {value: -0.768462492250465, source: "estimated: Yoshimura & Masumoto (2012) (chosen for C_B < 0.7: medium/high-speed hulls)"}
  Y_rrr: {value: -0.051, source: "estimated: Yoshimura & Masumoto (2012) (chosen for C_B < 0.7: medium/high-speed hulls)"}
  N_v: {value: -0.09473684210526316, source: "estimated: Yoshimura & Masumoto (2012) (chosen for C_B < 0.7: medium/high-speed hulls)"}
  N_r: {value: -0.04218282548476455, source: "estimated: Yoshimura & Masumoto (2012) (chosen for C_B < 0.7: medium/high-speed hulls)"}
  N_vvv: {value: -0.2667000000000001, source: "estimated: Yoshimura & Masumoto (2012) (chosen for C_B < 0.7: medium/high-speed hulls)"}
  N_vvr: {value: -0.6099910000000001, source: "estimated: Yoshimura & Masumoto (2012) (chosen for C_B < 0.7: medium/high-speed hulls)"}
  N_vrr: {value: -0.287941103533788, source: "estimated: Yoshimura & Masumoto (2012) (chosen for C_B < 0.7: medium/high-speed hulls)"}
  N_rrr: {value: -0.03180500000000001, source: "estimated: Yoshimura & Masumoto (2012) (chosen for C_B < 0.7: medium/high-speed hulls)"}

inertia:
  m_x: {value: 0.007207608406288244, source: "estimated: Zhou (1983), fits of Motora's charts"}
  m_y: {value: 0.14705662417278917, source: "estimated: Zhou (1983), fits of Motora's charts"}
  J_z: {value: 0.009129664402066326, source: "estimated: Zhou (1983), fits of Motora's charts"}

propeller:
  k_0: {value: 0.43430858555367857, source: "estimated: Wageningen B-series (Oosterveld & van Oossanen 1975), P/D 0.950, Ae/A0 0.650, Z 5, Rn(0.75R) 41.2e6; quadratic fit over J in [0, 1.020], rms 0.0014"}
  k_1: {value: -0.2752551671873268, source: "estimated: Wageningen B-series (Oosterveld & van Oossanen 1975), P/D 0.950, Ae/A0 0.650, Z 5, Rn(0.75R) 41.2e6; quadratic fit over J in [0, 1.020], rms 0.0014"}
  k_2: {value: -0.15095205651798232, source: "estimated: Wageningen B-series (Oosterveld & van Oossanen 1975), P/D 0.950, Ae/A0 0.650, Z 5, Rn(0.75R) 41.2e6; quadratic fit over J in [0, 1.020], rms 0.0014"}
  x_P: {value: -0.48, source: "-0.48, a typical single-screw position (KVLCC2, Y&Y 2015; not given)"}

rudder:
  f_alpha: {value: 2.6204580152671757, source: "estimated: Fujii & Tsuda (1961) with aspect ratio H_R^2/A_R = 1.680"}
  x_R: {value: -0.5, source: "-0.5, the usual rudder position (not given)"}

interaction:
  t_P: {value: 0.19535143015551434, source: "estimated: Holtrop (1984), single screw"}
  w_P0: {value: 0.2566302501751491, source: "estimated: Holtrop (1984), single screw, full scale"}
  C_1: {value: 1.6651092223153954, source: "estimated: matched to w_P = w_P0 exp(-4 beta_P^2) (see estimators/src/interaction.cc)"}
  C_2_pos: {value: 1.345225576149171, source: "estimated: matched to w_P = w_P0 exp(-4 beta_P^2) (see estimators/src/interaction.cc)"}
  C_2_neg: {value: 1.345225576149171, source: "estimated: matched to w_P = w_P0 exp(-4 beta_P^2) (see estimators/src/interaction.cc)"}
  t_R: {value: 0.39, source: "estimated: Yoshimura & Masumoto (2012), constant"}
  a_H: {value: 0.20439, source: "estimated: Kijima et al. (1990), 0.627 C_B - 0.153"}
  x_H: {value: -0.45, source: "estimated: Aoki et al. (2006) / Kijima, -0.45"}
  epsilon: {value: 0.8768959584487535, source: "estimated: Lee & Shin (1998) (chosen for C_B < 0.7: nearer the captive-test values than Kijima's 0.803)"}
  kappa: {value: 0.47257600000000005, source: "estimated: Yoshimura & Masumoto (2012), 0.55 - 0.8 C_B B/L"}
  l_R: {value: -0.9, source: "estimated: Yoshimura & Masumoto (2012), -0.9"}
  gamma_R_pos: {value: 0.33936679999999997, source: "estimated: Yoshimura & Masumoto (2012), 2.06 C_B B/L + 0.14"}
  gamma_R_neg: {value: 0.33936679999999997, source: "estimated: Yoshimura & Masumoto (2012), 2.06 C_B B/L + 0.14"}

lateral_thrusters:
  - name: bow
    x: {value: 85.0, unit: m, source: "assumed: 0.45 L forward of midship"}
    z: {value: 5.0, unit: m, source: "assumed: tunnel axis a little above mid-draught"}
    diameter: {value: 2.4, unit: m, source: "assumed: typical for 1 600 kW"}
    power: {value: 1600, unit: kW, source: "assumed: about 0.28 kW per m2 of lateral windage, usual for the type"}
    time_to_full: {value: 10, unit: s, source: "assumed: controllable-pitch thruster"}

service:
  approach_speed: {value: 19.5, unit: kn, source: "given: assumed service speed"}
