/**
 * Calibrated constants of the Lennard-Jones law (lj-cohesive-law.md sections 2-4, 7):
 *  - against the spec's printed figures, for parameter sets spanning sigma_t 1e5..1e8 Pa
 *    and G_I 1..1e4 J/m^2 (different G_II);
 *  - against an independent re-derivation in this file (own root finding, own quadrature);
 *  - the 'paper' calibration, the 'Shear strength' input route and the compression cap.
 */

#include <ljcz/laws/lennard_jones.h>

#include <deal.II/base/parameter_handler.h>

#include "numerics.h"
#include "test_tools.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace ljcz;
using namespace ljcz::CohesiveLaws;
using ljcz::test::bisect;
using ljcz::test::integrate;

namespace
{
// The spec prints its figures with 7 significant digits: rounding is at most half a unit of
// the 7th digit, i.e. <= 5e-7 relative (leading digit 1), so 1e-6 holds for every figure.
constexpr double printed = 1e-6;
// Own re-derivation: bisection to the last bit and quadrature to round-off on O(1)
// integrals give ~1e-14; the law's figures are as accurate, 1e-9 leaves 4 decades of margin.
constexpr double derived = 1e-9;

// ---- independent dimensionless LJ functions (eps0 = r0 = 1) ----
double
w(const double r)
{
  return 4. * (std::pow(r, -12) - std::pow(r, -6));
}
double
f(const double r) // -dw/dr
{
  return 24. * (2. * std::pow(r, -13) - std::pow(r, -7));
}
double
df(const double r)
{
  return 24. * (-26. * std::pow(r, -14) + 7. * std::pow(r, -8));
}

struct Reference
{
  double r_e, r_d = 5., a, b, D;
  double x_star, g_star, x_cut, normal_area;
  double y_peak, h_max, y_cut, shear_area;
  // per unit sigma_t, G_I / sigma_t, sigma_t G_II / G_I, sigma_t^2 / G_I:
  double K, l, K_s, k0;

  double
  g(const double x) const
  {
    return (w(b + x) - w(a + x)) / D;
  }
  double
  dg(const double x) const
  {
    return (f(a + x) - f(b + x)) / D;
  }
  double
  h(const double y) const
  {
    const double rho = std::sqrt(r_e * r_e + y * y);
    return -f(rho) * y / rho;
  }
  double
  dh(const double y) const
  {
    const double rho = std::sqrt(r_e * r_e + y * y);
    return -(df(rho) * y * y / (rho * rho) + f(rho) * r_e * r_e / (rho * rho * rho));
  }
  /// First x < 0 (going into compression) where g'(x) = factor g'(0).
  double
  cap(const double factor) const
  {
    const double target = factor * dg(0.);
    double       x      = 0.;
    while (dg(x - 1e-3) < target)
      x -= 1e-3;
    return bisect([&](const double t) { return dg(t) - target; }, x - 1e-3, x);
  }

  Reference()
  {
    r_e = std::pow(2., 1. / 6.);
    // Rest window: w(a) = w(b) = -1/2 (c = -1/8), one root on each side of the well bottom.
    a = bisect([](const double r) { return w(r) + 0.5; }, 1., r_e);
    b = bisect([](const double r) { return w(r) + 0.5; }, r_e, 2.);
    D = b - a;
    // Peak of g: f(a + x) = f(b + x).
    x_star      = bisect([&](const double x) { return f(a + x) - f(b + x); }, 0.05, 0.3);
    g_star      = g(x_star);
    x_cut       = r_d - r_e;
    normal_area = integrate([&](const double x) { return g(x); }, 0., x_cut, 1e-15).value;
    y_peak      = bisect([&](const double y) { return dh(y); }, 0.3, 1.5);
    h_max       = h(y_peak);
    y_cut       = std::sqrt(r_d * r_d - r_e * r_e);
    shear_area  = integrate([&](const double y) { return h(y); }, 0., y_cut, 1e-15).value;

    K   = 1. / g_star;
    l   = g_star / normal_area;  // area K l normal_area = G_I
    K_s = 1. / (l * shear_area); // area K_s l shear_area = G_II
    k0  = K * dg(0.) / l;
  }
};

struct Set
{
  double sigma_t, G_I, G_II;
};

void
check_set(const Reference &ref, const Set &set)
{
  std::printf("sigma_t = %g Pa, G_I = %g J/m^2, G_II = %g J/m^2\n", set.sigma_t, set.G_I, set.G_II);
  const double sigma = set.sigma_t, length = set.G_I / set.sigma_t,
               shear = set.sigma_t * set.G_II / set.G_I;
  LennardJones<2> law;
  law.initialize(sigma, set.G_I, set.G_II, 0., 30., 1., Calibration::exact);
  const LennardJonesEnvelope &e = law.curves();

  // Spec section 3 and 4 figures.
  CHECK_REL(e.K, 0.5295516 * sigma, printed);
  CHECK_REL(e.l, 2.3785428 * length, printed);
  CHECK_REL(e.K_s, 0.4205331 * shear, printed);
  CHECK_REL(e.peak_opening / e.l, 0.1215358, printed);
  CHECK_REL(law.tensile_strength() / e.K, 1.8883901, printed);
  CHECK_REL(law.initial_normal_stiffness(), 10.10357 * sigma / length, printed);
  CHECK_REL(law.peak_opening(), 0.2890780 * length, printed);
  CHECK_REL(law.cutoff_opening(), 9.222890 * length, printed);
  CHECK_REL(e.cutoff_slip, 11.58916 * length, printed);
  CHECK_REL(law.shear_strength(), 0.4753088 * shear, printed);
  CHECK_REL(e.peak_slip, 1.576211 * length, printed);
  // The exact calibration reproduces its inputs; only round-off separates them.
  CHECK_REL(law.tensile_strength(), sigma, 1e-12);           // K g* = sigma_t to a few ulp
  CHECK_REL(law.mode_I_fracture_energy(), set.G_I, 1e-15);   // stored input
  CHECK_REL(law.mode_II_fracture_energy(), set.G_II, 1e-15); // stored input

  // Independent re-derivation.
  CHECK_REL(e.K, ref.K * sigma, derived);
  CHECK_REL(e.l, ref.l * length, derived);
  CHECK_REL(e.K_s, ref.K_s * shear, derived);
  CHECK_REL(e.k0, ref.k0 * sigma / length, derived);
  CHECK_REL(e.peak_opening, ref.x_star * ref.l * length, derived);
  CHECK_REL(e.cutoff_opening, ref.x_cut * ref.l * length, derived);
  CHECK_REL(e.cutoff_slip, ref.y_cut * ref.l * length, derived);
  CHECK_REL(e.peak_slip, ref.y_peak * ref.l * length, derived);
  CHECK_REL(e.tau_max, ref.K_s * ref.h_max * shear, derived);

  // constants() (summary.json) reports the same figures under the documented names.
  const auto constants = law.constants();
  const auto lookup    = [&](const std::string &name) {
    for (const auto &[key, value] : constants)
      if (key == name)
        return value;
    CHECK_MSG(false, "constants() lacks " + name);
    return std::nan("");
  };
  CHECK_REL(lookup("K"), e.K, 0.); // same number
  CHECK_REL(lookup("l"), e.l, 0.);
  CHECK_REL(lookup("K_s"), e.K_s, 0.);
  CHECK_REL(lookup("peak_opening"), e.peak_opening, 0.);
  CHECK_REL(lookup("k0"), e.k0, 0.);
  CHECK_REL(lookup("cutoff_opening"), e.cutoff_opening, 0.);
  CHECK_REL(lookup("tau_max"), e.tau_max, 0.);
  CHECK_REL(lookup("shear_peak_slip"), e.peak_slip, 0.);
  CHECK_REL(lookup("cutoff_slip"), e.cutoff_slip, 0.);
}

std::unique_ptr<CohesiveLaw<2>>
law_from_prm(const std::string &lennard_jones_entries)
{
  dealii::ParameterHandler prm;
  CohesiveLaws::declare_parameters(prm);
  prm.parse_input_from_string("subsection Cohesive law\n"
                              "  set Model = lennard-jones\n"
                              "  subsection Lennard-Jones\n" +
                              lennard_jones_entries +
                              "  end\n"
                              "end\n");
  return create_cohesive_law<2>(prm);
}

void
body()
{
  const Reference ref;
  std::printf("own derivation: a = %.10f b = %.10f x* = %.10f g* = %.10f l = %.10f K_s = %.10f\n",
              ref.a,
              ref.b,
              ref.x_star,
              ref.g_star,
              ref.l,
              ref.K_s);

  // Spec section 2 figures for the window and the shape, against the own derivation.
  CHECK_REL(ref.a, 1.0267425, printed);
  CHECK_REL(ref.b, 1.3773790, printed);
  CHECK_REL(ref.shear_area, 1. + w(5.), derived); // area under h is w(r_d) - w(r_e) analytically
  const LennardJonesShape &shape = LennardJonesShape::get();
  CHECK_REL(shape.x_star, 0.1215358, printed);
  CHECK_REL(shape.g_star, 1.8883901, printed);
  CHECK_REL(shape.x_star, ref.x_star, derived);
  CHECK_REL(shape.g_star, ref.g_star, derived);
  CHECK_REL(shape.x_cut, 3.8775380, printed);
  CHECK_REL(shape.y_cut, 4.8723792, printed);
  CHECK_REL(shape.y_peak, ref.y_peak, derived);
  CHECK_REL(shape.h_max, ref.h_max, derived);

  for (const Set &set :
       {Set{1e5, 1., 3.}, Set{1e6, 100., 1000.}, Set{3e7, 50., 20.}, Set{1e8, 1e4, 5e3}})
    check_set(ref, set);

  // 'paper' calibration: peak 1.0132036 sigma_t, normal area 0.9996888 G_I (section 3).
  for (const Set &set : {Set{1e6, 100., 1000.}, Set{4e7, 7., 70.}})
    {
      LennardJones<2> law;
      law.initialize(set.sigma_t, set.G_I, set.G_II, 0., 30., 1., Calibration::paper);
      CHECK_REL(law.tensile_strength() / set.sigma_t, 1.0132036, printed);
      const double area =
          integrate(
              [&](const double dn) {
                return test::evaluate_fresh<2>(law, test::make_jump<2>(dn, 0.)).traction[0];
              },
              0.,
              law.cutoff_opening(),
              1e-13 * set.G_I)
              .value;
      CHECK_REL(area / set.G_I, 0.9996888, printed); // quadrature error <= 1e-13 G_I
    }

  // 'Shear strength' input route (section 4): tau_max given instead of G_II.
  for (const double tau : {2e5, 7.5e5, 3e6})
    {
      const auto law = law_from_prm("    set Tensile strength = 2e6\n"
                                    "    set Mode I fracture energy = 40\n"
                                    "    set Shear strength = " +
                                    std::to_string(tau) + "\n");
      CHECK_REL(law->shear_strength(), tau, derived); // linear in G_II: round-off only
      CHECK_REL(law->mode_II_fracture_energy(), tau * 40. / (0.4753088 * 2e6), printed);
      const auto paper = law_from_prm("    set Tensile strength = 2e6\n"
                                      "    set Mode I fracture energy = 40\n"
                                      "    set Calibration = paper\n"
                                      "    set Shear strength = " +
                                      std::to_string(tau) + "\n");
      CHECK_REL(paper->shear_strength(), tau, derived); // the paper chain is linear in G_II as well
    }

  // Compression cap (section 7): factor 30 reaches the cap at about -41.5 sigma_t, C1 there.
  for (const double factor : {30., 2., 10., 100., 1000.})
    {
      const double    sigma = 1e6, G_I = 100.;
      LennardJones<2> law;
      law.initialize(sigma, G_I, 1000., 0., factor, 1., Calibration::exact);
      const LennardJonesEnvelope &e     = law.curves();
      const double                k_cap = factor * e.k0;
      const double                x_cap = ref.cap(factor);
      std::printf("factor %g: cap at dn = %.6g m, T = %.7g sigma_t (own: x = %.10f)\n",
                  factor,
                  e.dn_cap,
                  e.at_cap.traction / sigma,
                  x_cap);
      CHECK_REL(e.dn_cap, x_cap * e.l, derived);
      CHECK_REL(e.at_cap.traction, e.K * ref.g(x_cap), derived);
      if (factor == 30.)
        CHECK_ABS(
            e.at_cap.traction / sigma, -41.5, 0.05); // "about -41.5": half a unit of the 3rd digit
      // Either side of the cap, 1e-12 relative away: the linear branch has slope k_cap exactly;
      // the LJ branch's slope moves by |g''/g'| |x_cap| 1e-12 ~ 1e-11 relative.
      const auto at = [&](const double dn) {
        return test::evaluate_fresh<2>(law, test::make_jump<2>(dn, 0.));
      };
      const auto beyond = at(e.dn_cap * (1. + 1e-12)), inside = at(e.dn_cap * (1. - 1e-12));
      CHECK_REL(beyond.tangent[0][0], k_cap, derived);
      CHECK_REL(inside.tangent[0][0], k_cap, derived);
      // C1: traction and energy continuous through the cap (they move by k_cap 1e-12 |dn_cap|).
      CHECK_REL(beyond.traction[0], e.at_cap.traction, derived);
      CHECK_REL(inside.traction[0], e.at_cap.traction, derived);
      CHECK_REL(beyond.stored_energy, inside.stored_energy, derived);
      // Further out the branch is linear with slope k_cap.
      const auto far = at(3. * e.dn_cap);
      CHECK_REL(far.traction[0], e.at_cap.traction + 2. * e.dn_cap * k_cap, derived);
      CHECK_REL(far.tangent[0][0], k_cap, derived);
    }
}
} // namespace

LJCZ_TEST_MAIN(body)
