/*
 * The test law of tests/law_conformance.cc: a law outside the library, registered there, so
 * that the conformance checks are seen to apply to any law that registers itself.
 */
#ifndef ljcz_tests_exponential_test_law_h
#define ljcz_tests_exponential_test_law_h

#include <ljcz/laws/cohesive_law.h>
#include <ljcz/laws/contact_layer.h>

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace ljcz::CohesiveLaws
{
namespace
{
/**
 * The test law: T = strength x e^(1 - x), x = jump / delta, for the opening and for the
 * slip magnitude alike (peak at x = 1, slope e strength / delta at rest); past a component's
 * peak unloading follows the secant to the origin. It breaks where (dn / dn_c)^2 +
 * (s / s_c)^2 reaches 1, dn_c = 20 delta_n, s_c = 20 delta_s; delta follows from the
 * fracture energy, the area to the cut-off: G = e strength delta (1 - 21 e^-20). Internal
 * variables: the largest opening and slip. In compression the layer's contact.
 */
template <int dim> class ExponentialLaw : public BondLaw<dim>
{
public:
  static void
  declare_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    prm.declare_entry("Tensile strength", "2e6", Double(0.), "Peak normal traction [Pa].");
    prm.declare_entry("Mode I fracture energy", "80", Double(0.), "Area to the cut-off [J/m^2].");
    prm.declare_entry("Shear strength", "3e6", Double(0.), "Peak shear traction [Pa].");
    prm.declare_entry("Mode II fracture energy", "300", Double(0.), "Area to the cut-off [J/m^2].");
  }

  void
  parse_parameters(dealii::ParameterHandler &prm, const std::string &, const ContactParameters &)
  {
    normal =
        Curve::from(prm.get_double("Tensile strength"), prm.get_double("Mode I fracture energy"));
    shear =
        Curve::from(prm.get_double("Shear strength"), prm.get_double("Mode II fracture energy"));
    this->inputs      = {normal.strength, normal.energy, shear.strength, shear.energy, 0.};
    this->law_figures = {normal.strength,
                         std::exp(1.) * normal.strength / normal.delta,
                         normal.delta,
                         cut * normal.delta,
                         shear.strength,
                         shear.delta,
                         cut * shear.delta,
                         0.};
  }

  BondOutcome
  intact_response(const Tensor<1, dim>    &jump,
                  const InternalVariables &old,
                  InternalVariables       &trial,
                  Response<dim>           &response) const
  {
    const double   dn   = jump[0];
    Tensor<1, dim> slip = jump;
    slip[0]             = 0.;
    const double s      = slip.norm();
    const double xn = std::max(dn, 0.) / (cut * normal.delta), xs = s / (cut * shear.delta);
    if (xn * xn + xs * xs >= 1.)
      {
        // Release what is stored at the break point, clamped to the pure-mode cut-offs.
        const double dn_break = std::min(std::max(dn, 0.), cut * normal.delta);
        const double s_break  = std::min(s, cut * shear.delta);
        const double stored =
            normal.branch(dn_break, old[0]).energy + shear.branch(s_break, old[1]).energy;
        trial[0] = std::max(old[0], dn_break);
        trial[1] = std::max(old[1], s_break);
        return {normal.dissipation(trial[0]) + shear.dissipation(trial[1]) + stored, true};
      }
    if (dn >= 0.)
      {
        const Branch opening   = normal.branch(dn, old[0]);
        response.traction[0]   = opening.traction;
        response.tangent[0][0] = opening.stiffness;
        response.stored_energy = opening.energy;
        trial[0]               = std::max(old[0], dn);
      }
    const Branch sliding = shear.branch(s, old[1]);
    const double secant  = shear.secant(s, old[1]);
    trial[1]             = std::max(old[1], s);
    response.stored_energy += sliding.energy;
    for (unsigned int i = 1; i < dim; ++i)
      {
        response.traction[i] = secant * slip[i];
        response.tangent[i][i] += secant;
        for (unsigned int j = 1; j < dim && s > 0.; ++j)
          response.tangent[i][j] += (sliding.stiffness - secant) * slip[i] * slip[j] / (s * s);
      }
    response.damage = std::clamp(
        std::max(trial[0] / normal.delta - 1., trial[1] / shear.delta - 1.) / (cut - 1.), 0., 1.);
    return {normal.dissipation(trial[0]) + shear.dissipation(trial[1]), false};
  }

  std::vector<std::pair<std::string, double>>
  constants() const
  {
    return {{"delta_n", normal.delta}, {"delta_s", shear.delta}};
  }

private:
  static constexpr double cut = 20.;

  struct Curve
  {
    double strength, energy, delta;

    static Curve
    from(const double strength, const double energy)
    {
      return {strength,
              energy,
              energy / (std::exp(1.) * strength * (1. - (1. + cut) * std::exp(-cut)))};
    }
    Branch
    virgin(const double d) const
    {
      const double x = d / delta, decay = std::exp(1. - x);
      return {strength * x * decay,
              strength * decay * (1. - x) / delta,
              strength * delta * std::exp(1.) * (1. - (1. + x) * std::exp(-x))};
    }
    /// Past the peak (kappa > delta) unloading follows the secant.
    Branch
    branch(const double d, const double kappa) const
    {
      if (d >= kappa || kappa <= delta)
        {
          // Past the peak only the secant triangle is recoverable.
          Branch on_curve = virgin(d);
          if (d > delta)
            on_curve.energy = 0.5 * d * on_curve.traction;
          return on_curve;
        }
      const double k = virgin(kappa).traction / kappa;
      return {k * d, k, 0.5 * k * d * d};
    }
    double
    secant(const double d, const double kappa) const
    {
      return d >= kappa || kappa <= delta ? strength * std::exp(1. - d / delta) / delta
                                          : virgin(kappa).traction / kappa;
    }
    double
    dissipation(const double kappa) const
    {
      if (kappa <= delta)
        return 0.;
      const Branch peak = virgin(kappa);
      return peak.energy - 0.5 * kappa * peak.traction;
    }
  };
  Curve normal{}, shear{};
};
} // namespace
} // namespace ljcz::CohesiveLaws

#endif
