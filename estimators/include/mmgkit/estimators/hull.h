// Hull derivatives and added masses of the MMG model from principal particulars. All results
// are MMG-standard primes (see simulate/ship.h): forces over 0.5 rho L d U^2, v' = v/U, r' = rL/U,
// masses over 0.5 rho L^2 d, yaw inertia over 0.5 rho L^4 d.
#pragma once

namespace mmgkit {

// Non-dimensional hull form, the variables of the regressions.
struct HullShape {
  double L = 0, B = 0, d = 0;  // L_pp, breadth, mean draught [m]
  double C_B = 0;
  double trim = 0;  // d_aft - d_fore [m], + by the stern
  double x_G = 0;   // [m] from midship, + forward
};

// The hull forms each set was regressed on, as its authors state them: Kijima et al. (1990)
// full hull forms (tankers and bulk carriers, with the loading condition as parameter), Yoshimura
// & Masumoto (2012) medium high-speed merchant ships and fishing vessels. mmgkit's "auto" choice
// takes Kijima's for every hull, the nearer to the published sets on fine hulls too
// (docs/estimators_across_ships.md); Yoshimura & Masumoto's forced onto C_B >= 0.70 is warned
// of. The papers' tables of their samples (L/B, B/d limits) were not available to this project:
// no such limits are checked (docs/estimator_validity.md).
inline constexpr double kFullHullBlock = 0.70;

// Linear derivatives Y'_v, Y'_r, N'_v, N'_r.
struct LinearDerivatives {
  double Y_v = 0, Y_r = 0, N_v = 0, N_r = 0;
};

// Kijima, Katsuno, Nakiri & Furukawa (1990), "On the manoeuvring performance of a ship with the
// parameter of loading condition", J. SNAJ 168, at even keel, with the trim corrections of Inoue,
// Hirano & Kijima (1981), ISP 28(321), tau' = trim / d:
//   Y'_v = -(pi/2 k + 1.4 C_B B/L)(1 + 0.67 tau'),        k = 2d/L
//   Y'_r = m'_x + 0.5 C_B B/L (1 + 0.8 tau')    (Inoue's factor on Y'_r - m'_x; see hull.cc)
//   N'_v = -k (1 - 0.27 tau'/l_v),  l_v = k/(pi/2 k + 1.4 C_B B/L)
//   N'_r = (-0.54 k + k^2)(1 + 0.3 tau')
LinearDerivatives KijimaLinear(const HullShape& h, double m_x_prime);

// The MMG polynomial's non-linear terms.
struct NonlinearDerivatives {
  double X_vv = 0, X_vr = 0, X_rr = 0, X_vvvv = 0;
  double Y_vvv = 0, Y_vvr = 0, Y_vrr = 0, Y_rrr = 0;
  double N_vvv = 0, N_vvr = 0, N_vrr = 0, N_rrr = 0;
};

// Kijima et al. (1990) for Y and N: the cross terms directly (Y'_bbr = Y'_vvr, Y'_brr = -Y'_vrr,
// N'_bbr = N'_vvr, N'_brr = -N'_vrr), and the second-order terms |b|b, r|r| converted to the
// MMG cubic terms by least squares over |v'| <= 0.5 and |r'| <= 1.0 (see hull.cc). The surge
// terms by Yoshimura & Masumoto (2012), which Kijima does not give.
NonlinearDerivatives KijimaNonlinear(const HullShape& h, double m_y_prime);

// Yoshimura & Masumoto (2012), "Hydrodynamic database and manoeuvring prediction method with
// medium high-speed merchant ships and fishing vessels", MARSIM 2012: all terms in MMG form.
NonlinearDerivatives YoshimuraMasumotoNonlinear(const HullShape& h, double m_y_prime);
LinearDerivatives YoshimuraMasumotoLinear(const HullShape& h, double m_x_prime);

// Added masses and added yaw inertia (MMG primes).
struct AddedMasses {
  double m_x = 0, m_y = 0, J_z = 0;
};
// Zhou's fits of Motora's charts (Zhou 1983; see hull.cc for the expressions).
AddedMasses ZhouAddedMasses(const HullShape& h);
// Clarke, Gedling & Hine (1983) for m_y and J_z (strip-theory based), with Zhou's m_x.
AddedMasses ClarkeAddedMasses(const HullShape& h);

}  // namespace mmgkit
