#ifndef ljcz_solver_sparse_system_h
#define ljcz_solver_sparse_system_h

#include <ljcz/solver/equilibrium_system.h>
#include <ljcz/solver/solver_parameters.h>
#include <ljcz/solver/tangent_solver.h>

#include <memory>
#include <string>
#include <vector>

namespace ljcz
{
/**
 * The equilibrium equations on every dof, R(x, lambda) = f_int(u) - sum_k lambda_k f_k,
 * with u = x + sum_k lambda_k g_k: x carries the free dofs (zero where prescribed),
 * g_k the prescribed values per unit load factor. The tangent is the bulk
 * matrix plus the cohesive faces, rows of prescribed dofs replaced by the
 * identity, factorised by a sparse direct solver (Amesos, serial or MPI) or solved
 * iteratively (TangentSolver). This is the strategy for any number of cohesive faces.
 */
template <int dim>
class SparseSystem : public EquilibriumSystem<dim, dealii::TrilinosWrappers::MPI::Vector>
{
public:
  using VectorType = dealii::TrilinosWrappers::MPI::Vector;

  SparseSystem(DGModel<dim> &model, const LinearSolverParameters &linear_solver = {});

  void
  initialize_vector(VectorType &vector) const override;

  void
  evaluate(const VectorType &x, const std::vector<double> &loads, bool with_tangent) override;

  bool
  solve(const VectorType &rhs, VectorType &solution) override;

  /// The tangent solver sets itself up at the first solve with a tangent.
  bool
  factorises_on_demand() const override
  {
    return true;
  }

  std::string
  linear_failure() const override;

  void
  set_dashpots(const VectorType *mass, double rate, const VectorType *anchor) override;

  void
  conjugate_derivatives(unsigned int         load,
                        VectorType          &gradient,
                        std::vector<double> &d_loads) const override;

  void
  jump_functional(unsigned int                  point,
                  const dealii::Tensor<1, dim> &direction,
                  VectorType                   &a,
                  std::vector<double>          &b) const override;

  void
  dissipation_functional(VectorType &a, std::vector<double> &b) const override;

  void
  measure_functional(unsigned int measure, VectorType &a, std::vector<double> &b) const override;

  const VectorType &
  displacement() override;

  DGModel<dim> &
  model() override;

  /// The last assembled tangent (rows of prescribed dofs are the identity).
  const dealii::TrilinosWrappers::SparseMatrix &
  tangent_matrix() const;

  /// Wall seconds spent so far on the cohesive faces (laws and their local matrices).
  double
  cohesive_face_seconds() const
  {
    return face_seconds;
  }

  /// What the linear solves cost so far.
  const TangentSolver::Statistics &
  linear_statistics() const
  {
    return tangent_solver->statistics();
  }

private:
  using Base = EquilibriumSystem<dim, VectorType>;
  using Base::conjugates;
  using Base::energy;
  using Base::floor;
  using Base::lift_stiffness;
  using Base::q;
  using Base::r;
  using Base::scale;

  DGModel<dim> &dg;

  /// sum_i weights[i] . jump(points[i]) over this rank's points `points` (local
  /// numbers), as a . x + b . loads summed over all ranks.
  void
  point_jumps_functional(const std::vector<unsigned int>           &points,
                         const std::vector<dealii::Tensor<1, dim>> &weights,
                         VectorType                                &a,
                         std::vector<double>                       &b) const;

  /// internal_force = K_bulk u_ghosted, each row summed in extended precision.
  void
  bulk_force();

  VectorType u, u_ghosted, cohesive_force, internal_force;
  /// sum_j |K_ij| on the free rows (zero on prescribed ones), and a work vector.
  VectorType row_magnitudes, rounding;
  /// u_ghosted in the local column numbering of the bulk matrix.
  std::vector<double>     column_values;
  std::vector<VectorType> lifts_ghosted;

  /// set_dashpots(): null when there are none; their force is a work vector.
  const VectorType *dashpot_mass   = nullptr;
  const VectorType *dashpot_anchor = nullptr;
  double            dashpot_rate   = 0.;
  VectorType        dashpot_force;

  std::vector<dealii::types::global_dof_index> prescribed_rows;
  dealii::TrilinosWrappers::SparseMatrix       tangent;
  std::unique_ptr<TangentSolver>               tangent_solver;
  double                                       face_seconds = 0.;
};
} // namespace ljcz

#endif
