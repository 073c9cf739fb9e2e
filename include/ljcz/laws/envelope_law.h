#ifndef ljcz_laws_envelope_law_h
#define ljcz_laws_envelope_law_h

#include <ljcz/laws/contact_layer.h>

#include <algorithm>
#include <cmath>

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

/// The internal variables of the envelope laws, as indices into InternalVariables.
namespace EnvelopeState
{
enum Index : unsigned int
{
  /// kappa_n: the largest opening reached.
  largest_opening,
  /// kappa_s: the largest slip magnitude reached.
  largest_slip
};
} // namespace EnvelopeState

/**
 * The irreversibility and breakage rules shared by every bond law whose virgin potential
 * separates into a normal and a shear curve (lj-cohesive-law.md sections 5, 6 and 9); the
 * contact layer adds contact and friction. A law only supplies its virgin curves through
 * an `Envelope` class with
 *   Branch tension(dn)      dn >= 0
 *   Branch shear(s)         s = |slip| >= 0
 *   double shear_secant(s)  shear traction / s, finite at s = 0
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
 */
template <int dim, class Envelope> class EnvelopeLaw : public BondLaw<dim>
{
public:
  BondOutcome
  intact_response(const Tensor<1, dim>    &jump,
                  const InternalVariables &old,
                  InternalVariables       &trial,
                  Response<dim>           &response) const;

protected:
  Envelope envelope;

private:
  /// An intact point opening by dn >= 0 with committed maximum kappa.
  Branch
  opening_branch(double dn, double kappa) const;

  /// An intact point slipping by s >= 0 with committed maximum kappa; also returns traction / s.
  Branch
  slip_branch(double s, double kappa, double &secant) const;

  /// The energy unloading can no longer recover after loading each curve to kappa.
  double
  normal_dissipation(double kappa) const;
  double
  shear_dissipation(double kappa) const;
};

template <int dim, class Envelope>
inline Branch
EnvelopeLaw<dim, Envelope>::opening_branch(const double dn, const double kappa) const
{
  if (dn >= kappa || kappa <= envelope.secant_opening)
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
EnvelopeLaw<dim, Envelope>::slip_branch(const double s, const double kappa, double &secant) const
{
  if (s >= kappa || kappa <= envelope.secant_slip)
    {
      Branch on_curve = envelope.shear(s);
      secant          = envelope.shear_secant(s);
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
BondOutcome
EnvelopeLaw<dim, Envelope>::intact_response(const Tensor<1, dim>    &jump,
                                            const InternalVariables &old,
                                            InternalVariables       &trial,
                                            Response<dim>           &response) const
{
  using namespace EnvelopeState;
  const double   dn   = jump[0];
  Tensor<1, dim> slip = jump;
  slip[0]             = 0.;
  const double s      = slip.norm();

  const double kappa_n = old[largest_opening], kappa_s = old[largest_slip];

  if (envelope.breaks(std::max(dn, 0.), s))
    {
      // Release the stored cohesive energy of the break point.
      const double dn_break = std::clamp(dn, 0., envelope.cutoff_opening);
      const double s_break  = std::min(s, envelope.cutoff_slip);
      double       unused   = 0.;
      const double stored =
          opening_branch(dn_break, kappa_n).energy + slip_branch(s_break, kappa_s, unused).energy;
      trial[largest_opening] = std::max(kappa_n, dn_break);
      trial[largest_slip]    = std::max(kappa_s, s_break);
      return {normal_dissipation(trial[largest_opening]) + shear_dissipation(trial[largest_slip]) +
                  stored,
              true};
    }

  if (dn >= 0.)
    {
      const Branch opening     = opening_branch(dn, kappa_n);
      response.traction[0]     = opening.traction;
      response.tangent[0][0]   = opening.stiffness;
      response.stored_energy   = opening.energy;
      trial[largest_opening]   = std::max(kappa_n, dn);
      response.opening_softens = dn > envelope.peak_opening && dn >= kappa_n;
    }

  double       secant  = 0.;
  const Branch sliding = slip_branch(s, kappa_s, secant);
  trial[largest_slip]  = std::max(kappa_s, s);
  response.stored_energy += sliding.energy;
  // T_s = secant * slip; along the slip direction the stiffness is the branch's own.
  for (unsigned int i = 1; i < dim; ++i)
    {
      response.traction[i] = secant * slip[i];
      response.tangent[i][i] += secant;
    }
  if (s > 0.)
    for (unsigned int i = 1; i < dim; ++i)
      for (unsigned int j = 1; j < dim; ++j)
        response.tangent[i][j] += (sliding.stiffness - secant) * slip[i] * slip[j] / (s * s);

  const double progress_n = (trial[largest_opening] - envelope.peak_opening) /
                            (envelope.cutoff_opening - envelope.peak_opening);
  const double progress_s =
      (trial[largest_slip] - envelope.peak_slip) / (envelope.cutoff_slip - envelope.peak_slip);
  response.damage = std::clamp(std::max(progress_n, progress_s), 0., 1.);

  return {normal_dissipation(trial[largest_opening]) + shear_dissipation(trial[largest_slip]),
          false};
}
} // namespace ljcz::CohesiveLaws

#endif
