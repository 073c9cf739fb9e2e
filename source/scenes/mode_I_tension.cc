#include <ljcz/scenes/dimension.h>
#include <ljcz/scenes/mode_I_tension.h>

namespace ljcz::Scenes
{
namespace
{
/// Paper (Lin et al. 2021, 4.2.1): peak 102.0 kN over the 0.1 m wide interface.
constexpr double paper_peak_traction = 1.02e6;
/// Paper: energy of one spring of 5e-4 m^2 at separation.
constexpr double paper_spring_area   = 5e-4;
constexpr double paper_spring_energy = 0.05;
} // namespace

void
ModeITension::declare_parameters(dealii::ParameterHandler &prm)
{
  SimulationParameters::declare_parameters(prm, "1e-6", "2e-5");
  TensionBlock::declare_parameters(prm);
}

ModeITension::ModeITension(dealii::ParameterHandler &prm) : prm(prm)
{
  common.parse_parameters(prm);
  block.parse_parameters(prm);
}

bool
ModeITension::run()
{
  return in_dimension(common.dimension, [this](auto d) { return run_in<decltype(d)::value>(); });
}

template <int dim>
bool
ModeITension::run_in()
{
  Simulation<dim>             simulation(common, prm);
  const ModelDescription<dim> description = block.build(simulation.model().triangulation());

  const auto figures = [this](const RunResults<dim> &results, JsonObject &json) {
    const CohesiveInterface<dim>      &interface = results.model.interface();
    const MPI_Comm                     comm      = results.model.communicator();
    const double                       area      = interface.totals(comm).area * results.thickness;
    const double                       peak_stress = results.peak_force / area;
    const CohesiveLaws::NominalInputs &inputs      = results.model.cohesive_law().nominal_inputs();
    json.add_figure(
        "peak_traction", peak_stress, "Pa", inputs.tensile_strength, "tensile strength (theory)");
    json.add_figure(
        "peak_traction_vs_paper", peak_stress, "Pa", paper_peak_traction, "paper (CDEM)");
    json.add_figure("dissipation_cohesive",
                    results.final_state.dissipation_cohesive,
                    "J",
                    inputs.mode_I_fracture_energy * area,
                    "G_I x interface area (theory)");
    // The paper's "middle spring": the cohesive point nearest the centre of the interface.
    const double per_area = interface.dissipation_nearest(block.interface_centre<dim>(), comm);
    json.add_figure("spring_dissipation",
                    per_area * paper_spring_area,
                    "J",
                    paper_spring_energy,
                    "paper: middle spring of 5e-4 m^2");
    json.add_figure("displacement_at_peak", results.displacement_at_peak, "m");
    json.add_figure("crack_ratio", results.final_state.crack_ratio, "-");
  };
  return simulation.run("mode I tension", description, {block.stage()}, figures);
}

LJCZ_REGISTER_SCENE(ModeITension,
                    "mode I tension",
                    "block pulled apart across one cohesive interface (paper 4.2.1)")
} // namespace ljcz::Scenes
