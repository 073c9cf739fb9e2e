#ifndef ljcz_solver_condensed_system_h
#define ljcz_solver_condensed_system_h

#include <ljcz/solver/equilibrium_system.h>
#include <ljcz/solver/interface_unknowns.h>
#include <ljcz/solver/reduced_bulk.h>
#include <ljcz/solver/woodbury_solver.h>

#include <deal.II/lac/vector.h>

#include <vector>

namespace ljcz
{
/**
 * The equilibrium equations condensed onto the free dofs of the cohesive faces.
 * Everything else is linear and eliminated once (ReducedBulk); Newton then works on
 *   R(x, lambda) = S_cc x + S_cl lambda + B^T W T(B x + B_g lambda) = 0,
 * x the interface unknowns, B the jump operator, W the point weights, T the law, and
 * each iteration costs a small dense solve (WoodburySolver). Results equal the sparse
 * strategy's to round-off; the bulk field is reconstructed only for output. The
 * strategy for few cohesive faces in a large body.
 */
template <int dim> class CondensedSystem : public EquilibriumSystem<dim, dealii::Vector<double>>
{
public:
  using VectorType = dealii::Vector<double>;

  explicit CondensedSystem(DGModel<dim> &model);

  void
  initialize_vector(VectorType &vector) const override;

  void
  evaluate(const VectorType &x, const std::vector<double> &loads, bool with_tangent) override;

  bool
  solve(const VectorType &rhs, VectorType &solution) override;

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

  /// The measures are extra Schur variables: their functionals come from the Schur rows.
  void
  measure_functional(unsigned int measure, VectorType &a, std::vector<double> &b) const override;

  /// Reconstructed from the interface unknowns: one interior solve.
  const dealii::TrilinosWrappers::MPI::Vector &
  displacement() override;

  DGModel<dim> &
  model() override;

private:
  /// Add weight . jump(point) (a global point) to a . x + b . loads.
  void
  add_jump(unsigned int                  point,
           const dealii::Tensor<1, dim> &weight,
           VectorType                   &a,
           std::vector<double>          &b) const;

  using Base = EquilibriumSystem<dim, VectorType>;
  using Base::conjugates;
  using Base::energy;
  using Base::floor;
  using Base::lift_stiffness;
  using Base::q;
  using Base::r;
  using Base::scale;

  /// Gather the traction (and tangent) of every point of every rank.
  void
  gather_point_values(bool with_tangent);

  DGModel<dim>          &dg;
  MPI_Comm               comm;
  unsigned int           n_loads = 0;
  InterfaceUnknowns<dim> unknowns;
  ReducedBulk<dim>       bulk;
  WoodburySolver<dim>    woodbury;
  double                 S_norm = 0.;

  // Point values of the last evaluation, all ranks.
  std::vector<double> tractions, tangents;

  VectorType                            x_last;
  std::vector<double>                   loads_last;
  dealii::TrilinosWrappers::MPI::Vector u_ghosted;
};
} // namespace ljcz

#endif
