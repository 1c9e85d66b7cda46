# Esso Osaka (278,000 dwt VLCC), the 3 m free-running model of Osaka University, MODEL SCALE
# (L_pp 3.0 m, fresh water), with the low-speed MMG set identified for it: Yoshimura-type cross-flow
# hull for all drift angles, four-quadrant propeller side force, rudder inflow for every quadrant.
# Key MMP2022: Y. Miyauchi, A. Maki, N. Umeda, D. M. Rachman, Y. Akimoto (2022), J. Mar. Sci.
# Technol. 27(2):1065-1083, doi:10.1007/s00773-022-00889-3, as coded in the public simulator
# github NAOE-5thLab/mmg-1p1r-simulator (input_csv/MMG_params.csv column params_init,
# principal_particulars.csv; subroutine hullforce.py, propellerforce.py, rudderforce.py), typed into
# /work/shared/reference/notes/07_esso_osaka_3m_lowspeed_mmg_params.csv (column A) and
# 01_esso_osaka_3m_model_particulars.csv. The model itself and the pond runs this file is checked
# against: dataset FRT-DS-ESSO (NAOE-5thLab), licence CC BY-NC-SA 4.0, to be cited as
#   K. Wakita, A. Maki, N. Umeda, Y. Miyauchi, T. Shimoji, D. M. Rachman, Y. Akimoto (2022), "On
#   neural network identification for low-speed ship maneuvering model", J. Mar. Sci. Technol.
#   27(1):772-785, doi:10.1007/s00773-021-00867-1, and MMP2022 above.
# This is a model-scale ship: no --scale is meant (the full ship is about 108 times larger, notes
# 01_esso_osaka.md; the coefficient set belongs to the model's Reynolds number).
#
# Choices (and what the published model has that mmgkit cannot take):
# - Labels: source A (mmg-1p1r-simulator) is taken where the two public copies swap Y'_r/N'_v
#   (A: Y'_r = 0.116, N'_v = -0.1458, X'_vr = -0.0081; B swaps the first two, X'_vr 0.4535):
#   A agrees with Kijima et al. (1990) for this hull (Y'_r 0.114, N'_v -0.134) and puts the drift
#   force ahead of midship; B's does not (tests/simulate/hull_low_speed_test.cc,
#   EssoOsakaCoefficients.LabelsAreTheOnesWithTheLateralForceForward). The CMA-ES set of source B
#   is not used (several values outside A's own identification bounds).
# - hull_model: cross_flow (the set was identified in that form). The standard `hull` section, which
#   the reader requires, holds NO published MMG standard set: none exists for this model (the only
#   other Esso Osaka set, Abkowitz 1980 in ships/esso_osaka_coefficients.csv, is a full-scale
#   Abkowitz polynomial on 0.5 rho L^2 U^2 with the rudder and thrust inside, not the MMG form).
#   It repeats the cross-flow set's linear terms (R_0 = -X'_0F, X'_vr, Y'_v, Y'_r, N'_v, N'_r) with
#   every nonlinear term 0: run with hull_model standard it is a linear hull, valid only at small
#   drift. The cross-flow set is what runs.
# - k_1 = -0.3323 (both NAOE csv copies); -0.3223 appears only in a full-scale F90 copy (typo).
# - Yaw inertia: MMP2022 give only the sum I'_zz(G) + J'_zz = 0.0286 (their equations use
#   I_zz + J_zz + x_G^2 m, the same structure as mmgkit's). Split with k_zz = 0.25 (the usual tanker
#   value, as KVLCC2): m' k_zz^2 = 0.27078 x 0.0625 = 0.016924, J'_z = 0.0286 - 0.016924 = 0.011676.
#   Only the sum enters the motion, so the split does not change any result.
# - Wake: MMP2022 use 1 - w_P = (1 - w_P0) + tau |b| + C_P b^2 with b = v' + x'_P r' (tau 0.871,
#   C_P -0.359; symmetric in b, clipped to (0, 1]); mmgkit's form is (1 - w_P0)(1 + (1 -
#   exp(-C_1 |beta_P|))(C_2 - 1)) with beta_P = beta - x'_P r' (|beta_P| = |b| at small drift).
#   C_1 = 1.30, C_2 = 2.86 on both sides: least squares to MMP2022's curve over |b| in [0, 1] rad
#   (largest error 0.010 in 1 - w_P there: 0.474/0.470 at 0.1, 0.677/0.677 at 0.4, 0.850/0.853 at
#   0.8, 0.908/0.898 at 1.0). Beyond 1 rad ours keeps rising (0.953 against 0.914 at 1.2 rad, 1.01
#   against 0.87 at 90 deg, tending to 1.10, i.e. w_P slightly < 0 at beam-on drift), where the
#   propeller inflow u(1 - w_P) is small anyway. The pond's 35 deg turns reach |b| ~ 0.9.
# - Rudder inflow: MMP2022's k_x = kappa epsilon = 0.288 and epsilon 1.42 give kappa = 0.288/1.42
#   = 0.2028 (their code: kappa_rudder = kx_rudder / epsilon_rudder; same formula as mmgkit's
#   u_R, with eta = D_P/H_R). Their reversed-propeller k_x,rev = 0.144 equals mmgkit's built-in
#   kappa epsilon/2 = 0.1440 exactly. Their C_PR = -0.176 (extra u^2 term of the Kitagawa u_R for
#   n < 0) has no key: mmgkit uses 0 there (model.h).
# - gamma_R: MMP2022 (rudderforce.py) v_R = -gamma (v + l_R r), gamma = gammaP if v + x_R r >= 0
#   else gammaN (v to starboard, r to starboard, as mmgkit). mmgkit's v_R = gamma U beta_R with
#   U beta_R = U beta - l'_R r L ~ -(v + l_R r), gamma_R_pos for U beta_R > 0, i.e. for
#   v + l_R r < 0: that is their gammaN side. So gamma_R_pos = gammaN = 0.4406 and gamma_R_neg =
#   gammaP = 0.3506 (the labels swap; the larger value on the beta_R > 0 side, as KVLCC2's 0.640 >
#   0.395). Their switch tests v + x_R r (x_R = -0.5 L) where ours tests v + l_R r (l_R = -1.08 L):
#   the two differ only for v between -x_R r and -l_R r, which a steady turn does not reach.
# - Rudder: f_alpha = 6.13 Lambda/(2.25 + Lambda) = 2.4899 (Fujii, Lambda 1.539; MMP2022 switch_fn
#   1), H_R = sqrt(A_R Lambda) = 0.12790 m (as their code's rudder height), x_R = -1.5 m = -0.5 L.
#   Rate 20 deg/s: the NAOE simulator's rudder actuator limit (pyshipsim Rudder K = 20 deg/s); the
#   pond log's rudder channel steps 0 -> 35 deg within one 0.1 s sample, so the data do not resolve
#   the gear rate. Max 35 deg: the same actuator's bounds, and the pond turns' 34.9-35.3 deg.
# - Propeller: first-quadrant K_T of MMP2022; reversed propeller and going astern use mmgkit's
#   scaled B4-70 series, NOT MMP2022's Hachii thrust law (C_3 -0.251, C_6 -0.175, C_7 0.33,
#   C_10 -0.233, no key) nor their K_T(J_s) polynomial astern with n > 0. The side force
#   (propeller_lateral) is theirs: Hachii A_1..A_5/B_1..B_5 (n < 0) and Ueno's Seiun-maru
#   A_6..A_8/B_6..B_8 (n > 0, u < 0), source A = B "EDF original" (as EssoOsaka3mLateral in
#   propeller_force.h). Y_T = N_T = 0: no ahead walk in MMP2022 (Y_P = N_P = 0 in the 1st quadrant).
#   No K_Q is published for this propeller: no propeller_torque, no engine (revolutions fixed).
# - Wind: MMP2022 compute the wind loads with Fujiwara's (1998) regression (NAOEsim wind.py; notes
#   06_fujiwara_wind_regression_coeffs.csv), so method fujiwara with their above-water particulars
#   (notes 01_esso_osaka_3m_model_particulars.csv, from principal_particulars.csv; the FRT-DS-ESSO
#   README's A_T 0.135 / A_L 0.520 m2 are the same values rounded). L_oa: none is published for the
#   model; wind.py puts L_pp (3.0 m) where the regression wants the length, for its ratios and for
#   N = C_N q A_L L, so L_oa = 3.0 m here reproduces the published model's loads (docs/wind.md's
#   comparison takes 3.166 m = 3.0 x 343/325 from the full-scale ratio instead: C_X, C_Y change by
#   at most 0.01, C_N by 0.008, C_K by up to 0.11). The middle of that length is midship (x_mid 0),
#   so C (from the bow) = 1.5 m - LCW and C_BR = LCBR. Not used: the Fujiwara amplitudes XX0..NN3
#   of source B (notes 07): its "EDF original" column repeats gamma_R (0.4406, 0.3506) as XX0, XX1
#   (a column shift), and its CMA-ES set (head-wind C_X -1.46, twice the regression's) is rejected
#   with the rest of B. The air density is mmgkit's fixed 1.225 kg/m3 (WindLoad::rho_air, ISO
#   standard atmosphere at 15 deg C; no ship-file key): the outdoor pond runs (July to November)
#   had about 1.16 (30 deg C) to 1.22 kg/m3 (15 deg C), so up to 5 % less wind load. The pond logs'
#   true wind (wind_velo_true, read by ReadFrtLog) is measured on board, not at 10 m.
# - Not mapped at all: the bow and stern thrusters (D 0.050 m, coefficients not published), the
#   Yasukawa 2nd-quadrant u_R option (switch_ur 2, not the published default).
# - Service: 10 rps, the pond turning runs' revolutions; approach 0.38 m/s, the mean speed at the
#   rudder execute of the seven 10 rps turning runs (0.345-0.422 m/s; the model was still
#   accelerating slightly). This set's self-propulsion speed at 10 rps is about 0.40 m/s.
format: mmgkit-ship/1
name: Esso Osaka 3 m model
description: Esso Osaka 3 m free-running model (Osaka Univ.), model scale, fresh water, low-speed MMG of Miyauchi et al. 2022 (cross-flow hull)
references:
  MMP2022: >-
    Y. Miyauchi, A. Maki, N. Umeda, D. M. Rachman, Y. Akimoto (2022), System parameter exploration
    of ship maneuvering model for automatic docking/berthing using CMA-ES, J. Mar. Sci. Technol.
    27(2):1065-1083, doi:10.1007/s00773-022-00889-3; values as in github
    NAOE-5thLab/mmg-1p1r-simulator input_csv/MMG_params.csv (params_init) and
    principal_particulars.csv (notes/07_esso_osaka_3m_lowspeed_mmg_params.csv column A,
    notes/01_esso_osaka_3m_model_particulars.csv)
  WMU2022: >-
    K. Wakita, A. Maki, N. Umeda, Y. Miyauchi, T. Shimoji, D. M. Rachman, Y. Akimoto (2022), On
    neural network identification for low-speed ship maneuvering model, J. Mar. Sci. Technol.
    27(1):772-785, doi:10.1007/s00773-021-00867-1 (dataset FRT-DS-ESSO, NAOE-5thLab, CC BY-NC-SA
    4.0: model particulars and the Inukai pond runs)
  NAOEsim: >-
    github NAOE-5thLab/mmg-1p1r-simulator, pyshipsim/obj_ship_actuator/actuator/rudder.py
    (rudder rate limit 20 deg/s, bounds +-35 deg) and obj_ship_mmg/mmg_esso_3m/py/rudderforce.py
    (gamma_R switch, kappa = k_x/epsilon, rudder height sqrt(A_R Lambda))
  Kijima1990: >-
    H. Kijima, T. Katsuno, Y. Nakiri, Y. Furukawa (1990), On the manoeuvring performance of a ship
    with the parameter of loading condition, J. Soc. Nav. Arch. Japan 168 (the label check only)

particulars:
  L_pp: {value: 3.0, unit: m, source: "WMU2022 (FRT-DS-ESSO README); MMP2022 principal_particulars.csv"}
  B: {value: 0.48925, unit: m, source: "MMP2022 principal_particulars.csv (README 0.489)"}
  d: {value: 0.20114, unit: m, source: "MMP2022 principal_particulars.csv (README 0.201), even keel"}
  displacement: {value: 0.24509, unit: m3, source: "WMU2022 mass 244.6 kg / 998 kg/m3 (= MMP2022 m' 0.27078 x 0.5 rho L^2 d; C_B 0.830 gives 0.24503)"}
  x_G: {value: 0.09357, unit: m, source: "MMP2022 x_lcg 0.03119 L (from midship, + forward; README 0.094)"}
  k_zz: {value: 0.25, source: "assumed (typical tanker); MMP2022 give only I'_zz + J'_zz = 0.0286, see J_z and the header"}
  water_density: {value: 998, unit: kg/m3, source: "MMP2022 (fresh water, Inukai pond)"}
  D_P: {value: 0.084, unit: m, source: "WMU2022; MMP2022 principal_particulars.csv"}
  A_R: {value: 0.01063, unit: m2, source: "MMP2022 principal_particulars.csv (README 0.0106)"}
  H_R: {value: 0.12790, unit: m, source: "sqrt(A_R Lambda), Lambda 1.539 (MMP2022 principal_particulars.csv), as NAOEsim rudderforce.py"}
  rudder_rate: {value: 20, unit: deg/s, source: "NAOEsim rudder actuator limit (model scale; the pond log steps within 0.1 s)"}
  rudder_max: {value: 35, unit: deg, source: "NAOEsim rudder actuator bounds; pond turns at 34.9-35.3 deg (WMU2022 data)"}

hull:
  R_0: {value: 0.02139, source: "MMP2022 X'_0F = -0.02139 (R'_0 = -X'_0F); linear stand-in, see the header"}
  X_vv: {value: 0, source: "not in MMP2022 (cross-flow set has no such term): 0"}
  X_vr: {value: -0.0081, source: "MMP2022 X'_vr (source A label)"}
  X_rr: {value: 0, source: "not in MMP2022: 0"}
  X_vvvv: {value: 0, source: "not in MMP2022: 0"}
  Y_v: {value: -0.3728, source: "MMP2022 Y'_v"}
  Y_r: {value: 0.116, source: "MMP2022 Y'_r (source A label, Kijima1990 check)"}
  Y_vvv: {value: 0, source: "not in MMP2022 (nonlinearity is in the cross-flow term): 0"}
  Y_vvr: {value: 0, source: "not in MMP2022: 0"}
  Y_vrr: {value: 0, source: "not in MMP2022: 0"}
  Y_rrr: {value: 0, source: "not in MMP2022: 0"}
  N_v: {value: -0.1458, source: "MMP2022 N'_v (source A label, Kijima1990 check)"}
  N_r: {value: -0.04849, source: "MMP2022 N'_r"}
  N_vvv: {value: 0, source: "not in MMP2022: 0"}
  N_vvr: {value: 0, source: "not in MMP2022: 0"}
  N_vrr: {value: 0, source: "not in MMP2022: 0"}
  N_rrr: {value: 0, source: "not in MMP2022: 0"}

hull_model: cross_flow

low_speed_hull:
  X_0F: {value: -0.02139, source: "MMP2022 xuu_nd / coeff_drag_fore"}
  X_0A: {value: -0.03189, source: "MMP2022 coeff_drag_aft"}
  X_vr: {value: -0.0081, source: "MMP2022 xvr_nd (source A; B 0.4535 rejected, header)"}
  Y_v: {value: -0.3728, source: "MMP2022 yv_nd"}
  Y_r: {value: 0.116, source: "MMP2022 yr_nd (source A label; Kijima1990 0.114)"}
  N_v: {value: -0.1458, source: "MMP2022 nv_nd (source A label; Kijima1990 -0.134)"}
  N_r: {value: -0.04849, source: "MMP2022 nr_nd"}
  C_D: {value: 0.9665, source: "MMP2022 coeff_drag_sway"}
  C_rY: {value: 2.217, source: "MMP2022 cry_cross_flow"}
  C_rN: {value: 0.8097, source: "MMP2022 crn_cross_flow"}

inertia:
  m_x: {value: 0.0467, source: "MMP2022 massx_nd"}
  m_y: {value: 0.2579, source: "MMP2022 massy_nd"}
  J_z: {value: 0.011676, source: "MMP2022 IzzJzz_nd 0.0286 less m' k_zz^2 = 0.27078 x 0.25^2 (header)"}

propeller:
  k_0: {value: 0.3278, source: "MMP2022 kt_coeff0"}
  k_1: {value: -0.3323, source: "MMP2022 kt_coeff1 (both NAOE csv copies; -0.3223 of one F90 copy rejected)"}
  k_2: {value: -0.156, source: "MMP2022 kt_coeff2"}
  x_P: {value: -0.517, source: "MMP2022 xp_prop_nd"}

propeller_pitch:
  P_D: {value: 0.7151, source: "MMP2022 principal_particulars.csv pitchr"}

propeller_lateral:
  A_1: {value: -7.90e-05, source: "MMP2022 ai_coeff_prop0 (Hachii, n < 0)"}
  A_2: {value: 7.99e-03, source: "MMP2022 ai_coeff_prop1 (Hachii, n < 0)"}
  A_3: {value: -4.93e-03, source: "MMP2022 ai_coeff_prop2 (Hachii, n < 0)"}
  A_4: {value: -5.87e-03, source: "MMP2022 ai_coeff_prop3 (Hachii, n < 0)"}
  A_5: {value: -5.58e-04, source: "MMP2022 ai_coeff_prop4 (Hachii, n < 0)"}
  A_6: {value: 5.08e-03, source: "MMP2022 ai_coeff_prop5 (Ueno Seiun-maru, n > 0, u < 0)"}
  A_7: {value: 1.70e-03, source: "MMP2022 ai_coeff_prop6 (Ueno Seiun-maru, n > 0, u < 0)"}
  A_8: {value: 9.16e-04, source: "MMP2022 ai_coeff_prop7 (Ueno Seiun-maru, n > 0, u < 0)"}
  B_1: {value: 3.50e-05, source: "MMP2022 bi_coeff_prop0 (Hachii, n < 0)"}
  B_2: {value: -3.17e-03, source: "MMP2022 bi_coeff_prop1 (Hachii, n < 0)"}
  B_3: {value: 1.96e-03, source: "MMP2022 bi_coeff_prop2 (Hachii, n < 0)"}
  B_4: {value: 2.33e-03, source: "MMP2022 bi_coeff_prop3 (Hachii, n < 0)"}
  B_5: {value: 2.25e-04, source: "MMP2022 bi_coeff_prop4 (Hachii, n < 0)"}
  B_6: {value: -2.16e-03, source: "MMP2022 bi_coeff_prop5 (Ueno Seiun-maru, n > 0, u < 0)"}
  B_7: {value: 6.27e-05, source: "MMP2022 bi_coeff_prop6 (Ueno Seiun-maru, n > 0, u < 0)"}
  B_8: {value: 6.25e-05, source: "MMP2022 bi_coeff_prop7 (Ueno Seiun-maru, n > 0, u < 0)"}
  Y_T: {value: 0, source: "MMP2022 Y_P = 0 in the first quadrant (no ahead walk)"}
  N_T: {value: 0, source: "MMP2022 N_P = 0 in the first quadrant (no ahead walk)"}

rudder:
  f_alpha: {value: 2.4899, source: "Fujii 6.13 Lambda/(2.25 + Lambda), Lambda 1.539 (MMP2022 switch_fn 1)"}
  x_R: {value: -0.5, source: "MMP2022 x_location_rudder -1.5 m / L_pp"}

interaction:
  t_P: {value: 0.22, source: "MMP2022 t_prop"}
  w_P0: {value: 0.614, source: "MMP2022 w_prop_zero"}
  C_1: {value: 1.30, source: "approximate: fitted to MMP2022's wake law (tau 0.871, C_P -0.359) over |beta_P| 0-1 rad, header"}
  C_2_pos: {value: 2.86, source: "approximate: as C_1 (MMP2022's law is symmetric)"}
  C_2_neg: {value: 2.86, source: "approximate: as C_1 (MMP2022's law is symmetric)"}
  t_R: {value: 0.19, source: "MMP2022 t_rudder"}
  a_H: {value: 0.393, source: "MMP2022 ah_rudder"}
  x_H: {value: -0.45, source: "MMP2022 xh_rudder_nd"}
  epsilon: {value: 1.42, source: "MMP2022 epsilon_rudder"}
  kappa: {value: 0.2028, source: "MMP2022 k_x/epsilon = 0.288/1.42 (kx_rudder is kappa epsilon)"}
  l_R: {value: -1.08, source: "MMP2022 lr_rudder_nd"}
  gamma_R_pos: {value: 0.4406, source: "MMP2022 gammaN_rudder (their v + x_R r < 0 side = our beta_R > 0, header)"}
  gamma_R_neg: {value: 0.3506, source: "MMP2022 gammaP_rudder (their v + x_R r >= 0 side = our beta_R < 0, header)"}

service:
  approach_speed: {value: 0.38, unit: m/s, source: "WMU2022 pond turning runs at 10 rps: mean speed at rudder execute (0.345-0.422 m/s), computed from the data"}
  propeller_revolutions: {value: 10, unit: rps, source: "WMU2022 pond turning runs (FRT-DS-ESSO README)"}
  loading_condition: {value: "3 m model at its test draught 0.20114 m, even keel, fresh water", source: "MMP2022 principal_particulars.csv; WMU2022"}

wind:
  L_oa: {value: 3.0, unit: m, source: "MMP2022 (NAOEsim wind.py takes L_pp 3.0 m as the regression's length; no L_oa published, see the header)"}
  A_F: {value: 0.13544, unit: m2, source: "MMP2022 principal_particulars.csv A_T (WMU2022 README 0.135)"}
  A_L: {value: 0.52038, unit: m2, source: "MMP2022 principal_particulars.csv A_L (WMU2022 README 0.520)"}
  x_mid: {value: 0, unit: m, source: "middle of L_oa = midship, as L_oa = L_pp (header)"}
  A_OD: {value: 0.1423, unit: m2, source: "MMP2022 principal_particulars.csv A_OD"}
  H_BR: {value: 0.294, unit: m, source: "MMP2022 principal_particulars.csv H_BR"}
  H_C: {value: 0.10359, unit: m, source: "MMP2022 principal_particulars.csv H_C"}
  C: {value: 1.51299, unit: m, source: "L_oa / 2 - LCW, LCW -0.01299 m (MMP2022 principal_particulars.csv, + forward)"}
  C_BR: {value: -0.06209, unit: m, source: "MMP2022 principal_particulars.csv LCBR (+ forward of midship)"}
  method: fujiwara
