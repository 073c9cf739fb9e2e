#ifndef ljcz_laws_envelope_law_h
#define ljcz_laws_envelope_law_h

#include <ljcz/laws/cohesive_law.h>

#include <algorithm>
#include <cmath>

namespace ljcz::CohesiveLaws
{
/// Traction, its derivative and the potential of one branch of a curve.
struct Branch
{
  double traction  = 0.;
  double stiffness = 0.;
  double energy    = 0.;
};

/**
 * Relative margin of the breakage criteria (the squared distance measure against its
 * cut-off): a point breaks when it reaches the cut-off to within the round-off of the
 * solved openings (1e-13 to 1e-11 of them). A state that meets the cut-off exactly, as a
 * uniform bar does at the end of its softening branch, would otherwise break at points
 * chosen by round-off, differently for each linear solver; the traction given up is at
 * most this fraction of the strength.
 */
inline constexpr double break_margin = 1e-9;

/**
 * The irreversibility, breakage, contact and friction rules shared by every
 * law whose potential separates into a normal and a shear curve
 * (lj-cohesive-law.md sections 5-9). A law only supplies its virgin curves
 * through an `Envelope` class with
 *   Branch tension(dn)      dn >= 0
 *   Branch compression(dn)  dn < 0, reversible, also the contact law after breakage
 *   Branch shear(s)         s = |slip| >= 0
 *   double shear_secant(s)  shear traction / s, finite at s = 0
 *   bool   breaks(dn_plus, s)
 * and the members peak_opening, peak_slip, cutoff_opening, cutoff_slip.
 *
 * Rules: before a component's peak the curve is reversible; after it,
 * unloading and reloading follow the secant to the origin. Dissipation is
 * the energy that unloading can no longer recover, Psi(kappa) - kappa T(kappa)/2
 * past the peak (so it starts with a finite step at the peak, where the two
 * unloading rules meet). At breakage the stored cohesive energy is released
 * as well, with the jump clamped to the pure-mode cut-offs, so that pure
 * Mode I dissipates exactly the area under T_n to the cut-off.
 * Friction (Coulomb, regularised stick) acts in parallel with cohesion in
 * contact and alone on broken points.
 */
template <int dim, class Envelope> class EnvelopeLaw : public CohesiveLaw<dim>
{
public:
  static constexpr int dimension = dim;

  void
  evaluate(const Tensor<1, dim> &jump,
           const History<dim>   &old,
           History<dim>         &trial,
           Response<dim>        &response) const override;

  double
  friction_coefficient() const override
  {
    return friction;
  }

  double
  peak_slip() const override
  {
    return envelope.peak_slip;
  }

protected:
  /// Set the friction coefficient tan(angle) and the stick stiffness (Pa/m).
  void
  set_friction(double angle_in_degrees, double stick_stiffness);

  Envelope envelope;

private:
  /// An intact point opening by dn >= 0 with committed maximum kappa.
  Branch
  opening_branch(double dn, double kappa) const;

  /// An intact point slipping by s >= 0 with committed maximum kappa; also returns traction / s.
  Branch
  slip_branch(double s, double kappa, double &secant) const;

  double
  dissipation(double kappa_n, double kappa_s) const;

  double friction        = 0.;
  double stick_stiffness = 0.;
};

template <int dim, class Envelope>
void
EnvelopeLaw<dim, Envelope>::set_friction(const double angle_in_degrees,
                                         const double stick_stiffness_)
{
  friction        = std::tan(angle_in_degrees * M_PI / 180.);
  stick_stiffness = stick_stiffness_;
}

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
EnvelopeLaw<dim, Envelope>::dissipation(const double kappa_n, const double kappa_s) const
{
  double d = 0.;
  if (kappa_n > envelope.secant_opening)
    {
      const Branch peak = envelope.tension(kappa_n);
      d += peak.energy - 0.5 * kappa_n * peak.traction;
    }
  if (kappa_s > envelope.secant_slip)
    {
      const Branch peak = envelope.shear(kappa_s);
      d += peak.energy - 0.5 * kappa_s * peak.traction;
    }
  return d;
}

template <int dim, class Envelope>
void
EnvelopeLaw<dim, Envelope>::evaluate(const Tensor<1, dim> &jump,
                                     const History<dim>   &old,
                                     History<dim>         &trial,
                                     Response<dim>        &response) const
{
  trial    = old;
  response = Response<dim>();

  const double   dn   = jump[0];
  Tensor<1, dim> slip = jump;
  slip[0]             = 0.;
  const double s      = slip.norm();

  const bool breaks_now = !old.broken && envelope.breaks(std::max(dn, 0.), s);
  const bool intact     = !old.broken && !breaks_now;

  double normal_traction = 0., normal_stiffness = 0.;
  if (dn < 0.)
    {
      const Branch contact = envelope.compression(dn);
      normal_traction      = contact.traction;
      normal_stiffness     = contact.stiffness;
      response.stored_energy += contact.energy;
    }

  if (intact)
    {
      if (dn >= 0.)
        {
          const Branch opening = opening_branch(dn, old.max_opening);
          normal_traction      = opening.traction;
          normal_stiffness     = opening.stiffness;
          response.stored_energy += opening.energy;
          trial.max_opening = std::max(old.max_opening, dn);
        }

      double       secant  = 0.;
      const Branch sliding = slip_branch(s, old.max_slip, secant);
      trial.max_slip       = std::max(old.max_slip, s);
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

      trial.dissipation_cohesive = dissipation(trial.max_opening, trial.max_slip);
      const double progress_n    = (trial.max_opening - envelope.peak_opening) /
                                (envelope.cutoff_opening - envelope.peak_opening);
      const double progress_s =
          (trial.max_slip - envelope.peak_slip) / (envelope.cutoff_slip - envelope.peak_slip);
      response.damage = std::clamp(std::max(progress_n, progress_s), 0., 1.);
    }
  else
    {
      if (breaks_now)
        {
          // Release the stored cohesive energy of the break point.
          const double dn_break = std::clamp(dn, 0., envelope.cutoff_opening);
          const double s_break  = std::min(s, envelope.cutoff_slip);
          double       unused   = 0.;
          const double stored   = opening_branch(dn_break, old.max_opening).energy +
                                slip_branch(s_break, old.max_slip, unused).energy;
          trial.max_opening          = std::max(old.max_opening, dn_break);
          trial.max_slip             = std::max(old.max_slip, s_break);
          trial.dissipation_cohesive = dissipation(trial.max_opening, trial.max_slip) + stored;
          trial.broken               = true;
        }
      response.damage = 1.;
    }

  response.traction[0] = normal_traction;
  response.tangent[0][0] += normal_stiffness;

  if (friction > 0.)
    {
      const double   bound        = friction * std::max(-normal_traction, 0.);
      Tensor<1, dim> trial_stress = stick_stiffness * (slip - old.friction_slip);
      trial_stress[0]             = 0.;
      const double norm           = trial_stress.norm();
      if (bound > 0. && norm <= bound)
        {
          response.traction += trial_stress;
          for (unsigned int i = 1; i < dim; ++i)
            response.tangent[i][i] += stick_stiffness;
          response.stored_energy += 0.5 * norm * norm / stick_stiffness;
        }
      else if (bound > 0.)
        {
          const Tensor<1, dim> direction = trial_stress / norm;
          const double         ratio     = bound * stick_stiffness / norm;
          response.traction += bound * direction;
          for (unsigned int i = 1; i < dim; ++i)
            {
              // d bound / d dn = -friction * normal stiffness (in contact only).
              response.tangent[i][0] -= friction * normal_stiffness * direction[i];
              for (unsigned int j = 1; j < dim; ++j)
                response.tangent[i][j] +=
                    ratio * ((i == j ? 1. : 0.) - direction[i] * direction[j]);
            }
          trial.friction_slip = slip - (bound / stick_stiffness) * direction;
          trial.dissipation_friction += bound * (norm - bound) / stick_stiffness;
          response.stored_energy += 0.5 * bound * bound / stick_stiffness;
        }
      else
        trial.friction_slip = slip;
      trial.friction_slip[0] = 0.;
    }
}
} // namespace ljcz::CohesiveLaws

#endif
