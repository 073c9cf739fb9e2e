#ifndef ljcz_solver_stable_time_step_h
#define ljcz_solver_stable_time_step_h

#include <ljcz/model/dg_model.h>

namespace ljcz
{
/**
 * The extreme angular frequencies of the free dofs under explicit time integration: the
 * eigenvalues of M^-1 K with the lumped mass M and K the bulk matrix (cells and bonded
 * faces) plus the cohesive faces at the law's stiffest response. Central differences are
 * stable for dt < 2 / omega_max.
 */
struct FrequencyEstimate
{
  /// Largest omega of the bulk alone, rad/s.
  double highest_bulk = 0.;
  /// Largest omega with the cohesive faces at their stiffest, rad/s: it sets the step.
  double highest = 0.;
  /// Smallest omega, rad/s (the slowest mode, which mass-proportional damping is set on).
  double lowest = 0.;
  /// The law's stiffest tangent, Pa/m, and its ratio to the initial normal stiffness.
  double interface_stiffness = 0.;
  double interface_factor    = 0.;

  double
  critical_time_step() const
  {
    return 2. / highest;
  }
};

/**
 * Estimate them by Lanczos (the eigenvalue estimates of conjugate gradients on K
 * preconditioned by M^-1, from a pseudo-random right-hand side fixed per global dof, so
 * that every partition gives the same figures up to round-off). The cohesive faces enter
 * with their tangent at the unloaded state scaled by the ratio of the law's stiffest
 * tangent (probed over openings and slips up to twice the cut-off, compression included)
 * to its initial normal stiffness. `inverse_mass` is zero on the prescribed dofs, which
 * take no part. Leaves the interface's trial state as it was committed.
 */
template <int dim>
FrequencyEstimate
estimate_frequencies(DGModel<dim> &model, const typename DGModel<dim>::VectorType &inverse_mass);
} // namespace ljcz

#endif
