# KCS (KRISO container ship), full scale, with the MMG coefficient set of Yoshimura's SIMMAN 2008
# study ("Analysis of steady hydrodynamic force components and prediction of manoeuvring ship
# motion with KVLCC1, KVLCC2 and KCS", SIMMAN 2008 proceedings; key Y2008) as coded in the public
# KCS MMG code files typed into /work/shared/reference/ships/kcs_{particulars,coefficients}.csv
# (key KCSref). CONFIDENCE: LOW-MEDIUM: one origin (the code files look like one author's
# family), the paper itself was not available, and its authorship is not verified.
#
# Conversion from the set's drift-angle form (beta = atan2(-v', u') ~ -v', r' = r L/U; forces
# over 0.5 rho L d U^2, moment over 0.5 rho L^2 d U^2, the MMG normalisation, so no L/d factor):
#   Y'_v = -Y'_b, Y'_vvv = -Y'_bbb, Y'_vvr = Y'_bbr, Y'_vrr = -Y'_brr (same for N), X'_vv = X'_bb,
#   X'_vvvv = X'_bbbb, R'_0 = -X'_0.
# The set lists the combinations (X'_br - m'_y) = -0.1084 and (Y'_r - m'_x) = 0.0398: the code's
# equations keep only m' on the left, so X'_vr = -X'_br = 0.1084 - m'_y and Y'_r = 0.0398 + m'_x,
# with the code's added masses below.
#
# Values missing from the set, and the choice made:
# - m_x, m_y, J_z: the code gives 1790.85, 44324.18 and 140067300 divided by 0.5 L^2 d and
#   0.5 L^4 d (units unclear, "from MDLHydroD"); taken as the code divides them: m'_x 0.0062692,
#   m'_y 0.15516, J'_z 0.0092690 (m' = 0.1821, so m'_y/m' = 0.85, plausible for this hull).
# - C_1, C_2 (wake change in manoeuvring): not in the set. ASSUMED KVLCC2's (Y&Y 2015: 2.0,
#   1.6, 1.1); excluded from the estimate/published ratio table (docs/estimators_across_ships.md).
# - rudder_max 35 deg: assumed (the usual hard-over angle); not in the reference.
# - No propeller_revolutions: mmgkit solves the self-propulsion point (the code files run at
#   115.5 rpm at 24 kn, with their own resistance; mmgkit's point is printed by `mmgkit turn`).
# - No K_Q, no windage, no roll: none in the reference.
format: mmgkit-ship/1
name: KCS
description: KRISO container ship, full scale, MMG set of Yoshimura's SIMMAN 2008 study as publicly coded (low-medium confidence)
references:
  Y2008: >-
    Y. Yoshimura, SIMMAN 2008 proceedings, "Analysis of steady hydrodynamic force components and
    prediction of manoeuvring ship motion with KVLCC1, KVLCC2 and KCS" (authorship as stated in
    the code files, not verified), as coded in public KCS MMG code files
  KCSref: >-
    /work/shared/reference/ships/kcs_particulars.csv and kcs_coefficients.csv (the code files
    above; SIMMAN 2020 test cases 3.2 and 4.2, simman2020.kr)
  Y&Y2015: >-
    H. Yasukawa, Y. Yoshimura (2015), Introduction of MMG standard method for ship maneuvering
    predictions, J. Mar. Sci. Technol. 20:37-52 (KVLCC2 wake change, assumed here)

particulars:
  L_pp: {value: 230.0, unit: m, source: "KCSref (code files; SIMMAN 2020 ship data)"}
  B: {value: 32.2, unit: m, source: "KCSref (code files; SIMMAN 2020 ship data)"}
  d: {value: 10.8, unit: m, source: "KCSref (even keel; SIMMAN 2020 case 3.2)"}
  displacement: {value: 52030, unit: m3, source: "KCSref (SIMMAN 2020 ship data summary, secondary)"}
  x_G: {value: -3.404, unit: m, source: "KCSref (code files, + forward)"}
  k_zz: {value: 0.25, source: "KCSref (code files)"}
  water_density: {value: 1025, unit: kg/m3, source: "sea water, standard value"}
  D_P: {value: 7.9, unit: m, source: "KCSref (code files)"}
  A_R: {value: 45.28, unit: m2, source: "KCSref (code files: L d / 54.86)"}
  H_R: {value: 9.90, unit: m, source: "sqrt(Lambda A_R), Lambda 2.164 (code files; = D_P/eta, eta 0.7979)"}
  rudder_rate: {value: 2.32, unit: deg/s, source: "KCSref (SIMMAN 2020 case 3.2, full scale)"}
  rudder_max: {value: 35, unit: deg, source: "assumed: the usual hard-over angle (not in the reference)"}

hull:
  R_0: {value: 0.0167, source: "Y2008 X'_0 = -0.0167 (R'_0 = -X'_0)"}
  X_vv: {value: -0.0549, source: "Y2008 X'_bb"}
  X_vr: {value: -0.046764, source: "Y2008 (X'_br - m'_y) = -0.1084: X'_vr = 0.1084 - m'_y (header)"}
  X_rr: {value: -0.012, source: "Y2008 X'_rr"}
  X_vvvv: {value: -0.0417, source: "Y2008 X'_bbbb"}
  Y_v: {value: -0.2252, source: "Y2008 Y'_b = 0.2252, Y'_v = -Y'_b"}
  Y_r: {value: 0.046069, source: "Y2008 (Y'_r - m'_x) = 0.0398, + m'_x (header)"}
  Y_vvv: {value: -1.7179, source: "Y2008 Y'_bbb = 1.7179, Y'_vvv = -Y'_bbb"}
  Y_vvr: {value: -0.4832, source: "Y2008 Y'_bbr (= Y'_vvr)"}
  Y_vrr: {value: -0.8341, source: "Y2008 Y'_brr = 0.8341, Y'_vrr = -Y'_brr"}
  Y_rrr: {value: -0.005, source: "Y2008 Y'_rrr"}
  N_v: {value: -0.1111, source: "Y2008 N'_b = 0.1111, N'_v = -N'_b"}
  N_r: {value: -0.0465, source: "Y2008 N'_r"}
  N_vvv: {value: -0.1752, source: "Y2008 N'_bbb = 0.1752, N'_vvv = -N'_bbb"}
  N_vvr: {value: -0.6168, source: "Y2008 N'_bbr (= N'_vvr)"}
  N_vrr: {value: -0.0512, source: "Y2008 N'_brr = 0.0512, N'_vrr = -N'_brr"}
  N_rrr: {value: -0.0387, source: "Y2008 N'_rrr"}

inertia:
  m_x: {value: 0.0062692, source: "KCSref code files 1790.85/(0.5 L^2 d) (units unclear, header)"}
  m_y: {value: 0.15516, source: "KCSref code files 44324.18/(0.5 L^2 d) (units unclear, header)"}
  J_z: {value: 0.0092690, source: "KCSref code files 140067300/(0.5 L^4 d) (units unclear, header)"}

propeller:
  k_0: {value: 0.5228, source: "Y2008 K_T = a0 + a1 J + a2 J^2, a0"}
  k_1: {value: -0.439, source: "Y2008 K_T a1"}
  k_2: {value: -0.0609, source: "Y2008 K_T a2"}
  x_P: {value: -0.4565, source: "Y2008 x'_P (code comment: assumed 10 m ahead of the rudder)"}

rudder:
  f_alpha: {value: 3.0053, source: "Y2008 6.13 Lambda/(2.25 + Lambda), Lambda 2.164 (Fujii's formula)"}
  x_R: {value: -0.5, source: "Y2008 x'_R"}

interaction:
  t_P: {value: 0.207, source: "Y2008 1 - t_P = 0.793"}
  w_P0: {value: 0.355, source: "Y2008 1 - w_P = 0.645"}
  C_1: {value: 2.0, source: "assumed: KVLCC2's (Y&Y2015); not in the set (header)"}
  C_2_pos: {value: 1.6, source: "assumed: KVLCC2's (Y&Y2015, beta_P > 0); not in the set (header)"}
  C_2_neg: {value: 1.1, source: "assumed: KVLCC2's (Y&Y2015, beta_P < 0); not in the set (header)"}
  t_R: {value: 0.258, source: "Y2008 1 - t_R = 0.742"}
  a_H: {value: 0.361, source: "Y2008 a_H"}
  x_H: {value: -0.436, source: "Y2008 x'_H"}
  epsilon: {value: 0.956, source: "Y2008 epsilon"}
  kappa: {value: 0.633, source: "Y2008 kappa"}
  l_R: {value: -0.755, source: "Y2008 l'_R"}
  gamma_R_pos: {value: 0.492, source: "Y2008 gamma_R for beta_R > 0 (the set's 'beta_P > 0')"}
  gamma_R_neg: {value: 0.338, source: "Y2008 gamma_R for beta_R <= 0"}

service:
  approach_speed: {value: 24, unit: kn, source: "KCSref (SIMMAN 2020 case 3.2, Fn 0.26)"}
  loading_condition: {value: "design draught 10.8 m, even keel", source: "KCSref (SIMMAN 2020 case 3.2)"}
