#include <ljcz/model/lumped_mass.h>

#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/reference_cell.h>

#include <vector>

namespace ljcz
{
template <int dim>
void
assemble_lumped_mass(const DGModel<dim>                &model,
                     const double                       density,
                     typename DGModel<dim>::VectorType &mass)
{
  const dealii::FiniteElement<dim> &fe = model.finite_element();
  // Exact for the consistent mass of affine cells, quadrilateral or simplex.
  dealii::FEValues<dim> fe_values(
      model.mapping(),
      fe,
      fe.reference_cell().template get_gauss_type_quadrature<dim>(fe.degree + 2),
      dealii::update_values | dealii::update_JxW_values);
  const unsigned int                           n_dofs = fe.n_dofs_per_cell();
  std::vector<double>                          diagonal(n_dofs);
  std::vector<double>                          diagonal_sum(dim);
  std::vector<dealii::types::global_dof_index> dofs(n_dofs);

  model.initialize_vector(mass);
  for (const auto &cell : model.dof_handler().active_cell_iterators())
    if (cell->is_locally_owned())
      {
        fe_values.reinit(cell);
        double cell_mass = 0.;
        for (const unsigned int q : fe_values.quadrature_point_indices())
          cell_mass += density * fe_values.JxW(q);
        std::fill(diagonal.begin(), diagonal.end(), 0.);
        std::fill(diagonal_sum.begin(), diagonal_sum.end(), 0.);
        for (unsigned int i = 0; i < n_dofs; ++i)
          {
            const unsigned int component = fe.system_to_component_index(i).first;
            for (const unsigned int q : fe_values.quadrature_point_indices())
              {
                const double phi = fe_values.shape_value_component(i, q, component);
                diagonal[i] += density * phi * phi * fe_values.JxW(q);
              }
            diagonal_sum[component] += diagonal[i];
          }
        cell->get_dof_indices(dofs);
        for (unsigned int i = 0; i < n_dofs; ++i)
          {
            const unsigned int component = fe.system_to_component_index(i).first;
            mass[dofs[i]]                = diagonal[i] * cell_mass / diagonal_sum[component];
          }
      }
  mass.compress(dealii::VectorOperation::insert);
}

template void
assemble_lumped_mass<2>(const DGModel<2> &, double, DGModel<2>::VectorType &);
template void
assemble_lumped_mass<3>(const DGModel<3> &, double, DGModel<3>::VectorType &);
} // namespace ljcz
