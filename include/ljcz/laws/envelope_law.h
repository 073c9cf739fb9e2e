#ifndef ljcz_laws_envelope_law_h
#define ljcz_laws_envelope_law_h

#include <ljcz/laws/contact_layer.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace ljcz::CohesiveLaws
{
/**
 * Relative margin of the breakage criteria (the squared distance measure against its
 * cut-off): a point breaks when it reaches the cut-off to within the round-off of the
 * solved openings (1e-13 to 1e-11 of them). A state that meets the cut-off exactly, as a
 * uniform bar does at the end of its softening branch, would otherwise break at points
 * chosen by round-off, differently for each linear solver; the traction given up is at
 * most this fraction of the strength.
 */
inline constexpr double break_margin = 1e-9;

/// How the intact shear strength of an envelope law answers a tensile normal traction.
enum class ShearInTension
{
  /// The shear curve ignores the opening (the paper's law).
  independent,
  /// The shear curve is scaled by g = 1 - mu T_n(kappa_n) / tau_peak (doc/cohesive-laws.md).
  mohr_coulomb
};

/// The internal variables of the envelope laws, as indices into InternalVariables.
namespace EnvelopeState
{
enum Index : unsigned int
{
  /// kappa_n: the largest opening reached.
  largest_opening,
  /// kappa_s: the largest slip magnitude reached.
  largest_slip,
  /// With the Mohr-Coulomb option: the energy dissipated by the scaled shear curve so far.
  shear_dissipated
};
} // namespace EnvelopeState

/**
 * The irreversibility and breakage rules shared by every bond law whose virgin potential
 * separates into a normal and a shear curve (doc/lj-cohesive-law.md sections 5, 6 and 9); the
 * contact layer adds contact and friction. A law only supplies its virgin curves through
 * an `Envelope` class with
 *   Branch tension(dn)      dn >= 0
 *   Branch shear(s)         s = |slip| >= 0
 *   Branch shear(s, secant) the same, and secant = shear traction / s, finite at s = 0
 *   bool   breaks(dn_plus, s)
 * and the members peak_opening, peak_slip, cutoff_opening, cutoff_slip, secant_opening,
 * secant_slip.
 *
 * Rules: before a component's peak the curve is reversible; after it, unloading and
 * reloading follow the secant to the origin. Dissipation is the energy that unloading can
 * no longer recover, Psi(kappa) - kappa T(kappa)/2 past the peak (so it starts with a
 * finite step at the peak, where the two unloading rules meet). At breakage the stored
 * cohesive energy is released as well, with the jump clamped to the pure-mode cut-offs, so
 * that pure Mode I dissipates exactly the area under T_n to the cut-off.
 *
 * With `Shear strength in tension = mohr-coulomb` the shear potential is scaled by
 * g(kappa_n) = max(0, 1 - mu T_n(min(kappa_n, peak_opening)) / tau_peak), so that a point
 * loaded in tension T_n up to its peak has the shear strength tau_peak - mu T_n, and keeps the
 * lowest strength its opening history gave it; the energy released when g drops at a given
 * slip, and the scaled shear dissipation, are summed in the internal variable
 * shear_dissipated (doc/cohesive-laws.md, "Shear strength in tension").
 */
template <int dim, class Envelope> class EnvelopeLaw : public BondLaw<dim>
{
public:
  /// The bond law's response (contact_layer.h); `choice` picks the side at the kinks of
  /// secant unloading and of the strength factor's history (Kink::opening, Kink::slip).
  template <class Choice>
  BondOutcome
  intact_response(const Tensor<1, dim>    &jump,
                  const InternalVariables &old,
                  InternalVariables       &trial,
                  Response<dim>           &response,
                  Choice                  &choice) const;

  /// Declare `Shear strength in tension` (inside the law's subsection).
  static void
  declare_shear_in_tension(dealii::ParameterHandler &prm);

  /// Read `Shear strength in tension` (inside the law's subsection).
  static ShearInTension
  parse_shear_in_tension(dealii::ParameterHandler &prm);

  /// The strength factor g and its derivative at the largest opening kappa.
  std::pair<double, double>
  shear_strength_factor(double kappa) const;

protected:
  /// Couple the shear strength to tension; after the envelope is set.
  void
  set_shear_in_tension(ShearInTension mode, double friction_angle);

  Envelope envelope;

private:
  /// An intact point opening by dn >= 0 with committed maximum kappa, on the curve if it
  /// `loads` (dn >= kappa, or held there) or kappa is before secant unloading.
  Branch
  opening_branch(double dn, double kappa, bool loads) const;

  /// An intact point slipping by s >= 0 with committed maximum kappa, on the curve if it
  /// `loads` (s >= kappa, or held there); also returns traction / s.
  Branch
  slip_branch(double s, double kappa, bool loads, double &secant) const;

  /// The point breaks at opening dn and slip s: its internal variables, and it returns the
  /// dissipation (the caller reports the break). Out of line (the contact layer's evaluate()
  /// is flattened): the rare branch would otherwise be compiled into the hot path of every
  /// evaluation.
  [[gnu::noinline]] double
  breakage(double dn, double s, const InternalVariables &old, InternalVariables &trial) const;

  /// The energy unloading can no longer recover after loading each curve to kappa.
  double
  normal_dissipation(double kappa) const;
  double
  shear_dissipation(double kappa) const;
  /// What slipping from kappa_s to kappa >= kappa_s adds to it (unscaled): zero, without
  /// evaluating the curve, while kappa is below the start of secant unloading.
  double
  shear_dissipation_increase(double kappa_s, double kappa) const;

  /// The Mohr-Coulomb option with a friction angle > 0 (otherwise g = 1, bit for bit the
  /// independent law).
  bool coupled = false;
  /// mu / tau_peak, 1/Pa.
  double mu_over_tau = 0.;
  /// dg/dkappa at a virgin opening (every closed point's): set once, as it costs an
  /// evaluation of the tension curve.
  double virgin_slope = 0.;
};

template <int dim, class Envelope>
void
EnvelopeLaw<dim, Envelope>::declare_shear_in_tension(dealii::ParameterHandler &prm)
{
  prm.declare_entry(
      "Shear strength in tension",
      "mohr-coulomb",
      dealii::Patterns::Selection("independent|mohr-coulomb"),
      "How the intact shear strength answers tension: 'mohr-coulomb' (the Mohr-Coulomb line "
      "continued into tension up to the tensile strength, as rock joints are described: peak "
      "shear traction tau_max - tan(Friction angle) T_n for 0 < T_n <= sigma_t, unchanged in "
      "compression) or 'independent' (the paper's law: the shear curve ignores the opening). "
      "With Friction angle = 0 the two are the same law.");
}

template <int dim, class Envelope>
ShearInTension
EnvelopeLaw<dim, Envelope>::parse_shear_in_tension(dealii::ParameterHandler &prm)
{
  return prm.get("Shear strength in tension") == "mohr-coulomb" ? ShearInTension::mohr_coulomb
                                                                : ShearInTension::independent;
}

template <int dim, class Envelope>
void
EnvelopeLaw<dim, Envelope>::set_shear_in_tension(const ShearInTension mode,
                                                 const double         friction_angle)
{
  const double mu = std::tan(friction_angle * M_PI / 180.);
  coupled         = mode == ShearInTension::mohr_coulomb && mu > 0.;
  mu_over_tau     = coupled ? mu / envelope.shear(envelope.peak_slip).traction : 0.;
  virgin_slope    = coupled ? -mu_over_tau * envelope.tension(0.).stiffness : 0.;
}

template <int dim, class Envelope>
inline std::pair<double, double>
EnvelopeLaw<dim, Envelope>::shear_strength_factor(const double kappa) const
{
  if (!coupled)
    return {1., 0.};
  // A virgin opening: g = 1 exactly, and the slope of the side the opening goes to.
  if (kappa <= 0.)
    return {1., virgin_slope};
  // The normal traction of the virgin curve, held at its peak beyond it: the strength never
  // recovers while the opening softens.
  const bool   rising = kappa < envelope.peak_opening;
  const Branch normal = envelope.tension(rising ? kappa : envelope.peak_opening);
  const double g      = 1. - mu_over_tau * normal.traction;
  if (g <= 0.)
    return {0., 0.};
  return {g, rising ? -mu_over_tau * normal.stiffness : 0.};
}

template <int dim, class Envelope>
inline Branch
EnvelopeLaw<dim, Envelope>::opening_branch(const double dn,
                                           const double kappa,
                                           const bool   loads) const
{
  if (loads || kappa <= envelope.secant_opening)
    {
      Branch on_curve = envelope.tension(dn);
      if (dn > envelope.secant_opening)
        on_curve.energy = 0.5 * dn * on_curve.traction;
      return on_curve;
    }
  const double secant = envelope.tension(kappa).traction / kappa;
  return {secant * dn, secant, 0.5 * secant * dn * dn};
}

template <int dim, class Envelope>
inline Branch
EnvelopeLaw<dim, Envelope>::slip_branch(const double s,
                                        const double kappa,
                                        const bool   loads,
                                        double      &secant) const
{
  if (loads || kappa <= envelope.secant_slip)
    {
      Branch on_curve = envelope.shear(s, secant);
      if (s > envelope.secant_slip)
        on_curve.energy = 0.5 * s * on_curve.traction;
      return on_curve;
    }
  secant = envelope.shear(kappa).traction / kappa;
  return {secant * s, secant, 0.5 * secant * s * s};
}

template <int dim, class Envelope>
inline double
EnvelopeLaw<dim, Envelope>::normal_dissipation(const double kappa) const
{
  if (kappa <= envelope.secant_opening)
    return 0.;
  const Branch peak = envelope.tension(kappa);
  return peak.energy - 0.5 * kappa * peak.traction;
}

template <int dim, class Envelope>
inline double
EnvelopeLaw<dim, Envelope>::shear_dissipation(const double kappa) const
{
  if (kappa <= envelope.secant_slip)
    return 0.;
  const Branch peak = envelope.shear(kappa);
  return peak.energy - 0.5 * kappa * peak.traction;
}

template <int dim, class Envelope>
double
EnvelopeLaw<dim, Envelope>::breakage(const double             dn,
                                     const double             s,
                                     const InternalVariables &old,
                                     InternalVariables       &trial) const
{
  using namespace EnvelopeState;
  const double kappa_n = old[largest_opening], kappa_s = old[largest_slip];
  // Release the stored cohesive energy of the break point.
  const double dn_break  = std::clamp(dn, 0., envelope.cutoff_opening);
  const double s_break   = std::min(s, envelope.cutoff_slip);
  double       unused    = 0.;
  trial[largest_opening] = std::max(kappa_n, dn_break);
  trial[largest_slip]    = std::max(kappa_s, s_break);
  if (coupled)
    {
      const double shear_stored = slip_branch(s_break, kappa_s, s_break >= kappa_s, unused).energy;
      const double g_old        = shear_strength_factor(kappa_n).first;
      const double g            = shear_strength_factor(trial[largest_opening]).first;
      trial[shear_dissipated] =
          old[shear_dissipated] + (g_old - g) * shear_stored +
          g * (shear_dissipation(trial[largest_slip]) - shear_dissipation(kappa_s));
      return normal_dissipation(trial[largest_opening]) + trial[shear_dissipated] +
             opening_branch(dn_break, kappa_n, dn_break >= kappa_n).energy + g * shear_stored;
    }
  const double stored = opening_branch(dn_break, kappa_n, dn_break >= kappa_n).energy +
                        slip_branch(s_break, kappa_s, s_break >= kappa_s, unused).energy;
  return normal_dissipation(trial[largest_opening]) + shear_dissipation(trial[largest_slip]) +
         stored;
}

template <int dim, class Envelope>
inline double
EnvelopeLaw<dim, Envelope>::shear_dissipation_increase(const double kappa_s,
                                                       const double kappa) const
{
  if (kappa <= envelope.secant_slip)
    return 0.;
  return shear_dissipation(kappa) - shear_dissipation(kappa_s);
}

template <int dim, class Envelope>
template <class Choice>
BondOutcome
EnvelopeLaw<dim, Envelope>::intact_response(const Tensor<1, dim>    &jump,
                                            const InternalVariables &old,
                                            InternalVariables       &trial,
                                            Response<dim>           &response,
                                            Choice                  &choice) const
{
  using namespace EnvelopeState;
  const double   dn   = jump[0];
  Tensor<1, dim> slip = jump;
  slip[0]             = 0.;
  // In 2D the slip has one component: its magnitude without the square root (on the
  // critical path of a closed point, law throughput benchmark).
  const double s = dim == 2 ? std::abs(jump[dim - 1]) : slip.norm();

  const double kappa_n = old[largest_opening], kappa_s = old[largest_slip];

  if (envelope.breaks(std::max(dn, 0.), s))
    return {breakage(dn, s, old, trial), true};

  // Past its history an opening moves the secant and the strength factor: a kink there once
  // either follows the history. A point held on the unloading side keeps its history.
  bool opens = false;
  if (dn >= 0.)
    {
      opens = coupled || kappa_n > envelope.secant_opening ? choice(Kink::opening, dn >= kappa_n)
                                                           : dn >= kappa_n;
      const Branch opening     = opening_branch(dn, kappa_n, opens);
      response.traction[0]     = opening.traction;
      response.tangent[0][0]   = opening.stiffness;
      response.stored_energy   = opening.energy;
      trial[largest_opening]   = std::max(kappa_n, Choice::holds && !opens ? kappa_n : dn);
      response.opening_softens = dn > envelope.peak_opening && opens;
    }

  const bool slips    = kappa_s <= envelope.secant_slip || choice(Kink::slip, s >= kappa_s);
  double     secant   = 0.;
  Branch     sliding  = slip_branch(s, kappa_s, slips, secant);
  trial[largest_slip] = std::max(kappa_s, Choice::holds && !slips ? kappa_s : s);
  // The shear curve's part of the cohesive dissipation.
  double shear_part = 0.;
  if (coupled)
    {
      // A closed point that has never opened keeps g = 1: no release by a drop of g, the
      // curve unscaled, and (trial being old) nothing to add before secant unloading starts.
      if (dn < 0. && kappa_n <= 0.)
        {
          if (trial[largest_slip] > envelope.secant_slip)
            trial[shear_dissipated] =
                old[shear_dissipated] + shear_dissipation_increase(kappa_s, trial[largest_slip]);
        }
      else
        {
          const auto scale = [&](const double g_old, const double g) {
            trial[shear_dissipated] = old[shear_dissipated] + (g_old - g) * sliding.energy +
                                      g * shear_dissipation_increase(kappa_s, trial[largest_slip]);
            secant *= g;
            sliding.traction *= g;
            sliding.stiffness *= g;
            sliding.energy *= g;
          };
          const auto old_factor = shear_strength_factor(kappa_n);
          // g moves only while the opening pushes kappa_n (never in contact).
          const auto [g, dg] = trial[largest_opening] > kappa_n
                                   ? shear_strength_factor(trial[largest_opening])
                                   : old_factor;
          // While the opening pushes kappa_n, T_s = g(dn) secant slip also varies with dn (at
          // dn = kappa_n the slope of the loading side, as for the normal curve; held there
          // below kappa_n, g stays).
          if (opens && dn >= kappa_n)
            for (unsigned int i = 1; i < dim; ++i)
              response.tangent[i][0] = dg * secant * slip[i];
          scale(old_factor.first, g);
        }
      shear_part = trial[shear_dissipated];
    }
  else
    shear_part = shear_dissipation(trial[largest_slip]);
  response.stored_energy += sliding.energy;
  // T_s = secant * slip; along the slip direction the stiffness is the branch's own, across it
  // the secant (in 2D there is only the slip direction, or at s = 0 the secant: no division
  // by s^2).
  for (unsigned int i = 1; i < dim; ++i)
    response.traction[i] = secant * slip[i];
  if constexpr (dim == 2)
    response.tangent[1][1] += s > 0. ? sliding.stiffness : secant;
  else
    {
      for (unsigned int i = 1; i < dim; ++i)
        response.tangent[i][i] += secant;
      if (s > 0.)
        for (unsigned int i = 1; i < dim; ++i)
          for (unsigned int j = 1; j < dim; ++j)
            response.tangent[i][j] += (sliding.stiffness - secant) * slip[i] * slip[j] / (s * s);
    }

  // Zero before the peak without the division (the divider bounds the throughput of the
  // simpler laws); past it the same quotient, so the damage is bit for bit as computed in full.
  const auto progress = [](const double kappa, const double peak, const double cutoff) {
    return kappa <= peak ? 0. : (kappa - peak) / (cutoff - peak);
  };
  response.damage = std::clamp(
      std::max(progress(trial[largest_opening], envelope.peak_opening, envelope.cutoff_opening),
               progress(trial[largest_slip], envelope.peak_slip, envelope.cutoff_slip)),
      0.,
      1.);

  return {normal_dissipation(trial[largest_opening]) + shear_part, false};
}
} // namespace ljcz::CohesiveLaws

#endif
