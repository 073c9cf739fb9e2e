#include <ljcz/scenes/dimension.h>
#include <ljcz/scenes/peer_bar.h>

namespace ljcz::Scenes
{
void
PeerBar::declare_parameters(dealii::ParameterHandler &prm)
{
  SimulationParameters::declare_parameters(prm, "1e-6", "2e-5");
  TensionBlock::declare_parameters(prm);
}

PeerBar::PeerBar(dealii::ParameterHandler &prm) : prm(prm)
{
  common.parse_parameters(prm);
  block.parse_parameters(prm);
}

bool
PeerBar::run()
{
  return in_dimension(common.dimension, [this](auto d) { return run_in<decltype(d)::value>(); });
}

template <int dim>
bool
PeerBar::run_in()
{
  Simulation<dim>             simulation(common, prm);
  const ModelDescription<dim> description = block.build(simulation.model().triangulation());

  const auto figures = [this](const RunResults<dim> &results, JsonObject &json) {
    const double area =
        results.model.interface().totals(results.model.communicator()).area * results.thickness;
    const CohesiveLaws::LawFigures &law = results.model.cohesive_law().figures();
    // Uniaxial bar (nu = 0): u = H T / E + delta; the peak at delta = peak opening.
    const double u_peak =
        block.height * law.peak_traction / results.model.material().youngs_modulus +
        law.peak_opening;
    json.add_figure("peak_traction",
                    results.peak_force / area,
                    "Pa",
                    law.peak_traction,
                    "strength of the law (exact)");
    json.add_figure("displacement_at_peak",
                    results.displacement_at_peak,
                    "m",
                    u_peak,
                    "H sigma / E + peak opening (exact)");
    json.add_figure("dissipation_cohesive",
                    results.final_state.dissipation_cohesive,
                    "J",
                    results.model.cohesive_law().nominal_inputs().mode_I_fracture_energy * area,
                    "G x interface area (exact)");
  };
  return simulation.run("peer bar", description, {block.stage()}, figures);
}

LJCZ_REGISTER_SCENE(PeerBar,
                    "peer bar",
                    "the Mode-I bar an established implicit code was timed on (doc/benchmarks.md)")
} // namespace ljcz::Scenes
