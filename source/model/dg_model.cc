#include <ljcz/base/matrix_rows.h>
#include <ljcz/base/parameter_checks.h>
#include <ljcz/base/translation_kernel.h>
#include <ljcz/model/dg_model.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/fully_distributed_tria.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/fe/fe_interface_values.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria_description.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>

#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <string>

namespace ljcz
{
void
DiscretizationParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  prm.enter_subsection("Discretization");
  prm.declare_entry("Polynomial degree",
                    "1",
                    dealii::Patterns::Integer(1, 4),
                    "Degree p of the discontinuous displacement, FE_DGQ(p) on quadrilaterals and "
                    "hexahedra, FE_SimplexDGP(p) on triangles and tetrahedra [-]; range 1..4 "
                    "(1..2 on simplices).");
  prm.declare_entry("Penalty factor",
                    "10",
                    dealii::Patterns::Double(0.),
                    "eta of the bonded (SIPG) faces: penalty = eta (lambda + 2 mu) p (p + 1) / h, "
                    "with h the cell extent normal to the face [-]; range > 0, about 4 or more "
                    "for coercivity. Larger values bond more tightly but condition worse.");
  prm.declare_entry("Interface quadrature",
                    "lobatto",
                    dealii::Patterns::Selection("lobatto|gauss"),
                    "Quadrature of the cohesive faces, p + 1 points per direction: 'lobatto' "
                    "puts them at the nodes (lumped springs as in CDEM, no traction "
                    "oscillations with stiff interfaces; on the triangles of tetrahedra the "
                    "vertex rule, p = 1 only), 'gauss' is the exact-integration choice "
                    "(Gauss-simplex points on triangles).");
  prm.leave_subsection();
}

void
DiscretizationParameters::parse_parameters(dealii::ParameterHandler &prm)
{
  prm.enter_subsection("Discretization");
  degree  = prm.get_integer("Polynomial degree");
  penalty = prm.get_double("Penalty factor");
  lobatto = prm.get("Interface quadrature") == "lobatto";
  prm.leave_subsection();
  check_entry(penalty > 0., "Discretization/Penalty factor", penalty, "> 0");
}

template <int dim>
DGModel<dim>::DGModel(MPI_Comm                                              communicator,
                      const ElasticMaterial                                &material,
                      std::shared_ptr<const CohesiveLaws::CohesiveLaw<dim>> law,
                      const DiscretizationParameters                       &parameters)
    : mpi_communicator(communicator), elastic(material), law(law), parameters(parameters),
      mesh(std::make_unique<dealii::parallel::distributed::Triangulation<dim>>(communicator))
{
}

template <int dim>
dealii::parallel::distributed::Triangulation<dim> &
DGModel<dim>::triangulation()
{
  auto *distributed = dynamic_cast<dealii::parallel::distributed::Triangulation<dim> *>(mesh.get());
  AssertThrow(distributed != nullptr,
              dealii::ExcMessage("internal: the mesh of simplices is not a distributed one"));
  return *distributed;
}

template <int dim>
void
DGModel<dim>::set_mesh(const dealii::Triangulation<dim> &serial)
{
  if (serial.all_reference_cells_are_hyper_cube())
    {
      triangulation().copy_triangulation(serial);
      return;
    }
  AssertThrow(serial.all_reference_cells_are_simplex(),
              dealii::ExcMessage("internal: a mesh of mixed cell types"));
  // Every rank holds the whole mesh here; each keeps its part (METIS) and a ghost layer.
  dealii::Triangulation<dim> partitioned;
  partitioned.copy_triangulation(serial);
  dealii::GridTools::partition_triangulation(
      dealii::Utilities::MPI::n_mpi_processes(mpi_communicator), partitioned);
  auto simplices =
      std::make_unique<dealii::parallel::fullydistributed::Triangulation<dim>>(mpi_communicator);
  simplices->create_triangulation(
      dealii::TriangulationDescription::Utilities::create_description_from_triangulation(
          partitioned, mpi_communicator));
  mesh = std::move(simplices);
}

template <int dim>
void
DGModel<dim>::choose_element()
{
  const unsigned int n_q = parameters.degree + 1;
  if (mesh->all_reference_cells_are_hyper_cube())
    {
      fe = std::make_unique<dealii::FESystem<dim>>(dealii::FE_DGQ<dim>(parameters.degree), dim);
      cell_mapping    = std::make_unique<dealii::MappingQ<dim>>(1);
      cell_quadrature = std::make_unique<dealii::QGauss<dim>>(n_q);
      face_quadrature = std::make_unique<dealii::QGauss<dim - 1>>(n_q);
      interface_quadrature =
          parameters.lobatto
              ? std::make_unique<dealii::Quadrature<dim - 1>>(dealii::QGaussLobatto<dim - 1>(n_q))
              : std::make_unique<dealii::Quadrature<dim - 1>>(dealii::QGauss<dim - 1>(n_q));
      return;
    }
  AssertThrow(mesh->all_reference_cells_are_simplex(),
              dealii::ExcMessage("internal: a mesh of mixed cell types"));
  check_entry(parameters.degree <= 2,
              "Discretization/Polynomial degree",
              parameters.degree,
              "1 or 2 on triangles and tetrahedra (FE_SimplexDGP)");
  check_entry(!parameters.lobatto || dim == 2 || parameters.degree == 1,
              "Discretization/Interface quadrature",
              "lobatto",
              "gauss with Polynomial degree 2 on tetrahedra (the vertex rule of their "
              "triangular faces lumps p = 1 only)");
  fe = std::make_unique<dealii::FESystem<dim>>(dealii::FE_SimplexDGP<dim>(parameters.degree), dim);
  cell_mapping    = std::make_unique<dealii::MappingFE<dim>>(dealii::FE_SimplexP<dim>(1));
  cell_quadrature = std::make_unique<dealii::QGaussSimplex<dim>>(n_q);
  // The faces of triangles are lines (Gauss, Gauss-Lobatto); those of tetrahedra
  // triangles (Gauss-simplex, or the vertex rule: the nodes of p = 1).
  if constexpr (dim == 2)
    {
      face_quadrature = std::make_unique<dealii::QGauss<1>>(n_q);
      interface_quadrature =
          parameters.lobatto
              ? std::make_unique<dealii::Quadrature<1>>(dealii::QGaussLobatto<1>(n_q))
              : std::make_unique<dealii::Quadrature<1>>(dealii::QGauss<1>(n_q));
    }
  else
    {
      face_quadrature = std::make_unique<dealii::QGaussSimplex<dim - 1>>(n_q);
      if (parameters.lobatto)
        {
          const dealii::ReferenceCell         triangle = dealii::ReferenceCells::Triangle;
          std::vector<dealii::Point<dim - 1>> vertices;
          for (const unsigned int v : triangle.vertex_indices())
            vertices.push_back(triangle.template vertex<dim - 1>(v));
          interface_quadrature = std::make_unique<dealii::Quadrature<dim - 1>>(
              vertices, std::vector<double>(vertices.size(), triangle.volume() / vertices.size()));
        }
      else
        interface_quadrature = std::make_unique<dealii::QGaussSimplex<dim - 1>>(n_q);
    }
}

template <int dim>
void
DGModel<dim>::setup(const ModelDescription<dim> &description)
{
  model = description;
  AssertThrow(model.is_cohesive, dealii::ExcMessage("internal: the scene set no cohesive faces"));
  choose_element();
  distribute_dofs();
  find_faces();
  assemble_bulk_matrix();
  locate_constrained_dofs();
  assemble_traction_loads();
  assemble_measures();

  std::vector<std::shared_ptr<const CohesiveLaws::CohesiveLaw<dim>>> laws = {law};
  laws.insert(laws.end(), model.other_laws.begin(), model.other_laws.end());
  std::vector<unsigned int> face_laws;
  if (model.law_of)
    for (const FaceReference<dim> &face : cohesive_faces)
      {
        const typename dealii::Triangulation<dim>::active_cell_iterator cell(face.cell);
        face_laws.push_back(model.law_of(cell, face.face_no));
        AssertThrow(face_laws.back() < laws.size(),
                    dealii::ExcMessage("internal: a cohesive face of an undeclared law"));
      }
  cohesive.initialize(*cell_mapping, *fe, *interface_quadrature, cohesive_faces, laws, face_laws);
  const unsigned int n_points = cohesive.n_points();
  unsigned int       offset   = 0;
  MPI_Exscan(&n_points, &offset, 1, MPI_UNSIGNED, MPI_SUM, mpi_communicator);
  cohesive.set_first_global_point(
      dealii::Utilities::MPI::this_mpi_process(mpi_communicator) == 0 ? 0 : offset);
}

template <int dim>
void
DGModel<dim>::distribute_dofs()
{
  dofs.reinit(*mesh);
  dofs.distribute_dofs(*fe);
  owned = dofs.locally_owned_dofs();
  dealii::DoFTools::extract_locally_relevant_dofs(dofs, relevant);
}

template <int dim>
void
DGModel<dim>::find_faces()
{
  cohesive_faces.clear();
  bonded_faces.clear();
  for (const auto &cell : dofs.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      for (const unsigned int f : cell->face_indices())
        {
          if (cell->at_boundary(f))
            continue;
          AssertThrow(!cell->neighbor_is_coarser(f) && !cell->neighbor(f)->has_children(),
                      dealii::ExcMessage("meshes with hanging nodes are not supported"));
          const auto neighbor = cell->neighbor(f);
          // Each face is assembled once: by the lower cell id between own
          // cells, by the lower rank across a partition boundary.
          const bool mine = neighbor->is_locally_owned()
                                ? cell->id() < neighbor->id()
                                : cell->subdomain_id() < neighbor->subdomain_id();
          if (!mine)
            continue;
          const FaceReference<dim> face{cell, f, neighbor, cell->neighbor_of_neighbor(f)};
          const typename dealii::Triangulation<dim>::active_cell_iterator tria_cell(cell);
          (model.is_cohesive(tria_cell, f) ? cohesive_faces : bonded_faces).push_back(face);
        }
    }
}

template <int dim>
void
DGModel<dim>::assemble_bulk_matrix()
{
  dealii::DynamicSparsityPattern dsp(relevant);
  dealii::DoFTools::make_flux_sparsity_pattern(dofs, dsp);
  dealii::SparsityTools::distribute_sparsity_pattern(dsp, owned, mpi_communicator, relevant);
  bulk.reinit(owned, owned, dsp, mpi_communicator);

  const dealii::FEValuesExtractors::Vector displacement(0);
  // The mean of the two cells' stresses (each of its own material) on a bonded face.
  const auto stress = [](const ElasticMaterial &material, const dealii::Tensor<2, dim> &gradient) {
    const dealii::Tensor<2, dim> strain = 0.5 * (gradient + dealii::transpose(gradient));
    return material.lambda() * dealii::trace(strain) * dealii::unit_symmetric_tensor<dim>() +
           2. * material.mu() * strain;
  };

  dealii::FEValues<dim> fe_values(
      *cell_mapping, *fe, *cell_quadrature, dealii::update_gradients | dealii::update_JxW_values);
  const unsigned int                           n_cell_dofs = fe->n_dofs_per_cell();
  dealii::FullMatrix<double>                   cell_matrix(n_cell_dofs, n_cell_dofs);
  std::vector<dealii::types::global_dof_index> cell_dofs(n_cell_dofs);
  std::vector<dealii::SymmetricTensor<2, dim>> strains(n_cell_dofs);
  std::vector<double>                          divergences(n_cell_dofs);

  for (const auto &cell : dofs.active_cell_iterators())
    if (cell->is_locally_owned())
      {
        fe_values.reinit(cell);
        cell_matrix                     = 0.;
        const ElasticMaterial &material = this->material(cell->material_id());
        const double           lambda = material.lambda(), mu = material.mu();
        for (const unsigned int q : fe_values.quadrature_point_indices())
          {
            for (unsigned int i = 0; i < n_cell_dofs; ++i)
              {
                strains[i]     = fe_values[displacement].symmetric_gradient(i, q);
                divergences[i] = fe_values[displacement].divergence(i, q);
              }
            const double JxW = fe_values.JxW(q);
            for (unsigned int i = 0; i < n_cell_dofs; ++i)
              for (unsigned int j = 0; j < n_cell_dofs; ++j)
                cell_matrix(i, j) +=
                    (lambda * divergences[i] * divergences[j] + 2. * mu * strains[i] * strains[j]) *
                    JxW;
          }
        cell->get_dof_indices(cell_dofs);
        bulk.add(cell_dofs, cell_matrix);
      }

  // Bonded faces: symmetric interior penalty.
  dealii::FEInterfaceValues<dim>      fiv(*cell_mapping,
                                     *fe,
                                     *face_quadrature,
                                     dealii::update_values | dealii::update_gradients |
                                         dealii::update_JxW_values | dealii::update_normal_vectors);
  const double                        p = parameters.degree;
  dealii::FullMatrix<double>          face_matrix;
  std::vector<dealii::Tensor<1, dim>> jumps, tractions;
  for (const FaceReference<dim> &face : bonded_faces)
    {
      face.reinit(fiv);
      const unsigned int n = fiv.n_current_interface_dofs();
      face_matrix.reinit(n, n);
      jumps.resize(n);
      tractions.resize(n);
      const ElasticMaterial &first        = material(face.cell->material_id());
      const ElasticMaterial &second       = material(face.neighbor->material_id());
      const double           face_measure = face.cell->face(face.face_no)->measure();
      const double h     = std::min(face.cell->measure(), face.neighbor->measure()) / face_measure;
      const double gamma = parameters.penalty *
                           std::max(first.p_wave_modulus(), second.p_wave_modulus()) * p *
                           (p + 1.) / h;
      const auto &first_side  = fiv.get_fe_face_values(0);
      const auto &second_side = fiv.get_fe_face_values(1);
      for (const unsigned int q : fiv.quadrature_point_indices())
        {
          const dealii::Tensor<1, dim> &normal = fiv.normal(q);
          for (unsigned int i = 0; i < n; ++i)
            {
              jumps[i] = fiv[displacement].jump_in_values(i, q);
              // {sigma} n: each side's stress of its own material (the mean of the two
              // when they are alike: deal.II's average_of_gradients).
              const auto             local = fiv.interface_dof_to_dof_indices(i);
              dealii::Tensor<2, dim> gradient_first, gradient_second;
              if (local[0] != dealii::numbers::invalid_unsigned_int)
                gradient_first = first_side[displacement].gradient(local[0], q);
              if (local[1] != dealii::numbers::invalid_unsigned_int)
                gradient_second = second_side[displacement].gradient(local[1], q);
              tractions[i] =
                  0.5 * (stress(first, gradient_first) + stress(second, gradient_second)) * normal;
            }
          const double JxW = fiv.JxW(q);
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < n; ++j)
              face_matrix(i, j) += (-tractions[j] * jumps[i] - tractions[i] * jumps[j] +
                                    gamma * jumps[i] * jumps[j]) *
                                   JxW;
        }
      bulk.add(fiv.get_interface_dof_indices(), face_matrix);
    }
  bulk.compress(dealii::VectorOperation::add);
  restore_translation_kernel();
}

template <int dim>
void
DGModel<dim>::restore_translation_kernel()
{
  // See closing_diagonal() (on the 128 x 256 peer bar the spurious stiffness was 2e-10
  // of reaction per unit displacement). On a grid of 2^-53 of the largest row sum of
  // magnitudes every partial row sum is exact, so the diagonal closes each component
  // block's row sum to exactly zero; the grid moves no entry by more than an ulp of that
  // largest row sum.
  std::vector<unsigned int>                    component(relevant.n_elements());
  std::vector<dealii::types::global_dof_index> cell_dofs(fe->n_dofs_per_cell());
  for (const auto &cell : dofs.active_cell_iterators())
    if (!cell->is_artificial())
      {
        cell->get_dof_indices(cell_dofs);
        for (unsigned int i = 0; i < cell_dofs.size(); ++i)
          component[relevant.index_within_set(cell_dofs[i])] =
              fe->system_to_component_index(i).first;
      }
  const auto component_of = [&](const dealii::types::global_dof_index index) {
    return component[relevant.index_within_set(index)];
  };

  int exponent = 0;
  std::frexp(bulk.linfty_norm(), &exponent);
  const double quantum = std::ldexp(1., exponent - 53);

  const Epetra_CrsMatrix                      &matrix = bulk.trilinos_matrix();
  std::vector<dealii::types::global_dof_index> columns;
  std::vector<double>                          values;
  for_each_owned_row(matrix,
                     [&](const dealii::types::global_dof_index row,
                         const int                             n_entries,
                         const double                         *row_values,
                         const int                            *row_columns) {
                       columns.resize(n_entries);
                       values.resize(n_entries);
                       unsigned int diagonal = n_entries;
                       for (int k = 0; k < n_entries; ++k)
                         {
                           columns[k] = matrix.ColMap().GID(row_columns[k]);
                           values[k]  = std::nearbyint(row_values[k] / quantum) * quantum;
                           if (columns[k] == row)
                             diagonal = k;
                         }
                       AssertThrow(diagonal < columns.size(), dealii::ExcInternalError());
                       values[diagonal] = closing_diagonal(
                           n_entries, 1., [&](const unsigned int k, double &value, double &weight) {
                             value  = values[k];
                             weight = k != diagonal && component_of(columns[k]) == component_of(row)
                                          ? 1.
                                          : 0.;
                           });
                       bulk.set(row, n_entries, columns.data(), values.data());
                     });
  bulk.compress(dealii::VectorOperation::insert);
}

template <int dim>
void
DGModel<dim>::locate_constrained_dofs()
{
  // A load factor is a displacement load unless it scales tractions; conditions that
  // hold dofs at zero do not depend on their load factor at all.
  displacement_load.assign(model.n_loads, true);
  for (const auto &condition : model.tractions)
    displacement_load[condition.load] = false;
  for (const auto &condition : model.dirichlet)
    {
      AssertThrow(condition.load < model.n_loads,
                  dealii::ExcMessage("internal: Dirichlet condition on an undeclared load"));
      AssertThrow(condition.displacement.norm() == 0. || displacement_load[condition.load],
                  dealii::ExcMessage("internal: a load factor scales both a traction and a "
                                     "prescribed displacement"));
    }

  // A support point is on face f of the reference cell when it lies in the face's plane.
  const std::vector<dealii::Point<dim>> &unit_points = fe->get_unit_support_points();
  const dealii::ReferenceCell            reference   = fe->reference_cell();
  const auto on_unit_face = [&](const dealii::Point<dim> &point, const unsigned int face) {
    const dealii::Tensor<1, dim> normal = reference.template unit_normal_vectors<dim>(face);
    const dealii::Point<dim>     corner =
        reference.template vertex<dim>(reference.face_to_cell_vertices(face, 0, 1));
    return std::abs((point - corner) * normal) < 1e-12 * normal.norm();
  };

  std::map<dealii::types::global_dof_index, ConstrainedDof> found;
  const auto constrain = [&](const dealii::types::global_dof_index index,
                             const unsigned int                    load,
                             const double                          value) {
    // A dof held at zero is held whatever the load factor: conditions agree if both
    // hold it, or both move it with the same load and value.
    const auto existing = found.find(index);
    if (existing != found.end())
      {
        const ConstrainedDof &other = existing->second;
        AssertThrow((other.value == 0. && value == 0.) ||
                        (other.load == load && other.value == value),
                    dealii::ExcMessage("two Dirichlet conditions prescribe different values at "
                                       "one point (check the boundary parts of the scene)"));
        return;
      }
    found[index] = {index, load, value};
  };

  std::vector<dealii::types::global_dof_index> cell_dofs(fe->n_dofs_per_cell());
  for (const auto &cell : dofs.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      cell->get_dof_indices(cell_dofs);
      for (const DirichletCondition<dim> &condition : model.dirichlet)
        for (unsigned int i = 0; i < fe->n_dofs_per_cell(); ++i)
          {
            const unsigned int component = fe->system_to_component_index(i).first;
            if (!condition.components[component])
              continue;
            bool applies = false;
            if (condition.points.empty())
              {
                for (const unsigned int f : cell->face_indices())
                  applies |= cell->at_boundary(f) &&
                             cell->face(f)->boundary_id() == condition.boundary_id &&
                             on_unit_face(unit_points[i], f);
              }
            else
              for (const unsigned int v : cell->vertex_indices())
                if (unit_points[i].distance(reference.template vertex<dim>(v)) < 1e-12)
                  for (const dealii::Point<dim> &point : condition.points)
                    applies |= cell->vertex(v).distance(point) < 1e-9 * cell->diameter();
            if (applies)
              constrain(cell_dofs[i], condition.load, condition.displacement[component]);
          }
    }

  constrained.clear();
  for (const auto &entry : found)
    constrained.push_back(entry.second);

  lifts.resize(model.n_loads);
  for (unsigned int load = 0; load < model.n_loads; ++load)
    {
      lifts[load].reinit(owned, mpi_communicator);
      for (const ConstrainedDof &dof : constrained)
        if (dof.load == load)
          lifts[load][dof.index] = dof.value;
      lifts[load].compress(dealii::VectorOperation::insert);
    }
}

template <int dim>
void
DGModel<dim>::assemble_traction_loads()
{
  tractions.resize(model.n_loads);
  for (auto &vector : tractions)
    vector.reinit(owned, mpi_communicator);
  loaded_areas.assign(model.n_loads, 0.);
  if (model.tractions.empty())
    return;

  const dealii::FEValuesExtractors::Vector displacement(0);
  dealii::FEFaceValues<dim>                fe_face(
      *cell_mapping, *fe, *face_quadrature, dealii::update_values | dealii::update_JxW_values);
  dealii::Vector<double>                       local(fe->n_dofs_per_cell());
  std::vector<dealii::types::global_dof_index> cell_dofs(fe->n_dofs_per_cell());
  for (const auto &cell : dofs.active_cell_iterators())
    if (cell->is_locally_owned())
      for (const unsigned int f : cell->face_indices())
        if (cell->at_boundary(f))
          for (const TractionCondition<dim> &condition : model.tractions)
            if (cell->face(f)->boundary_id() == condition.boundary_id)
              {
                fe_face.reinit(cell, f);
                local = 0.;
                for (const unsigned int q : fe_face.quadrature_point_indices())
                  loaded_areas[condition.load] += condition.traction.norm() * fe_face.JxW(q);
                for (const unsigned int q : fe_face.quadrature_point_indices())
                  for (unsigned int i = 0; i < fe->n_dofs_per_cell(); ++i)
                    local[i] +=
                        condition.traction * fe_face[displacement].value(i, q) * fe_face.JxW(q);
                cell->get_dof_indices(cell_dofs);
                tractions[condition.load].add(cell_dofs, local);
              }
  for (auto &vector : tractions)
    vector.compress(dealii::VectorOperation::add);
  for (double &area : loaded_areas)
    area = dealii::Utilities::MPI::sum(area, mpi_communicator);
}

template <int dim>
void
DGModel<dim>::assemble_measures()
{
  measures.assign(model.measures.size(), VectorType(owned, mpi_communicator));
  for (unsigned int m = 0; m < model.measures.size(); ++m)
    {
      const PointMeasure<dim> &measure = model.measures[m];
      add_point_value(
          measure.first, -measure.direction, measure.entry + "/First point", measures[m]);
      add_point_value(
          measure.second, measure.direction, measure.entry + "/Second point", measures[m]);
      measures[m].compress(dealii::VectorOperation::add);
    }
}

template <int dim>
void
DGModel<dim>::add_point_value(const dealii::Point<dim>     &point,
                              const dealii::Tensor<1, dim> &direction,
                              const std::string            &entry,
                              VectorType                   &functional) const
{
  // DG values jump across faces: a point on a face takes its value from one cell, the
  // same on every partition, the one whose centre is nearest (then the least CellId).
  std::pair<double, std::string> best(std::numeric_limits<double>::infinity(), "");
  std::map<std::string,
           std::pair<typename dealii::DoFHandler<dim>::active_cell_iterator, dealii::Point<dim>>>
      candidates;
  for (const auto &cell : dofs.active_cell_iterators())
    if (cell->is_locally_owned())
      {
        dealii::Point<dim> unit;
        try
          {
            unit = cell_mapping->transform_real_to_unit_cell(cell, point);
          }
        catch (const typename dealii::Mapping<dim>::ExcTransformationFailed &)
          {
            continue;
          }
        if (!cell->reference_cell().contains_point(unit, 1e-10))
          continue;
        const std::pair<double, std::string> key(cell->center().distance(point),
                                                 cell->id().to_string());
        // Onto the cell where the tolerance let the point lie just outside it (the linear
        // simplex extends its polynomials there unchanged).
        candidates[key.second] = {cell,
                                  cell->reference_cell().is_hyper_cube()
                                      ? dealii::GeometryInfo<dim>::project_to_unit_cell(unit)
                                      : unit};
        best                   = std::min(best, key);
      }
  for (const auto &other : dealii::Utilities::MPI::all_gather(mpi_communicator, best))
    best = std::min(best, other);
  std::ostringstream coordinates;
  for (unsigned int d = 0; d < dim; ++d)
    coordinates << (d > 0 ? ", " : "") << point[d];
  check_entry(std::isfinite(best.first), entry, coordinates.str(), "a point inside the body");
  const auto found = candidates.find(best.second);
  if (found == candidates.end())
    return;

  const auto &[cell, unit] = found->second;
  dealii::FEValues<dim> values(*cell_mapping,
                               *fe,
                               dealii::Quadrature<dim>(std::vector<dealii::Point<dim>>{unit}),
                               dealii::update_values);
  values.reinit(cell);
  std::vector<dealii::types::global_dof_index> cell_dofs(fe->n_dofs_per_cell());
  cell->get_dof_indices(cell_dofs);
  for (unsigned int i = 0; i < fe->n_dofs_per_cell(); ++i)
    {
      const unsigned int component = fe->system_to_component_index(i).first;
      functional(cell_dofs[i]) += values.shape_value(i, 0) * direction[component];
    }
}

template <int dim>
const typename DGModel<dim>::VectorType &
DGModel<dim>::measure_functional(const unsigned int measure) const
{
  return measures[measure];
}

template <int dim>
MPI_Comm
DGModel<dim>::communicator() const
{
  return mpi_communicator;
}

template <int dim>
const dealii::DoFHandler<dim> &
DGModel<dim>::dof_handler() const
{
  return dofs;
}

template <int dim>
const dealii::FESystem<dim> &
DGModel<dim>::finite_element() const
{
  return *fe;
}

template <int dim>
const dealii::Mapping<dim> &
DGModel<dim>::mapping() const
{
  return *cell_mapping;
}

template <int dim>
const dealii::IndexSet &
DGModel<dim>::locally_owned_dofs() const
{
  return owned;
}

template <int dim>
const dealii::IndexSet &
DGModel<dim>::locally_relevant_dofs() const
{
  return relevant;
}

template <int dim>
const ElasticMaterial &
DGModel<dim>::material() const
{
  return elastic;
}

template <int dim>
const ElasticMaterial &
DGModel<dim>::material(const dealii::types::material_id id) const
{
  const auto own = model.materials.find(id);
  return own != model.materials.end() ? own->second : elastic;
}

template <int dim>
const CohesiveLaws::CohesiveLaw<dim> &
DGModel<dim>::cohesive_law() const
{
  return *law;
}

template <int dim>
const ModelDescription<dim> &
DGModel<dim>::description() const
{
  return model;
}

template <int dim>
const typename DGModel<dim>::MatrixType &
DGModel<dim>::bulk_matrix() const
{
  return bulk;
}

template <int dim>
const std::vector<ConstrainedDof> &
DGModel<dim>::constrained_dofs() const
{
  return constrained;
}

template <int dim>
const typename DGModel<dim>::VectorType &
DGModel<dim>::lift(const unsigned int load) const
{
  return lifts[load];
}

template <int dim>
const typename DGModel<dim>::VectorType &
DGModel<dim>::traction_load(const unsigned int load) const
{
  return tractions[load];
}

template <int dim>
double
DGModel<dim>::traction_area(const unsigned int load) const
{
  return displacement_load[load] || loaded_areas[load] == 0. ? 1. : loaded_areas[load];
}

template <int dim>
bool
DGModel<dim>::is_displacement_load(const unsigned int load) const
{
  return displacement_load[load];
}

template <int dim>
CohesiveInterface<dim> &
DGModel<dim>::interface()
{
  return cohesive;
}

template <int dim>
const CohesiveInterface<dim> &
DGModel<dim>::interface() const
{
  return cohesive;
}

template <int dim>
unsigned int
DGModel<dim>::n_bonded_faces() const
{
  return dealii::Utilities::MPI::sum(static_cast<unsigned int>(bonded_faces.size()),
                                     mpi_communicator);
}

template <int dim>
void
DGModel<dim>::initialize_vector(VectorType &vector, const bool ghosted) const
{
  if (ghosted)
    vector.reinit(owned, relevant, mpi_communicator);
  else
    vector.reinit(owned, mpi_communicator);
}

template class DGModel<2>;
template class DGModel<3>;
} // namespace ljcz
