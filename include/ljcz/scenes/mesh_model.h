#ifndef ljcz_scenes_mesh_model_h
#define ljcz_scenes_mesh_model_h

#include <ljcz/mesh/gmsh_file.h>
#include <ljcz/mesh/physical_groups.h>
#include <ljcz/model/model_description.h>
#include <ljcz/scenes/mesh_inputs.h>
#include <ljcz/solver/quasi_static_solver.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/grid/tria.h>

#include <string>
#include <vector>

namespace ljcz::Scenes
{
/**
 * Scene "mesh" made concrete on its mesh: the serial triangulation with the boundary ids
 * of the boundary conditions, the ModelDescription (cohesive faces and their laws,
 * region materials, Dirichlet and traction conditions, load factors by name) and the load
 * stages. Every name of the prm is checked against the mesh's physical groups here, with
 * messages that name the entry, the value and the names the mesh has.
 */
template <int dim> class MeshModel
{
public:
  MeshModel(const MeshInputs &inputs, const Meshes::GmshFile &file, dealii::ParameterHandler &prm);

  const dealii::Triangulation<dim> &
  mesh() const
  {
    return triangulation;
  }

  const ModelDescription<dim> &
  description() const
  {
    return model;
  }

  const std::vector<LoadStage> &
  stages() const
  {
    return load_stages;
  }

private:
  void
  set_materials(dealii::ParameterHandler &prm);
  void
  set_interfaces(dealii::ParameterHandler &prm);
  void
  set_boundary_conditions();
  void
  set_stages();

  /// The group `name` names, checked to exist; `entry` and `value` for the message.
  const typename Meshes::PhysicalGroups<dim>::Group &
  group(const std::string &name, const std::string &entry, const std::string &value) const;

  /// The load factor called `name`, declared on first use.
  unsigned int
  load_index(const std::string &name, bool displacement, const std::string &entry);

  const MeshInputs           &inputs;
  dealii::Triangulation<dim>  triangulation;
  Meshes::PhysicalGroups<dim> groups;
  ModelDescription<dim>       model;
  std::vector<bool>           displacement_loads;
  std::vector<LoadStage>      load_stages;
};
} // namespace ljcz::Scenes

#endif
