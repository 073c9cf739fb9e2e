#ifndef ljcz_solver_equilibrium_state_h
#define ljcz_solver_equilibrium_state_h

#include <vector>

namespace ljcz
{
/**
 * What an equilibrium system (SparseSystem, CondensedSystem) knows after its last
 * evaluation at (x, loads), as QuasiStaticSolver reads it. The systems differ in
 * their unknowns x (every free dof, or those of the cohesive faces) and in how
 * they fill these; the meaning is the same.
 */
template <class Vector> class EquilibriumState
{
public:
  using VectorType = Vector;

  /// R on the free unknowns (zero on prescribed ones), at the last evaluation.
  const VectorType &
  residual() const
  {
    return r;
  }

  /// dR/dlambda_k on the free unknowns, at the last tangent evaluation.
  const VectorType &
  load_derivative(const unsigned int load) const
  {
    return q[load];
  }

  /// For a displacement load, the work-conjugate reaction g_k . f_int (N per m of load
  /// factor); for a traction load, the work-conjugate displacement f_k . u.
  double
  conjugate(const unsigned int load) const
  {
    return conjugates[load];
  }

  /// Scale of the forces in equilibrium, for relative residuals: the norm of the
  /// reactions conjugate to the displacement loads plus the applied tractions.
  double
  force_scale() const
  {
    return scale;
  }

  /// The smallest residual (l2 norm) the arithmetic resolves at the last evaluation:
  /// the bulk forces are sums of terms up to |K| |u|, which cancel in equilibrium.
  double
  roundoff_floor() const
  {
    return floor;
  }

  /// 0.5 u . K_bulk u at the last evaluation.
  double
  elastic_energy() const
  {
    return energy;
  }

protected:
  VectorType              r;
  std::vector<VectorType> q;
  /// g_j . K g_k, the coupling of the prescribed displacements through the tangent.
  std::vector<std::vector<double>> lift_stiffness;
  std::vector<double>              conjugates;
  double                           scale  = 0.;
  double                           floor  = 0.;
  double                           energy = 0.;
};
} // namespace ljcz

#endif
