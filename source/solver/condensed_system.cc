#include <ljcz/solver/condensed_system.h>

#include <cmath>
#include <limits>

namespace ljcz
{
template <int dim>
CondensedSystem<dim>::CondensedSystem(DGModel<dim> &model)
    : dg(model), comm(model.communicator()), n_loads(model.description().n_loads), unknowns(model),
      bulk(model, unknowns),
      woodbury(bulk.S_cc(), unknowns, model.cohesive_law().figures().initial_normal_stiffness),
      S_norm(bulk.S_cc().linfty_norm())
{
  const unsigned int n_c = unknowns.size();
  r.reinit(n_c);
  q.assign(n_loads, VectorType(n_c));
  conjugates.assign(n_loads, 0.);
  lift_stiffness.assign(n_loads, std::vector<double>(n_loads, 0.));
  tractions.assign(unknowns.n_points() * dim, 0.);
  tangents.assign(unknowns.n_points() * dim * dim, 0.);
  dg.initialize_vector(u_ghosted, true);
}

template <int dim>
void
CondensedSystem<dim>::gather_point_values(const bool with_tangent)
{
  const CohesiveInterface<dim> &interface = dg.interface();
  std::vector<double>           local;
  local.reserve(interface.n_points() * dim);
  for (const auto &t : interface.point_tractions())
    for (unsigned int d = 0; d < dim; ++d)
      local.push_back(t[d]);
  tractions = unknowns.all_points(local, dim);
  if (!with_tangent)
    return;
  local.clear();
  for (const auto &D : interface.point_tangents())
    for (unsigned int a = 0; a < dim; ++a)
      for (unsigned int b = 0; b < dim; ++b)
        local.push_back(D[a][b]);
  tangents = unknowns.all_points(local, dim * dim);
}

template <int dim>
void
CondensedSystem<dim>::evaluate(const VectorType          &x,
                               const std::vector<double> &loads,
                               const bool                 with_tangent)
{
  x_last     = x;
  loads_last = loads;
  dg.interface().evaluate(
      [&](const dealii::types::global_dof_index index) { return unknowns.value(index, x, loads); },
      with_tangent,
      [](const unsigned int, const dealii::Vector<double> &, const dealii::FullMatrix<double> &) {
      });
  gather_point_values(with_tangent);

  const unsigned int     n_c = unknowns.size(), n_fd = unknowns.dofs_per_face();
  const unsigned int     n_points = unknowns.n_points();
  const auto            &B_g      = unknowns.prescribed_jump();
  dealii::Vector<double> lambda(n_loads);
  for (unsigned int k = 0; k < n_loads; ++k)
    lambda[k] = loads[k];

  // Bulk part.
  bulk.S_cc().vmult(r, x);
  bulk.S_cl().vmult_add(r, lambda);
  dealii::Vector<double> generalized(n_loads);
  bulk.S_cl().Tvmult(generalized, x);
  bulk.S_ll().vmult_add(generalized, lambda);

  // Cohesive part: B^T W T, and its share on prescribed dofs.
  std::vector<double> cohesive_load(n_loads, 0.);
  for (unsigned int p = 0; p < n_points; ++p)
    for (unsigned int j = 0; j < n_fd; ++j)
      {
        const DofSource &source = unknowns.source(p, j);
        double           value  = 0.;
        for (unsigned int d = 0; d < dim; ++d)
          value += unknowns.basis(p, j)[d] * tractions[p * dim + d];
        value *= unknowns.weight(p);
        if (source.slot >= 0)
          r[source.slot] += value;
        else
          cohesive_load[source.load] += source.value * value;
      }

  scale           = 0.;
  double external = 0.;
  for (unsigned int k = 0; k < n_loads; ++k)
    if (dg.is_displacement_load(k))
      {
        conjugates[k] = generalized[k] + cohesive_load[k];
        scale += conjugates[k] * conjugates[k];
      }
    else
      {
        conjugates[k] = -generalized[k];
        external += std::abs(loads[k]) * dg.traction_load(k).l2_norm();
      }
  scale = std::sqrt(scale) + external;

  // As in SparseSystem: 0.5 u . K u = 0.5 (x . R + sum_k lambda_k conj_k - u . f_coh),
  // the interior being in equilibrium exactly.
  energy = x * r - dg.interface().traction_work(comm);
  for (unsigned int k = 0; k < n_loads; ++k)
    energy += loads[k] * conjugates[k];
  energy *= 0.5;
  floor = 100. * std::numeric_limits<double>::epsilon() * S_norm * x.linfty_norm();

  if (!with_tangent)
    return;

  woodbury.factorize(tangents);

  // dR/dlambda_k = S_cl e_k + B^T W D B_g e_k; d conj_k / dlambda_k = S_ll + B_g^T W D B_g.
  for (unsigned int k = 0; k < n_loads; ++k)
    {
      for (unsigned int i = 0; i < n_c; ++i)
        q[k][i] = bulk.S_cl()(i, k);
      for (unsigned int j = 0; j < n_loads; ++j)
        lift_stiffness[j][k] = bulk.S_ll()(j, k);
      for (unsigned int p = 0; p < n_points; ++p)
        {
          dealii::Tensor<1, dim> jump_rate, force_rate;
          for (unsigned int d = 0; d < dim; ++d)
            jump_rate[d] = B_g(p * dim + d, k);
          if (jump_rate.norm() == 0.)
            continue;
          for (unsigned int a = 0; a < dim; ++a)
            for (unsigned int b = 0; b < dim; ++b)
              force_rate[a] +=
                  unknowns.weight(p) * tangents[(p * dim + a) * dim + b] * jump_rate[b];
          for (unsigned int j = 0; j < n_loads; ++j)
            for (unsigned int d = 0; d < dim; ++d)
              lift_stiffness[j][k] += B_g(p * dim + d, j) * force_rate[d];
          for (unsigned int j = 0; j < n_fd; ++j)
            {
              const DofSource &source = unknowns.source(p, j);
              if (source.slot >= 0)
                q[k][source.slot] += unknowns.basis(p, j) * force_rate;
            }
        }
    }
}

template <int dim>
bool
CondensedSystem<dim>::solve(const VectorType &rhs, VectorType &solution)
{
  woodbury.solve(rhs, solution);
  return true;
}

template <int dim>
const dealii::TrilinosWrappers::MPI::Vector &
CondensedSystem<dim>::displacement()
{
  bulk.reconstruct(x_last, loads_last, u_ghosted);
  return u_ghosted;
}

template <int dim>
void
CondensedSystem<dim>::initialize_vector(VectorType &vector) const
{
  vector.reinit(unknowns.size());
}

template <int dim>
void
CondensedSystem<dim>::conjugate_derivatives(const unsigned int   load,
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
      // conj = f_k . u = -(S_lc x + S_ll lambda)_k.
      gradient.reinit(unknowns.size());
      for (unsigned int i = 0; i < unknowns.size(); ++i)
        gradient[i] = -bulk.S_cl()(i, load);
      d_loads.resize(n_loads);
      for (unsigned int j = 0; j < n_loads; ++j)
        d_loads[j] = -bulk.S_ll()(load, j);
    }
}

template <int dim>
void
CondensedSystem<dim>::jump_functional(const unsigned int            point,
                                      const dealii::Tensor<1, dim> &direction,
                                      VectorType                   &a,
                                      std::vector<double>          &b) const
{
  a.reinit(unknowns.size());
  b.assign(n_loads, 0.);
  add_jump(point, direction, a, b);
}

template <int dim>
void
CondensedSystem<dim>::add_jump(const unsigned int            point,
                               const dealii::Tensor<1, dim> &weight,
                               VectorType                   &a,
                               std::vector<double>          &b) const
{
  for (unsigned int j = 0; j < unknowns.dofs_per_face(); ++j)
    {
      const DofSource &source = unknowns.source(point, j);
      const double     value  = unknowns.basis(point, j) * weight;
      if (source.slot >= 0)
        a[source.slot] += value;
      else
        b[source.load] += value * source.value;
    }
}

template <int dim>
void
CondensedSystem<dim>::dissipation_functional(VectorType &a, std::vector<double> &b) const
{
  std::vector<dealii::Tensor<1, dim>> local;
  dg.interface().dissipation_gradients(local);
  std::vector<double> flat(local.size() * dim);
  for (unsigned int p = 0; p < local.size(); ++p)
    for (unsigned int d = 0; d < dim; ++d)
      flat[p * dim + d] = local[p][d];
  const std::vector<double> gradients = unknowns.all_points(flat, dim);
  a.reinit(unknowns.size());
  b.assign(n_loads, 0.);
  for (unsigned int point = 0; point < unknowns.n_points(); ++point)
    {
      dealii::Tensor<1, dim> gradient;
      for (unsigned int d = 0; d < dim; ++d)
        gradient[d] = gradients[point * dim + d];
      add_jump(point, gradient, a, b);
    }
}

template <int dim>
void
CondensedSystem<dim>::measure_functional(const unsigned int   measure,
                                         VectorType          &a,
                                         std::vector<double> &b) const
{
  a.reinit(unknowns.size());
  for (unsigned int i = 0; i < unknowns.size(); ++i)
    a[i] = -bulk.S_mc()(measure, i);
  b.resize(n_loads);
  for (unsigned int k = 0; k < n_loads; ++k)
    b[k] = bulk.measure_prescribed()(measure, k) - bulk.S_ml()(measure, k);
}

template <int dim>
DGModel<dim> &
CondensedSystem<dim>::model()
{
  return dg;
}

template class CondensedSystem<2>;
template class CondensedSystem<3>;
} // namespace ljcz
