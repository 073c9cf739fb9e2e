#ifndef ljcz_solver_equilibrium_system_h
#define ljcz_solver_equilibrium_system_h

#include <ljcz/model/dg_model.h>

#include <deal.II/base/tensor.h>
#include <deal.II/lac/trilinos_vector.h>

#include <string>
#include <vector>

namespace ljcz
{
/**
 * The equilibrium equations R(x, lambda) = 0 of the DG model, as Newton and path
 * following see them: unknowns x and load factors lambda, the residual and its
 * derivatives, and a solve with the tangent factorised at the last evaluation.
 * SparseSystem works on every free dof, CondensedSystem on the dofs of the cohesive
 * faces only (the linear bulk eliminated once); the meaning of every quantity is the
 * same, so the solver never needs to know which one it drives.
 *
 * After evaluate() the state accessors (residual, conjugates, scales, energy) describe
 * that evaluation; with a tangent, the load derivatives and solve() too.
 */
template <int dim, class Vector> class EquilibriumSystem
{
public:
  using VectorType = Vector;

  virtual ~EquilibriumSystem() = default;

  /// A vector of unknowns with this system's layout.
  virtual void
  initialize_vector(VectorType &vector) const = 0;

  /// Evaluate the residual (and conjugate forces, energies) at (x, loads); with the
  /// tangent also assemble it (and factorise it, unless factorises_on_demand()) and
  /// compute the load derivatives.
  virtual void
  evaluate(const VectorType &x, const std::vector<double> &loads, bool with_tangent) = 0;

  /// Solve with the tangent set up at the last evaluation with tangent. False when an
  /// iterative solve missed its tolerance or the factorisation found the tangent singular
  /// (linear_failure() says why): the Newton iteration then fails.
  virtual bool
  solve(const VectorType &rhs, VectorType &solution) = 0;

  /// Does evaluate() with tangent only assemble it, the factorisation waiting for the
  /// first solve? Then a tangent that is never solved with costs an assembly only.
  virtual bool
  factorises_on_demand() const
  {
    return false;
  }

  /// Dashpots from every free dof to `anchor`: from now on evaluate() adds
  /// rate mass_i (x_i - anchor_i) to the residual and rate mass_i to the tangent's diagonal,
  /// and leaves the conjugates and the elastic energy as they were (the caller counts the
  /// dashpots' work). `mass` is zero on prescribed dofs; both vectors must outlive their use.
  /// Null: none.
  virtual void
  set_dashpots(const VectorType *mass, double rate, const VectorType *anchor)
  {
    (void)rate;
    (void)anchor;
    AssertThrow(mass == nullptr, dealii::ExcMessage("internal: this system has no dashpots"));
  }

  /// Why the last failed solve failed, naming the entries to change.
  virtual std::string
  linear_failure() const
  {
    return "";
  }

  /// d conjugate(load) / dx and d conjugate(load) / dlambda_j, at the last tangent
  /// evaluation. For a displacement load the gradient is K g_k, which is d/dx of
  /// g_k . f_int where the tangent is symmetric (everywhere but slipping friction on
  /// prescribed dofs: the path constraints only need it approximately).
  virtual void
  conjugate_derivatives(unsigned int         load,
                        VectorType          &gradient,
                        std::vector<double> &d_loads) const = 0;

  /// The jump of global cohesive point `point` along the local `direction` as a linear
  /// function a . x + b . loads.
  virtual void
  jump_functional(unsigned int                  point,
                  const dealii::Tensor<1, dim> &direction,
                  VectorType                   &a,
                  std::vector<double>          &b) const = 0;

  /// The linearisation a . dx + b . dloads of the energy the interface dissipates
  /// beyond the committed state, at the last evaluation
  /// (CohesiveInterface::dissipation_gradients).
  virtual void
  dissipation_functional(VectorType &a, std::vector<double> &b) const = 0;

  /// Measure `measure` of the model (a two-point opening) as a . x + b . loads.
  virtual void
  measure_functional(unsigned int measure, VectorType &a, std::vector<double> &b) const = 0;

  /// The full displacement field at the last evaluation, with ghost entries.
  virtual const dealii::TrilinosWrappers::MPI::Vector &
  displacement() = 0;

  virtual DGModel<dim> &
  model() = 0;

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
