#include <ljcz/base/matrix_rows.h>
#include <ljcz/solver/sparse_system.h>

#include <deal.II/base/timer.h>

#include <cmath>
#include <limits>
#include <numeric>

namespace ljcz
{
template <int dim>
SparseSystem<dim>::SparseSystem(DGModel<dim> &model, const LinearSolverParameters &linear_solver)
    : dg(model), tangent_solver(make_tangent_solver(model.dof_handler(), linear_solver))
{
  dg.initialize_vector(u);
  dg.initialize_vector(u_ghosted, true);
  dg.initialize_vector(internal_force);
  dg.initialize_vector(r);
  // Writable ghost entries: cohesive faces on a partition boundary add into the neighbour's dofs.
  cohesive_force.reinit(
      dg.locally_owned_dofs(), dg.locally_relevant_dofs(), dg.communicator(), true);
  const unsigned int n_loads = dg.description().n_loads;
  q.resize(n_loads);
  for (auto &vector : q)
    dg.initialize_vector(vector);
  conjugates.assign(n_loads, 0.);
  lift_stiffness.assign(n_loads, std::vector<double>(n_loads, 0.));
  lifts_ghosted.resize(n_loads);
  for (unsigned int k = 0; k < n_loads; ++k)
    {
      dg.initialize_vector(lifts_ghosted[k], true);
      lifts_ghosted[k] = dg.lift(k);
    }
  for (const ConstrainedDof &dof : dg.constrained_dofs())
    prescribed_rows.push_back(dof.index);
  tangent.reinit(dg.bulk_matrix());

  // Row sums of magnitudes, for the round-off floor.
  dg.initialize_vector(row_magnitudes);
  dg.initialize_vector(rounding);
  for_each_owned_row(dg.bulk_matrix().trilinos_matrix(),
                     [&](const int row, const int n_entries, const double *values, const int *) {
                       double magnitude = 0.;
                       for (int k = 0; k < n_entries; ++k)
                         magnitude += std::abs(values[k]);
                       row_magnitudes[row] = magnitude;
                     });
  for (const ConstrainedDof &dof : dg.constrained_dofs())
    row_magnitudes[dof.index] = 0.;
  row_magnitudes.compress(dealii::VectorOperation::insert);
}

template <int dim>
void
SparseSystem<dim>::bulk_force()
{
  // A body translated rigidly by U has K u = 0 in exact arithmetic (the bulk matrix keeps
  // translations in its kernel exactly), but each double row sum of K_ij u_j rounds by
  // about eps sum_j |K_ij| U; summed over the rows of a reaction, or weighted by u in the
  // elastic energy, that noise reached 2e-10 on the 262k-dof peer bar. Summed in extended
  // precision it falls below the rounding of u itself.
  const Epetra_CrsMatrix &matrix  = dg.bulk_matrix().trilinos_matrix();
  const Epetra_Map       &columns = matrix.ColMap();
  column_values.resize(columns.NumMyElements());
  for (int c = 0; c < columns.NumMyElements(); ++c)
    column_values[c] = u_ghosted(columns.GID(c));
  for_each_owned_row(
      matrix,
      [&](const int row, const int n_entries, const double *values, const int *row_columns) {
        long double sum = 0.;
        for (int k = 0; k < n_entries; ++k)
          sum += static_cast<long double>(values[k]) * column_values[row_columns[k]];
        internal_force[row] = static_cast<double>(sum);
      });
  internal_force.compress(dealii::VectorOperation::insert);
}

template <int dim>
void
SparseSystem<dim>::initialize_vector(VectorType &vector) const
{
  dg.initialize_vector(vector);
}

template <int dim>
void
SparseSystem<dim>::evaluate(const VectorType          &x,
                            const std::vector<double> &loads,
                            const bool                 with_tangent)
{
  const unsigned int n_loads = loads.size();
  u                          = x;
  for (unsigned int k = 0; k < n_loads; ++k)
    if (dg.is_displacement_load(k))
      u.add(loads[k], dg.lift(k));
  u_ghosted = u;
  // K u is summed exactly enough (bulk_force()), but u itself is rounded: row i of R
  // cannot be resolved below about eps sum_j |K_ij| |u_j|, for a smooth u sum_j |K_ij|
  // |u_i|; the l2 norm of R adds them over all free rows, so the floor grows with the
  // square root of the dofs, as a bound on one entry does not (that stalled Newton after
  // separation on the 128 x 256 peer bar).
  rounding = u;
  rounding.scale(row_magnitudes);
  floor = std::numeric_limits<double>::epsilon() * rounding.l2_norm();

  if (with_tangent)
    tangent.copy_from(dg.bulk_matrix());
  dealii::Timer clock;
  cohesive_force = 0.;
  dg.interface().evaluate([this](const dealii::types::global_dof_index i) { return u_ghosted(i); },
                          with_tangent,
                          [&](const unsigned int                face,
                              const dealii::Vector<double>     &local_residual,
                              const dealii::FullMatrix<double> &local_tangent) {
                            const auto &dofs = dg.interface().dofs_of_face(face);
                            cohesive_force.add(dofs, local_residual);
                            if (with_tangent)
                              tangent.add(dofs, local_tangent);
                          });
  cohesive_force.compress(dealii::VectorOperation::add);
  face_seconds += clock.wall_time();

  bulk_force();
  internal_force += cohesive_force;

  r               = internal_force;
  double external = 0.;
  scale           = 0.;
  for (unsigned int k = 0; k < n_loads; ++k)
    if (dg.is_displacement_load(k))
      {
        conjugates[k] = dg.lift(k) * internal_force;
        scale += conjugates[k] * conjugates[k];
      }
    else
      {
        r.add(-loads[k], dg.traction_load(k));
        conjugates[k] = dg.traction_load(k) * u;
        external += std::abs(loads[k]) * dg.traction_load(k).l2_norm();
      }
  for (const ConstrainedDof &dof : dg.constrained_dofs())
    r[dof.index] = 0.;
  r.compress(dealii::VectorOperation::insert);
  scale = std::sqrt(scale) + external;

  // 0.5 u . K u through u . f_int = x . R + sum_k lambda_k conj_k, exactly: the
  // conjugate forces are accurate, while u . K u sums the large penalty terms of
  // the bonded faces, which cancel.
  energy = x * r - dg.interface().traction_work(dg.communicator());
  for (unsigned int k = 0; k < n_loads; ++k)
    energy += loads[k] * conjugates[k];
  energy *= 0.5;

  if (dashpot_mass != nullptr)
    {
      dashpot_force = x;
      dashpot_force -= *dashpot_anchor;
      dashpot_force.scale(*dashpot_mass);
      r.add(dashpot_rate, dashpot_force);
    }

  if (with_tangent)
    {
      if (dashpot_mass != nullptr)
        for (const auto i : dashpot_mass->locally_owned_elements())
          if ((*dashpot_mass)[i] != 0.)
            tangent.add(i, i, dashpot_rate * (*dashpot_mass)[i]);
      tangent.compress(dealii::VectorOperation::add);
      for (unsigned int k = 0; k < n_loads; ++k)
        {
          if (dg.is_displacement_load(k))
            {
              tangent.vmult(q[k], dg.lift(k));
              for (unsigned int j = 0; j < n_loads; ++j)
                lift_stiffness[j][k] = dg.is_displacement_load(j) ? dg.lift(j) * q[k] : 0.;
            }
          else
            {
              q[k] = dg.traction_load(k);
              q[k] *= -1.;
            }
          for (const ConstrainedDof &dof : dg.constrained_dofs())
            q[k][dof.index] = 0.;
          q[k].compress(dealii::VectorOperation::insert);
        }
      tangent.clear_rows(prescribed_rows, 1.);
      tangent_solver->initialize(tangent);
    }
}

template <int dim>
bool
SparseSystem<dim>::solve(const VectorType &rhs, VectorType &solution)
{
  return tangent_solver->solve(rhs, solution);
}

template <int dim>
void
SparseSystem<dim>::set_dashpots(const VectorType *mass, const double rate, const VectorType *anchor)
{
  dashpot_mass   = mass;
  dashpot_rate   = rate;
  dashpot_anchor = anchor;
}

template <int dim>
std::string
SparseSystem<dim>::linear_failure() const
{
  return tangent_solver->failure();
}

template <int dim>
void
SparseSystem<dim>::conjugate_derivatives(const unsigned int   load,
                                         VectorType          &gradient,
                                         std::vector<double> &d_loads) const
{
  if (dg.is_displacement_load(load))
    {
      gradient = q[load];
      d_loads  = lift_stiffness[load];
    }
  else
    {
      // d (f_k . u) / dx = f_k on the free dofs; f_k has no entries on prescribed ones.
      gradient = dg.traction_load(load);
      d_loads.assign(q.size(), 0.);
    }
}

template <int dim>
void
SparseSystem<dim>::jump_functional(const unsigned int            point,
                                   const dealii::Tensor<1, dim> &direction,
                                   VectorType                   &a,
                                   std::vector<double>          &b) const
{
  const CohesiveInterface<dim>       &interface = dg.interface();
  const unsigned int                  first     = interface.first_global_point();
  std::vector<unsigned int>           points;
  std::vector<dealii::Tensor<1, dim>> weights;
  if (point >= first && point < first + interface.n_points())
    {
      points.push_back(point - first);
      weights.push_back(direction);
    }
  point_jumps_functional(points, weights, a, b);
}

template <int dim>
void
SparseSystem<dim>::dissipation_functional(VectorType &a, std::vector<double> &b) const
{
  std::vector<dealii::Tensor<1, dim>> gradients;
  dg.interface().dissipation_gradients(gradients);
  std::vector<unsigned int> points(gradients.size());
  std::iota(points.begin(), points.end(), 0u);
  point_jumps_functional(points, gradients, a, b);
}

template <int dim>
void
SparseSystem<dim>::point_jumps_functional(const std::vector<unsigned int>           &points,
                                          const std::vector<dealii::Tensor<1, dim>> &weights,
                                          VectorType                                &a,
                                          std::vector<double>                       &b) const
{
  const CohesiveInterface<dim> &interface = dg.interface();
  VectorType                    writable;
  writable.reinit(dg.locally_owned_dofs(), dg.locally_relevant_dofs(), dg.communicator(), true);
  b.assign(lifts_ghosted.size(), 0.);
  const unsigned int n_q = interface.points_per_face();
  for (unsigned int i = 0; i < points.size(); ++i)
    {
      const unsigned int face = points[i] / n_q, q = points[i] % n_q;
      const auto        &dofs = interface.dofs_of_face(face);
      for (unsigned int j = 0; j < dofs.size(); ++j)
        {
          const double weight = interface.jump_basis(face, q, j) * weights[i];
          writable(dofs[j]) += weight;
          for (unsigned int k = 0; k < b.size(); ++k)
            b[k] += weight * lifts_ghosted[k](dofs[j]);
        }
    }
  writable.compress(dealii::VectorOperation::add);
  dg.initialize_vector(a);
  a = writable;
  // Prescribed dofs move with the loads (counted in b), not with x.
  for (const ConstrainedDof &dof : dg.constrained_dofs())
    a[dof.index] = 0.;
  a.compress(dealii::VectorOperation::insert);
  for (double &value : b)
    value = dealii::Utilities::MPI::sum(value, dg.communicator());
}

template <int dim>
void
SparseSystem<dim>::measure_functional(const unsigned int   measure,
                                      VectorType          &a,
                                      std::vector<double> &b) const
{
  const VectorType &c = dg.measure_functional(measure);
  b.resize(lifts_ghosted.size());
  for (unsigned int k = 0; k < b.size(); ++k)
    b[k] = c * dg.lift(k);
  a = c;
  for (const ConstrainedDof &dof : dg.constrained_dofs())
    a[dof.index] = 0.;
  a.compress(dealii::VectorOperation::insert);
}

template <int dim>
const typename SparseSystem<dim>::VectorType &
SparseSystem<dim>::displacement()
{
  return u_ghosted;
}

template <int dim>
DGModel<dim> &
SparseSystem<dim>::model()
{
  return dg;
}

template <int dim>
const dealii::TrilinosWrappers::SparseMatrix &
SparseSystem<dim>::tangent_matrix() const
{
  return tangent;
}

template class SparseSystem<2>;
template class SparseSystem<3>;
} // namespace ljcz
