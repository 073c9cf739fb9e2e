#ifndef ljcz_solver_bordered_newton_h
#define ljcz_solver_bordered_newton_h

#include <ljcz/solver/equilibrium_system.h>
#include <ljcz/solver/path_constraint.h>
#include <ljcz/solver/solver_parameters.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

#include <string>
#include <vector>

namespace ljcz
{
/// How one Newton solve ended.
struct NewtonResult
{
  bool         converged  = false;
  unsigned int iterations = 0;
  /// |R| at the last evaluation.
  double residual = 0.;
  /// Failed while points kept switching between dissipating (loading past the kink at
  /// their history) and not, up to its last iterations: cycling between branches, not
  /// slow convergence on one.
  bool branches_cycled = false;
  /// Why a linear solve failed (an iterative one that missed its tolerance, a singular
  /// factorisation), else empty.
  std::string linear_failure;
};

/**
 * Newton's method on the equilibrium equations bordered by path constraints: each
 * constraint makes one load factor an unknown. One factorisation per iteration
 * serves every right-hand side (K dx1 = -R and K dx_i = -dR/dlambda_i), the load
 * increments follow from the linearised constraints, and a backtracking line search
 * on the residual and the constraints keeps the iteration from diverging.
 */
template <int dim, class VectorType> class BorderedNewton
{
public:
  using System = EquilibriumSystem<dim, VectorType>;

  BorderedNewton(System                     &system,
                 const NewtonParameters     &parameters,
                 dealii::TimerOutput        &timers,
                 dealii::ConditionalOStream &out);

  /**
   * Solve from (x, loads), the load factors of `borders` unknowns, at most
   * `max_iterations` iterations. On return the system is evaluated at the final
   * (x, loads), with the tangent unless it failed before any update. With
   * `watch_branches` it records whether the points switch branches (for
   * NewtonResult::branches_cycled; one reduction per iteration). With `update_once` the
   * start is not accepted before one update: a predicted start's residual is the round-off
   * of the prediction where it is exact, and whether a step took 0 or 1 iterations would
   * hang on that round-off (a broken bar: 0 with one linear solver, 1 with another).
   */
  NewtonResult
  solve(VectorType                                                 &x,
        std::vector<double>                                        &loads,
        const std::vector<const PathConstraint<dim, VectorType> *> &borders,
        unsigned int                                                max_iterations,
        bool                                                        watch_branches,
        bool                                                        update_once = false);

  /// The next solve must assemble the tangent at its start point (the state changed).
  void
  invalidate_tangent()
  {
    tangent_current = false;
  }

  /// Is the tangent of the last converged state the one factorised?
  bool
  tangent_is_current() const
  {
    return tangent_current;
  }

  /// What the next solve carries over from the last (checkpoints). After loading, the
  /// system has to factorise the tangent again when tangent_is_current().
  template <class Archive>
  void
  serialize(Archive &archive)
  {
    archive &tangent_current &largest_scale;
  }

private:
  System                     &system;
  NewtonParameters            parameters;
  dealii::TimerOutput        &timers;
  dealii::ConditionalOStream &out;
  /// The tangent of the last converged state is still factorised: the next step starts there.
  bool tangent_current = false;
  /// Largest force scale converged so far: floors the scale of the relative residual,
  /// so that a state near zero load is not held to a tolerance of nothing.
  double largest_scale = 0.;
};
} // namespace ljcz

#endif
