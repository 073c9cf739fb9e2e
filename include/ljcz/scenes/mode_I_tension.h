#ifndef ljcz_scenes_mode_I_tension_h
#define ljcz_scenes_mode_I_tension_h

#include <ljcz/scenes/meshed_scene.h>
#include <ljcz/scenes/scene.h>

#include <deal.II/base/tensor.h>

namespace ljcz::Scenes
{
  /**
   * Scene "mode I tension" (scenes.md section 1, the paper's 4.2.1): a block
   * with one cohesive interface across it, clamped grips on the bottom and
   * top edges pulled apart until complete separation.
   */
  class ModeITension : public Scene
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    explicit ModeITension(dealii::ParameterHandler &prm);

    bool
    run() override;

  private:
    template <int dim>
    bool
    run_in(MeshedRun<dim> &runner);

    MeshedSceneParameters common;
    double                width, height, thickness, interface_height, rotation, final_load;
    dealii::Tensor<1, 2>  grip_motion;
    unsigned int          cells_x, cells_y, cells_z;
    std::string           mesh_file;
    double                input_strength, input_energy;

    std::unique_ptr<MeshedRun<2>> runner_2d;
    std::unique_ptr<MeshedRun<3>> runner_3d;
  };
} // namespace ljcz::Scenes

#endif
