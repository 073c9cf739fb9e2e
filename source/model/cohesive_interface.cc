#include <ljcz/model/cohesive_interface.h>

#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_interface_values.h>

#include <cmath>

namespace ljcz
{
namespace
{
/// Rows: the normal, then the tangent(s) of the local frame.
template <int dim>
dealii::Tensor<2, dim>
local_frame(const dealii::Tensor<1, dim> &normal)
{
  dealii::Tensor<2, dim> frame;
  frame[0] = normal;
  if constexpr (dim == 2)
    {
      frame[1][0] = -normal[1];
      frame[1][1] = normal[0];
    }
  else
    {
      // Cross with the axis least aligned with the normal: never degenerate.
      unsigned int axis = 0;
      for (unsigned int d = 1; d < dim; ++d)
        if (std::abs(normal[d]) < std::abs(normal[axis]))
          axis = d;
      dealii::Tensor<1, dim> e;
      e[axis]                   = 1.;
      dealii::Tensor<1, dim> t1 = dealii::cross_product_3d(normal, e);
      t1 /= t1.norm();
      frame[1] = t1;
      frame[2] = dealii::cross_product_3d(normal, t1);
    }
  return frame;
}
} // namespace

template <int dim>
void
CohesiveInterface<dim>::initialize(
    const dealii::Mapping<dim>                                        &mapping,
    const dealii::FiniteElement<dim>                                  &fe,
    const dealii::Quadrature<dim - 1>                                 &quadrature,
    const std::vector<FaceReference<dim>>                             &faces,
    std::vector<std::shared_ptr<const CohesiveLaws::CohesiveLaw<dim>>> laws_,
    const std::vector<unsigned int>                                   &face_laws)
{
  laws = std::move(laws_);
  face_law.clear();
  for (unsigned int face = 0; face < faces.size(); ++face)
    face_law.push_back(laws[face_laws.empty() ? 0 : face_laws[face]].get());
  n_q = quadrature.size();
  face_dofs.clear();
  vertices.clear();
  face_cells.clear();
  basis.clear();
  weights.clear();
  locations.clear();

  dealii::FEInterfaceValues<dim> fiv(mapping,
                                     fe,
                                     quadrature,
                                     dealii::update_values | dealii::update_JxW_values |
                                         dealii::update_normal_vectors |
                                         dealii::update_quadrature_points);
  n_fd = 0;
  for (const FaceReference<dim> &face : faces)
    {
      face.reinit(fiv);
      const auto interface_dofs = fiv.get_interface_dof_indices();

      std::vector<dealii::types::global_dof_index>     kept;
      std::vector<std::vector<dealii::Tensor<1, dim>>> kept_basis(n_q);
      for (unsigned int i = 0; i < fiv.n_current_interface_dofs(); ++i)
        {
          // DG: each interface dof lives on exactly one of the two cells.
          const auto         local_dofs = fiv.interface_dof_to_dof_indices(i);
          const unsigned int local      = local_dofs[0] != dealii::numbers::invalid_unsigned_int
                                              ? local_dofs[0]
                                              : local_dofs[1];
          const unsigned int component  = fe.system_to_component_index(local).first;
          bool               on_face    = false;
          for (unsigned int q = 0; q < n_q; ++q)
            on_face |= std::abs(fiv.jump_in_shape_values(i, q, component)) > 1e-12;
          if (!on_face)
            continue;
          kept.push_back(interface_dofs[i]);
          for (unsigned int q = 0; q < n_q; ++q)
            {
              const dealii::Tensor<2, dim> frame = local_frame(fiv.normal(q));
              // jump_in_shape_values is cell 0 minus cell 1: the opening needs the opposite.
              const double           value = -fiv.jump_in_shape_values(i, q, component);
              dealii::Tensor<1, dim> b;
              for (unsigned int k = 0; k < dim; ++k)
                b[k] = value * frame[k][component];
              kept_basis[q].push_back(b);
            }
        }
      AssertThrow(n_fd == 0 || kept.size() == n_fd,
                  dealii::ExcMessage("internal: cohesive faces with different numbers of dofs"));
      n_fd = kept.size();
      face_dofs.push_back(kept);
      for (unsigned int q = 0; q < n_q; ++q)
        {
          basis.insert(basis.end(), kept_basis[q].begin(), kept_basis[q].end());
          weights.push_back(fiv.get_JxW_values()[q]);
          locations.push_back(fiv.get_quadrature_points()[q]);
        }

      std::vector<dealii::Point<dim>> corners;
      for (const unsigned int v : face.cell->face(face.face_no)->vertex_indices())
        corners.push_back(face.cell->face(face.face_no)->vertex(v));
      vertices.push_back(corners);
      face_cells.push_back({{face.cell->active_cell_index(), face.neighbor->active_cell_index()}});
    }

  committed.assign(weights.size(), PointState());
  previous = committed;
  trial    = committed;
  stored.assign(weights.size(), 0.);
  damage.assign(weights.size(), 0.);
  jumps.assign(weights.size(), dealii::Tensor<1, dim>());
  committed_jumps = jumps;
  reference_jumps = jumps;
  tractions.assign(weights.size(), dealii::Tensor<1, dim>());
  tangents.assign(weights.size(), dealii::Tensor<2, dim>());
  selected.assign(weights.size(), 0);
  held = selected;
  local_values.resize(n_fd);
  local_residual.reinit(n_fd);
  local_tangent.reinit(n_fd, n_fd);
}

template <int dim>
void
CohesiveInterface<dim>::commit()
{
  // A swap and a copy, as cheap as the copy alone.
  previous.swap(committed);
  committed       = trial;
  committed_jumps = jumps;
}

template <int dim>
void
CohesiveInterface<dim>::set_reference_jumps()
{
  reference_jumps = committed_jumps;
}

template <int dim>
void
CohesiveInterface<dim>::reset_trial()
{
  trial = committed;
}

template <int dim>
double
CohesiveInterface<dim>::dissipation_nearest(const dealii::Point<dim> &location,
                                            MPI_Comm                  communicator) const
{
  double nearest = std::numeric_limits<double>::max();
  for (const auto &x : locations)
    nearest = std::min(nearest, x.distance(location));
  nearest    = dealii::Utilities::MPI::min(nearest, communicator);
  double sum = 0., count = 0.;
  for (unsigned int p = 0; p < locations.size(); ++p)
    if (locations[p].distance(location) <= nearest * (1. + 1e-9) + 1e-15)
      {
        sum += trial[p].dissipation_cohesive;
        count += 1.;
      }
  return dealii::Utilities::MPI::sum(sum, communicator) /
         std::max(1., dealii::Utilities::MPI::sum(count, communicator));
}

template <int dim>
double
CohesiveInterface<dim>::traction_work(MPI_Comm communicator) const
{
  double work = 0.;
  for (unsigned int p = 0; p < weights.size(); ++p)
    work += weights[p] * (tractions[p] * jumps[p]);
  return dealii::Utilities::MPI::sum(work, communicator);
}

template <int dim>
void
CohesiveInterface<dim>::dissipating_points(std::vector<bool> &flags) const
{
  flags.resize(weights.size());
  for (unsigned int p = 0; p < weights.size(); ++p)
    flags[p] = trial[p].dissipation_cohesive > committed[p].dissipation_cohesive;
}

template <int dim>
unsigned int
CohesiveInterface<dim>::points_off_their_branches(MPI_Comm communicator) const
{
  return dealii::Utilities::MPI::sum(off_branches, communicator);
}

template <int dim>
bool
CohesiveInterface<dim>::advances(MPI_Comm communicator) const
{
  bool advanced = false;
  for (unsigned int p = 0; p < weights.size() && !advanced; ++p)
    advanced = face_law[p / n_q]->advances(committed[p], trial[p]);
  return dealii::Utilities::MPI::logical_or(advanced, communicator);
}

template <int dim>
typename CohesiveInterface<dim>::PeakCrossing
CohesiveInterface<dim>::peak_crossing(const double aim, MPI_Comm communicator) const
{
  const auto progress = [](const CohesiveLaws::LawFigures &law,
                           const dealii::Tensor<1, dim>   &jump) {
    double slip = 0.;
    for (unsigned int d = 1; d < dim; ++d)
      slip += jump[d] * jump[d];
    const double normal = std::max(jump[0], 0.) / law.peak_opening;
    return std::sqrt(normal * normal + slip / (law.peak_slip * law.peak_slip));
  };
  PeakCrossing crossing;
  for (unsigned int p = 0; p < weights.size(); ++p)
    {
      if (committed[p].broken)
        continue;
      const CohesiveLaws::LawFigures &law = face_law[p / n_q]->figures();
      const double before = progress(law, committed_jumps[p]), after = progress(law, jumps[p]);
      if (before < 1. && after > 1.)
        {
          crossing.overshoot = std::max(crossing.overshoot, after - 1.);
          crossing.aimed_fraction =
              std::min(crossing.aimed_fraction, (aim - before) / (after - before));
        }
    }
  crossing.overshoot      = dealii::Utilities::MPI::max(crossing.overshoot, communicator);
  crossing.aimed_fraction = dealii::Utilities::MPI::min(crossing.aimed_fraction, communicator);
  return crossing;
}

template <int dim>
double
CohesiveInterface<dim>::dissipation_since_commit(MPI_Comm communicator) const
{
  double local = 0.;
  for (unsigned int p = 0; p < weights.size(); ++p)
    local += weights[p] * (trial[p].dissipation_cohesive + trial[p].dissipation_friction -
                           committed[p].dissipation_cohesive - committed[p].dissipation_friction);
  return dealii::Utilities::MPI::sum(local, communicator);
}

template <int dim>
void
CohesiveInterface<dim>::dissipation_gradients(std::vector<dealii::Tensor<1, dim>> &gradients) const
{
  constexpr double relative_step = 1e-6;
  gradients.resize(weights.size());
  PointState perturbed;
  Response   response;
  for (unsigned int p = 0; p < weights.size(); ++p)
    {
      const CohesiveLaws::CohesiveLaw<dim> &law = *face_law[p / n_q];
      const double dissipated = trial[p].dissipation_cohesive + trial[p].dissipation_friction;
      for (unsigned int d = 0; d < dim; ++d)
        {
          const double           scale = d == 0 || !(law.figures().peak_slip > 0.)
                                             ? law.figures().peak_opening
                                             : law.figures().peak_slip;
          const double           step = (jumps[p][d] < 0. ? -relative_step : relative_step) * scale;
          dealii::Tensor<1, dim> jump = jumps[p];
          jump[d] += step;
          law.evaluate(jump, committed[p], perturbed, response);
          gradients[p][d] =
              weights[p] *
              (perturbed.dissipation_cohesive + perturbed.dissipation_friction - dissipated) / step;
        }
    }
}

template <int dim>
InterfaceTotals
CohesiveInterface<dim>::totals(MPI_Comm communicator) const
{
  InterfaceTotals local;
  for (unsigned int p = 0; p < weights.size(); ++p)
    {
      const double w = weights[p];
      local.area += w;
      local.broken_area += trial[p].broken ? w : 0.;
      local.stored_energy += w * stored[p];
      local.dissipation_cohesive += w * trial[p].dissipation_cohesive;
      local.dissipation_friction += w * trial[p].dissipation_friction;
    }
  std::array<double, 5> values = {{local.area,
                                   local.broken_area,
                                   local.stored_energy,
                                   local.dissipation_cohesive,
                                   local.dissipation_friction}};
  dealii::Utilities::MPI::sum(dealii::ArrayView<const double>(values.data(), values.size()),
                              communicator,
                              dealii::ArrayView<double>(values.data(), values.size()));
  return {values[0], values[1], values[2], values[3], values[4]};
}

template <int dim>
void
CohesiveInterface<dim>::set_first_global_point(const unsigned int offset)
{
  global_offset = offset;
}

template <int dim>
typename CohesiveInterface<dim>::ControlPoint
CohesiveInterface<dim>::largest_jump(const bool slip, MPI_Comm communicator) const
{
  // Measured from the reference and at the committed state: the jump a stage has
  // produced, whatever the stages before left (compression makes the interface slip
  // by Poisson's effect, either way), and not a failed trial's.
  const auto change = [this, slip](const unsigned int p) {
    dealii::Tensor<1, dim> jump = committed_jumps[p] - reference_jumps[p];
    if (slip)
      jump[0] = 0.;
    else
      for (unsigned int d = 1; d < dim; ++d)
        jump[d] = 0.;
    return jump;
  };
  const auto measure = [slip](const dealii::Tensor<1, dim> &jump) {
    return slip ? jump.norm() : jump[0];
  };
  double       largest = -std::numeric_limits<double>::max();
  unsigned int where   = dealii::numbers::invalid_unsigned_int;
  for (unsigned int p = 0; p < weights.size(); ++p)
    if (!committed[p].broken && measure(change(p)) > largest)
      {
        largest = measure(change(p));
        where   = global_offset + p;
      }
  ControlPoint result;
  result.since_reference = dealii::Utilities::MPI::max(largest, communicator);
  // Ties (a uniform interface): the lowest global number wins, on every rank alike.
  result.point = dealii::Utilities::MPI::min(
      largest == result.since_reference ? where : dealii::numbers::invalid_unsigned_int,
      communicator);
  if (result.point == dealii::numbers::invalid_unsigned_int)
    return result;
  if (result.point >= global_offset && result.point < global_offset + weights.size())
    {
      const unsigned int p = result.point - global_offset;
      if (!slip || change(p).norm() == 0.)
        result.direction[slip ? 1 : 0] = 1.;
      else
        result.direction = change(p) / change(p).norm();
    }
  for (unsigned int d = 0; d < dim; ++d)
    result.direction[d] = dealii::Utilities::MPI::sum(result.direction[d], communicator);
  return result;
}

template class CohesiveInterface<2>;
template class CohesiveInterface<3>;
} // namespace ljcz
