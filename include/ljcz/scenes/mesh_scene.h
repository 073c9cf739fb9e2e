#ifndef ljcz_scenes_mesh_scene_h
#define ljcz_scenes_mesh_scene_h

#include <ljcz/scenes/mesh_inputs.h>
#include <ljcz/scenes/mesh_model.h>
#include <ljcz/scenes/scene.h>
#include <ljcz/solver/simulation.h>

#include <memory>

namespace ljcz::Scenes
{
/**
 * Scene "mesh": any body meshed in gmsh, driven by the prm file alone. The mesh's
 * physical groups name the regions (materials), the cohesive interfaces (or a region in
 * which every face is cohesive) and the boundaries that boundary conditions act on; load
 * stages drive the boundaries' load factors. Outputs as the built-in scenes, with a force
 * column per loaded boundary, and figures: the peak and where it occurs, the length of
 * the fracture process zone at the peak, where the crack started (doc/meshes.md).
 */
class MeshScene : public Scene
{
public:
  static void
  declare_parameters(dealii::ParameterHandler &prm);

  explicit MeshScene(dealii::ParameterHandler &prm);

  bool
  run() override;

private:
  template <int dim>
  bool
  run_in(Simulation<dim> &runner, const MeshModel<dim> &mesh);

  SimulationParameters common;
  MeshInputs           inputs;

  std::unique_ptr<MeshModel<2>>  mesh_2d;
  std::unique_ptr<MeshModel<3>>  mesh_3d;
  std::unique_ptr<Simulation<2>> runner_2d;
  std::unique_ptr<Simulation<3>> runner_3d;
};
} // namespace ljcz::Scenes

#endif
