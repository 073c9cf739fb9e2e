#ifndef ljcz_model_cohesive_interface_h
#define ljcz_model_cohesive_interface_h

#include <ljcz/laws/cohesive_law.h>

#include <algorithm>
#include <limits>

#include <deal.II/base/quadrature.h>
#include <deal.II/base/types.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_interface_values.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <memory>
#include <type_traits>
#include <vector>

namespace ljcz
{
/// An interior face seen from the cell that assembles it (cell 0) and its neighbour (cell 1).
template <int dim> struct FaceReference
{
  typename dealii::DoFHandler<dim>::active_cell_iterator cell;
  unsigned int                                           face_no;
  typename dealii::DoFHandler<dim>::active_cell_iterator neighbor;
  unsigned int                                           neighbor_face_no;

  /// Set `values` on this face (conforming: no subfaces on either side).
  void
  reinit(dealii::FEInterfaceValues<dim> &values) const
  {
    values.reinit(cell,
                  face_no,
                  dealii::numbers::invalid_unsigned_int,
                  neighbor,
                  neighbor_face_no,
                  dealii::numbers::invalid_unsigned_int);
  }
};

/// Integrals over the cohesive faces of this rank (per unit thickness in 2D).
struct InterfaceTotals
{
  double area                 = 0.;
  double broken_area          = 0.;
  double stored_energy        = 0.;
  double dissipation_cohesive = 0.;
  double dissipation_friction = 0.;
};

/**
 * The cohesive faces and the states of their quadrature points. The geometry of
 * every point is computed once: its weight and, for each face dof, the
 * vector b such that the local jump (opening, slips) is sum_j b_j u_j, with
 * the jump taken as u(cell 1) - u(cell 0) and the normal pointing out of cell 0.
 * Only the dofs that have support on the face are kept (the others have a
 * zero trace for the nodal FE_DGQ basis).
 */
template <int dim> class CohesiveInterface
{
public:
  using PointState = CohesiveLaws::PointState<dim>;
  using Response   = CohesiveLaws::Response<dim>;

  /// `faces[i]` follows `laws[face_laws[i]]` (all `laws[0]` when face_laws is empty).
  void
  initialize(const dealii::Mapping<dim>                                        &mapping,
             const dealii::FiniteElement<dim>                                  &fe,
             const dealii::Quadrature<dim - 1>                                 &quadrature,
             const std::vector<FaceReference<dim>>                             &faces,
             std::vector<std::shared_ptr<const CohesiveLaws::CohesiveLaw<dim>>> laws,
             const std::vector<unsigned int>                                   &face_laws = {});

  unsigned int
  n_faces() const
  {
    return face_dofs.size();
  }

  unsigned int
  n_points() const
  {
    return weights.size();
  }

  unsigned int
  points_per_face() const
  {
    return n_q;
  }

  const std::vector<dealii::types::global_dof_index> &
  dofs_of_face(const unsigned int face) const
  {
    return face_dofs[face];
  }

  /**
   * Evaluate the law at every point with the dof values given by
   * `value(global index)`, or by `value(face, j)` for the j-th of dofs_of_face(face) (a
   * caller that keeps the dofs' local positions: no global lookup per dof), writing trial
   * states. For each face
   * `sink(face, local_residual, local_tangent)` receives its contribution
   * (the tangent only when `with_tangent`), ordered as dofs_of_face(face).
   */
  template <class DofValue, class Sink>
  void
  evaluate(const DofValue &value, bool with_tangent, Sink &&sink);

  /// The trial state becomes the committed one (after a converged step).
  void
  commit();

  /// Back to the history before the last commit(), the trial state kept: evaluating the
  /// state of the last step again and committing it then repeats that step's evaluation
  /// exactly (a restart refactorises the tangent the step ended with).
  void
  uncommit()
  {
    committed.swap(previous);
  }

  /// The committed history, that before the last commit and the jumps largest_jump()
  /// measures (checkpoints).
  template <class Archive>
  void
  serialize(Archive &archive)
  {
    const std::size_t                              n = committed.size();
    archive &committed &previous &committed_jumps &reference_jumps;
    AssertThrow(committed.size() == n && previous.size() == n,
                dealii::ExcMessage("a checkpoint has the states of a different interface"));
    trial = committed;
  }

  /// Forget the trial state (a step that failed and is retried smaller).
  void
  reset_trial();

  /**
   * Replace the normal tangent of points opening in softening by their secant
   * T_n / dn. The residual is unchanged, so Newton converges to the same state,
   * linearly but robustly: the consistent tangent is negative there, and where
   * points around a localising crack alternate between softening and secant
   * unloading, full Newton can cycle.
   */
  void
  use_secant_softening(bool secant)
  {
    secant_softening = secant;
  }

  /**
   * How evaluate() takes the sides of the points' kinks (cohesive_law.h, Kink), for Newton's
   * active set (doc/solver.md, "Held branches"): `selects`, as the jumps select them;
   * `records`, the same, remembering them; `holds`, as they were remembered or last
   * selected at hold_selected_branches(), counting the points whose jump selects other sides.
   */
  enum class BranchRule
  {
    selects,
    records,
    holds
  };

  void
  set_branch_rule(const BranchRule rule)
  {
    branch_rule = rule;
  }

  /// From now on evaluate() holds every point on the sides its jump selected at the last
  /// evaluation that recorded or held them.
  void
  hold_selected_branches()
  {
    held        = selected;
    branch_rule = BranchRule::holds;
  }

  /// The points whose jump selects other sides than those held, at the last evaluation
  /// (under `holds`), over all ranks.
  unsigned int
  points_off_their_branches(MPI_Comm communicator) const;

  /// Did the last evaluated state open or slip any intact point beyond its history, or
  /// slide any point in friction (over all ranks)? False for elastic unloading.
  bool
  advances(MPI_Comm communicator) const;

  /// Per local point: does the last evaluated state dissipate beyond the committed
  /// history (the point loads on its envelope past the start of the secant rule, where
  /// its response has a kink at the committed maximum)?
  void
  dissipating_points(std::vector<bool> &flags) const;

  /// The energy the last evaluated state dissipates (cohesive and friction) beyond the
  /// committed one, per unit thickness in 2D, over all ranks.
  double
  dissipation_since_commit(MPI_Comm communicator) const;

  /// Per local point, its weight times the derivative of its dissipation since the commit
  /// with respect to its local jump, at the last evaluated state: the linearisation of
  /// dissipation_since_commit(). By forward differences of the point's law (any law
  /// gives its dissipation, not its derivative), each component perturbed away from zero
  /// by 1e-6 of the peak opening or slip, so that a point at its history takes the
  /// loading side of its kink.
  void
  dissipation_gradients(std::vector<dealii::Tensor<1, dim>> &gradients) const;

  /// The integral of traction . jump at the last evaluation, over all ranks: the work
  /// the cohesive forces do on the current displacement, u . f_cohesive.
  double
  traction_work(MPI_Comm communicator) const;

  /// Cohesive dissipation per unit area (J/m^2) at the point(s) nearest to `location`
  /// over all ranks (averaged where Lobatto points of neighbouring faces coincide): the
  /// paper's "spring" there.
  double
  dissipation_nearest(const dealii::Point<dim> &location, MPI_Comm communicator) const;

  /// How far the last evaluated state carried points past their peak.
  struct PeakCrossing
  {
    /// Largest p - 1 over the intact points that were before their peak at the committed
    /// state (p < 1) and are past it now; p = |(max(opening, 0) / peak opening, slip /
    /// peak slip)|, 1 at the peak of either pure mode. 0 if no point crossed.
    double overshoot = 0.;
    /// The fraction of the step (from the committed state, linearly) that brings every
    /// crossing point to p = `aim`, 1 if none crossed.
    double aimed_fraction = 1.;
  };
  PeakCrossing
  peak_crossing(double aim, MPI_Comm communicator) const;

  /// Integrals at the last evaluated (trial) state, summed over all ranks.
  InterfaceTotals
  totals(MPI_Comm communicator) const;

  /// Number this rank's points from `offset` on (points of all ranks, rank by rank).
  void
  set_first_global_point(unsigned int offset);

  unsigned int
  first_global_point() const
  {
    return global_offset;
  }

  /// The committed jumps become the reference that largest_jump() measures from (the
  /// start of a load stage).
  void
  set_reference_jumps();

  /// The intact point whose committed jump has opened (`slip` false) or slipped (`slip`
  /// true) most since set_reference_jumps(), over all ranks.
  struct ControlPoint
  {
    /// Global number, invalid_unsigned_int if no point is intact.
    unsigned int point = dealii::numbers::invalid_unsigned_int;
    /// Local unit direction of that opening or slip.
    dealii::Tensor<1, dim> direction;
    /// The opening or slip since the reference.
    double since_reference = 0.;
  };
  ControlPoint
  largest_jump(bool slip, MPI_Comm communicator) const;

  /// The smallest opening (`slip` false) or slip at the peak traction of the laws.
  double
  peak_jump(const bool slip) const
  {
    double smallest = std::numeric_limits<double>::max();
    for (const auto &law : laws)
      smallest = std::min(smallest, slip ? law->figures().peak_slip : law->figures().peak_opening);
    return smallest;
  }

  /// Per-point data of the last evaluated state, for output.
  const std::vector<dealii::Tensor<1, dim>> &
  point_jumps() const
  {
    return jumps;
  }
  const std::vector<dealii::Tensor<1, dim>> &
  point_tractions() const
  {
    return tractions;
  }
  /// d traction / d jump at each point, local frame (at the last evaluation with tangent).
  const std::vector<dealii::Tensor<2, dim>> &
  point_tangents() const
  {
    return tangents;
  }
  const std::vector<double> &
  point_damage() const
  {
    return damage;
  }
  /// The trial state of each point (the last evaluated one).
  const std::vector<PointState> &
  trial_states() const
  {
    return trial;
  }
  const std::vector<double> &
  point_weights() const
  {
    return weights;
  }
  const std::vector<dealii::Point<dim>> &
  point_locations() const
  {
    return locations;
  }

  /// Active cell indices of the two cells of each face.
  const std::array<unsigned int, 2> &
  cells_of_face(const unsigned int face) const
  {
    return face_cells[face];
  }

  /// Vertices of each face, for the interface output.
  const std::vector<std::vector<dealii::Point<dim>>> &
  face_vertices() const
  {
    return vertices;
  }

  /// b of face dof `dof` at point q of `face`: its contribution per unit value to the local jump.
  const dealii::Tensor<1, dim> &
  jump_basis(unsigned int face, unsigned int q, unsigned int dof) const
  {
    return basis[(face * n_q + q) * n_fd + dof];
  }

  unsigned int
  dofs_per_face() const
  {
    return n_fd;
  }

private:
  std::vector<std::shared_ptr<const CohesiveLaws::CohesiveLaw<dim>>> laws;
  /// The law of each face.
  std::vector<const CohesiveLaws::CohesiveLaw<dim> *> face_law;

  bool         secant_softening = false;
  BranchRule   branch_rule      = BranchRule::selects;
  unsigned int off_branches     = 0;
  unsigned int n_q              = 0;
  unsigned int n_fd             = 0;
  unsigned int global_offset    = 0;

  std::vector<std::vector<dealii::types::global_dof_index>> face_dofs;
  std::vector<std::vector<dealii::Point<dim>>>              vertices;
  std::vector<std::array<unsigned int, 2>>                  face_cells;
  std::vector<dealii::Tensor<1, dim>>                       basis;

  std::vector<double>                 weights;
  std::vector<dealii::Point<dim>>     locations;
  std::vector<PointState>             committed;
  std::vector<PointState>             previous;
  std::vector<PointState>             trial;
  std::vector<double>                 stored;
  std::vector<double>                 damage;
  std::vector<dealii::Tensor<1, dim>> jumps;
  std::vector<dealii::Tensor<1, dim>> committed_jumps;
  std::vector<dealii::Tensor<1, dim>> reference_jumps;
  std::vector<dealii::Tensor<1, dim>> tractions;
  std::vector<dealii::Tensor<2, dim>> tangents;
  std::vector<CohesiveLaws::Branches> selected;
  std::vector<CohesiveLaws::Branches> held;

  // Scratch of the face loop.
  std::vector<double>        local_values;
  dealii::Vector<double>     local_residual;
  dealii::FullMatrix<double> local_tangent;
};

template <int dim>
template <class DofValue, class Sink>
void
CohesiveInterface<dim>::evaluate(const DofValue &value, const bool with_tangent, Sink &&sink)
{
  Response response;
  off_branches = 0;
  for (unsigned int face = 0; face < face_dofs.size(); ++face)
    {
      const auto                           &dofs = face_dofs[face];
      const CohesiveLaws::CohesiveLaw<dim> &law  = *face_law[face];
      for (unsigned int j = 0; j < n_fd; ++j)
        if constexpr (std::is_invocable_v<const DofValue &, unsigned int, unsigned int>)
          local_values[j] = value(face, j);
        else
          local_values[j] = value(dofs[j]);
      local_residual = 0.;
      if (with_tangent)
        local_tangent = 0.;

      for (unsigned int q = 0; q < n_q; ++q)
        {
          const unsigned int            point = face * n_q + q;
          const dealii::Tensor<1, dim> *b     = &basis[point * n_fd];
          dealii::Tensor<1, dim>        jump;
          for (unsigned int j = 0; j < n_fd; ++j)
            jump += local_values[j] * b[j];

          if (branch_rule == BranchRule::selects)
            law.evaluate(jump, committed[point], trial[point], response);
          else
            {
              const bool holds = branch_rule == BranchRule::holds;
              selected[point]  = law.evaluate_on_branches(
                  jump, committed[point], holds ? &held[point] : nullptr, trial[point], response);
              off_branches += holds && selected[point] != held[point] ? 1 : 0;
            }
          jumps[point]     = jump;
          tractions[point] = response.traction;
          stored[point]    = response.stored_energy;
          damage[point]    = response.damage;

          if (secant_softening && response.opening_softens)
            {
              for (unsigned int d = 0; d < dim; ++d)
                response.tangent[0][d] = 0.;
              response.tangent[0][0] = response.traction[0] / jump[0];
            }
          const double w = weights[point];
          if (with_tangent)
            tangents[point] = response.tangent;
          for (unsigned int i = 0; i < n_fd; ++i)
            local_residual[i] += w * (response.traction * b[i]);
          if (with_tangent)
            for (unsigned int j = 0; j < n_fd; ++j)
              {
                const dealii::Tensor<1, dim> column = w * (response.tangent * b[j]);
                for (unsigned int i = 0; i < n_fd; ++i)
                  local_tangent(i, j) += b[i] * column;
              }
        }
      sink(face, local_residual, local_tangent);
    }
}
} // namespace ljcz

#endif
