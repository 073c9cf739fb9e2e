#ifndef ljcz_laws_lennard_jones_potential_h
#define ljcz_laws_lennard_jones_potential_h

#include <cmath>

/**
 * The dimensionless Lennard-Jones functions behind the LJ cohesive law
 * (eps0 = r0 = 1), as in doc/lj-cohesive-law.md.
 * Written so that no branch loses digits to cancellation near the rest
 * state: the shear functions are factored through rho^6 - r_e^6 = y^2 P(rho).
 */
namespace ljcz::LennardJonesPotential
{
/// Zero force distance 2^(1/6), the bottom of the well.
inline const double r_e = std::pow(2., 1. / 6.);
/// Distance of the largest attraction (26/7)^(1/6).
inline const double r_s = std::pow(26. / 7., 1. / 6.);
/// Cut-off distance: the bond breaks.
inline constexpr double r_d = 5.;

/// Rest window [a, b] of adjacent-layer pair distances, c = -1/8 in x^2 - x = c.
inline const double a = std::pow((1. + std::sqrt(0.5)) / 2., -1. / 6.);
inline const double b = std::pow((1. - std::sqrt(0.5)) / 2., -1. / 6.);
inline const double D = b - a;

/// Pair potential w(r) = 4 (r^-12 - r^-6).
inline double
w(const double r)
{
  const double i6 = std::pow(r, -6);
  return 4. * i6 * (i6 - 1.);
}

/// Pair force f = -dw/dr = 24 (2 r^-13 - r^-7), positive = repulsive.
inline double
f(const double r)
{
  const double i = 1. / r, i2 = i * i, i6 = i2 * i2 * i2;
  return 24. * i * i6 * (2. * i6 - 1.);
}

/// df/dr = 24 (-26 r^-14 + 7 r^-8).
inline double
df(const double r)
{
  const double i2 = 1. / (r * r), i6 = i2 * i2 * i2;
  return 24. * i2 * i6 * (7. - 26. * i6);
}

/// Antiderivative of w: Omega(r) = 4 (r^-5 / 5 - r^-11 / 11).
inline double
Omega(const double r)
{
  const double i = 1. / r, i2 = i * i, i5 = i2 * i2 * i;
  return 4. * i5 * (0.2 - i2 * i2 * i2 / 11.);
}

/// Values of one shifted window end r = a + x or b + x needed by the normal law.
struct WindowEnd
{
  double w, f, Omega;
};

inline WindowEnd
window_end(const double r)
{
  const double i = 1. / r, i2 = i * i, i6 = i2 * i2 * i2;
  return {4. * i6 * (i6 - 1.), 24. * i * i6 * (2. * i6 - 1.), 4. * i6 * r * (0.2 - i6 / 11.)};
}

/// Mean attraction of the window shifted by x: g(x) = [w(b + x) - w(a + x)] / D.
inline double
g(const double x)
{
  return (w(b + x) - w(a + x)) / D;
}

/// g'(x) = [f(a + x) - f(b + x)] / D.
inline double
dg(const double x)
{
  return (f(a + x) - f(b + x)) / D;
}

/// W(x) with W' = g exactly.
inline double
W(const double x)
{
  return (Omega(b + x) - Omega(a + x)) / D;
}

/// Shear: values at y = |ds| / l with rho = sqrt(r_e^2 + y^2).
struct ShearValues
{
  /// h(y) = -f(rho) y / rho, the tangential force of one pair.
  double h;
  /// h'(y).
  double dh;
  /// h(y) / y, finite (-> 0) at y = 0.
  double h_over_y;
  /// w(rho) - w(r_e) = w(rho) + 1.
  double potential;
};

inline ShearValues
shear(const double y)
{
  // rho^6 - r_e^6 = y^2 P(rho) with P = rho^4 + r_e^2 rho^2 + r_e^4, so
  // f(rho) = -24 y^2 P rho^-13 and w(rho) + 1 = (y^2 P rho^-6)^2.
  const double re2 = r_e * r_e;
  const double y2 = y * y, rho2 = re2 + y2, i2 = 1. / rho2;
  const double P  = rho2 * rho2 + re2 * rho2 + re2 * re2;
  const double i6 = i2 * i2 * i2, i14 = i6 * i6 * i2;
  const double h_over_y = 24. * y2 * P * i14;
  const double bracket  = 3. * P + y2 * (4. * rho2 + 2. * re2 - 14. * P * i2);
  const double e        = y2 * P * i6;
  return {h_over_y * y, 24. * y2 * i14 * bracket, h_over_y, e * e};
}
} // namespace ljcz::LennardJonesPotential

#endif
