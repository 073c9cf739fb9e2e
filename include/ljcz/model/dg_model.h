#ifndef ljcz_model_dg_model_h
#define ljcz_model_dg_model_h

#include <ljcz/laws/cohesive_law.h>
#include <ljcz/model/cohesive_interface.h>
#include <ljcz/model/elastic_material.h>
#include <ljcz/model/model_description.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/distributed/tria_base.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>
#include <string>
#include <vector>

namespace ljcz
{
/// Entries of subsection "Discretization".
struct DiscretizationParameters
{
  unsigned int degree  = 1;
  double       penalty = 10.;
  bool         lobatto = true;

  static void
  declare_parameters(dealii::ParameterHandler &prm);

  void
  parse_parameters(dealii::ParameterHandler &prm);
};

/// One strongly prescribed dof: u_i = load_factor[load] * value.
struct ConstrainedDof
{
  dealii::types::global_dof_index index;
  unsigned int                    load;
  double                          value;
};

/**
 * Discontinuous Galerkin displacements on a distributed mesh: FESystem of
 * FE_DGQ(p) on quadrilaterals/hexahedra (parallel::distributed, MappingQ(1)) or of
 * FE_SimplexDGP(p) on triangles/tetrahedra (parallel::fullydistributed: p4est has no
 * simplices; MappingFE of linear simplices), linear-elastic cells, bonded interior
 * faces by the symmetric interior penalty method, cohesive faces handed to a
 * CohesiveInterface. Nothing here assumes a reference cell: support points on faces,
 * point location and quadratures all ask the mesh's.
 *
 * Everything but the cohesive faces is linear; it is assembled once into
 * the bulk matrix (without boundary conditions). Dirichlet data is applied
 * strongly on the dofs whose support points lie on the boundary part (for
 * the nodal DG basis these alone carry the trace), scaled by load factors.
 */
template <int dim> class DGModel
{
public:
  using VectorType = dealii::TrilinosWrappers::MPI::Vector;
  using MatrixType = dealii::TrilinosWrappers::SparseMatrix;

  DGModel(MPI_Comm                                              communicator,
          const ElasticMaterial                                &material,
          std::shared_ptr<const CohesiveLaws::CohesiveLaw<dim>> law,
          const DiscretizationParameters                       &parameters);

  /// The scene builds a mesh of quadrilaterals/hexahedra here before calling setup()
  /// (or hands one over with set_mesh()).
  dealii::parallel::distributed::Triangulation<dim> &
  triangulation();

  /// Or it hands over a whole mesh, the same on every rank, of one cell type: hypercubes
  /// go to the distributed triangulation, simplices to a fully distributed one,
  /// partitioned here. Boundary and material ids are kept.
  void
  set_mesh(const dealii::Triangulation<dim> &serial);

  /// Distribute dofs, find the faces, assemble the bulk matrix and load vectors.
  void
  setup(const ModelDescription<dim> &description);

  MPI_Comm
  communicator() const;

  const dealii::DoFHandler<dim> &
  dof_handler() const;

  const dealii::FESystem<dim> &
  finite_element() const;

  const dealii::Mapping<dim> &
  mapping() const;

  const dealii::IndexSet &
  locally_owned_dofs() const;

  const dealii::IndexSet &
  locally_relevant_dofs() const;

  /// The model's material (cells without one of their own).
  const ElasticMaterial &
  material() const;

  /// The material of cells of material id `id`.
  const ElasticMaterial &
  material(dealii::types::material_id id) const;

  const CohesiveLaws::CohesiveLaw<dim> &
  cohesive_law() const;

  const ModelDescription<dim> &
  description() const;

  /// Cells, bonded faces: the constant part of the tangent, no boundary conditions.
  const MatrixType &
  bulk_matrix() const;

  /// Locally owned prescribed dofs.
  const std::vector<ConstrainedDof> &
  constrained_dofs() const;

  /// Prescribed values per unit load factor `load` (zero elsewhere).
  const VectorType &
  lift(unsigned int load) const;

  /// External force vector per unit load factor `load` (boundary tractions).
  const VectorType &
  traction_load(unsigned int load) const;

  /// The area a traction load acts on (its |traction| per unit load integrated), m^2 per
  /// unit thickness in 2D; 1 for displacement loads.
  double
  traction_area(unsigned int load) const;

  /// True if load `load` is a prescribed displacement (false: a traction).
  bool
  is_displacement_load(unsigned int load) const;

  /// The functional c of description().measures[measure]: its value is c . u.
  const VectorType &
  measure_functional(unsigned int measure) const;

  CohesiveInterface<dim> &
  interface();

  const CohesiveInterface<dim> &
  interface() const;

  unsigned int
  n_bonded_faces() const;

  /// A vector with the owned dofs' layout; with ghosts when `ghosted`.
  void
  initialize_vector(VectorType &vector, bool ghosted = false) const;

private:
  /// FE, mapping and quadratures of the mesh's cell type.
  void
  choose_element();
  void
  distribute_dofs();
  void
  find_faces();
  void
  assemble_bulk_matrix();
  void
  restore_translation_kernel();
  void
  locate_constrained_dofs();
  void
  assemble_traction_loads();
  void
  assemble_measures();
  /// functional += direction . u(point), in the one cell that owns the point; `entry`
  /// names the point's prm entry if it lies outside the body.
  void
  add_point_value(const dealii::Point<dim>     &point,
                  const dealii::Tensor<1, dim> &direction,
                  const std::string            &entry,
                  VectorType                   &functional) const;

  MPI_Comm                                              mpi_communicator;
  ElasticMaterial                                       elastic;
  std::shared_ptr<const CohesiveLaws::CohesiveLaw<dim>> law;
  DiscretizationParameters                              parameters;
  ModelDescription<dim>                                 model;

  std::unique_ptr<dealii::parallel::TriangulationBase<dim>> mesh;
  std::unique_ptr<dealii::FESystem<dim>>                    fe;
  std::unique_ptr<dealii::Mapping<dim>>                     cell_mapping;
  /// Cells, faces (bonded and loaded) and cohesive faces.
  std::unique_ptr<dealii::Quadrature<dim>>     cell_quadrature;
  std::unique_ptr<dealii::Quadrature<dim - 1>> face_quadrature;
  std::unique_ptr<dealii::Quadrature<dim - 1>> interface_quadrature;
  dealii::DoFHandler<dim>                      dofs;
  dealii::IndexSet                             owned;
  dealii::IndexSet                             relevant;

  std::vector<FaceReference<dim>> cohesive_faces;
  std::vector<FaceReference<dim>> bonded_faces;
  CohesiveInterface<dim>          cohesive;

  MatrixType                  bulk;
  std::vector<ConstrainedDof> constrained;
  std::vector<VectorType>     lifts;
  std::vector<VectorType>     tractions;
  std::vector<double>         loaded_areas;
  std::vector<bool>           displacement_load;
  std::vector<VectorType>     measures;
};
} // namespace ljcz

#endif
