#ifndef ljcz_scenes_mode_I_tension_h
#define ljcz_scenes_mode_I_tension_h

#include <ljcz/scenes/scene.h>
#include <ljcz/scenes/tension_block.h>
#include <ljcz/solver/simulation.h>

namespace ljcz::Scenes
{
/**
 * Scene "mode I tension" (the paper's 4.2.1): a block with one cohesive interface
 * across it, clamped grips on the bottom and top edges pulled apart until complete
 * separation; peak traction, dissipation and the middle spring against theory and
 * the paper.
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
  run_in();

  dealii::ParameterHandler &prm;
  SimulationParameters      common;
  TensionBlock              block;
};
} // namespace ljcz::Scenes

#endif
