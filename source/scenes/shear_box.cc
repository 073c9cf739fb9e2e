#include <ljcz/base/csv_writer.h>
#include <ljcz/base/parameter_checks.h>
#include <ljcz/base/stop_signal.h>
#include <ljcz/output/output_directory.h>
#include <ljcz/scenes/block_geometry.h>
#include <ljcz/scenes/shear_box.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/grid/grid_generator.h>

#include <cmath>
#include <iostream>

namespace ljcz::Scenes
{
namespace
{
/// Cho et al.'s experiment and the paper's CDEM runs (doc/scenes.md section 4).
constexpr double experiment_angle = 38.8, experiment_cohesion = 2.81e6;
constexpr double paper_angle = 35., paper_cohesion = 2.58e6;
/// Paper, Mode II: energy of the middle spring (5e-4 m^2) at breakage.
constexpr double spring_area = 5e-4, paper_spring_energy = 0.5;
} // namespace

void
ShearBox::declare_parameters(dealii::ParameterHandler &prm, const Flavor flavor)
{
  using namespace dealii;
  const bool mode_II = flavor == Flavor::mode_II;
  SimulationParameters::declare_parameters(prm, "1e-6", mode_II ? "2e-5" : "5e-6");
  prm.enter_subsection("Geometry");
  const std::string size = mode_II ? "0.2" : "0.05";
  prm.declare_entry("Width", size, Patterns::Double(0.), "Block width (x) [m]; range > 0.");
  prm.declare_entry("Height", size, Patterns::Double(0.), "Block height (y) [m]; range > 0.");
  prm.declare_entry("Thickness", "1", Patterns::Double(), "Out-of-plane thickness [m]; range > 0.");
  prm.declare_entry("Interface height",
                    mode_II ? "0.1" : "0.025",
                    Patterns::Double(),
                    "y of the cohesive interface, where the loaded halves of the side edges "
                    "meet [m]; range (0, Height), on a mesh line.");
  prm.declare_entry("Cells along width", "20", Patterns::Integer(1), "Cells in x [-]; range >= 1.");
  prm.declare_entry(
      "Cells along height", "20", Patterns::Integer(2), "Cells in y [-]; range >= 2.");
  prm.leave_subsection();

  prm.enter_subsection("Loading");
  if (mode_II)
    prm.declare_entry("Normal stress",
                      "1e6",
                      Patterns::Double(0.),
                      "Stage 1: the top edge moves down until the mean normal stress on the "
                      "interface reaches this value, then it is held [Pa]; range >= 0.");
  else
    prm.declare_entry(
        "Normal stresses",
        "0.001e6, 0.2e6, 0.4e6, 0.6e6, 0.8e6, 1.0e6, 1.2e6, 1.4e6, 1.6e6, 1.8e6, 2.1e6",
        Patterns::List(Patterns::Double(0.), 1),
        "Stage 1 of each sample: this normal stress on the top edge, held while "
        "the sample is sheared [Pa]; one sample per value, >= 2 values for the fit (a single "
        "value runs one sample, without the fit).");
  prm.declare_entry("Maximum shear displacement",
                    mode_II ? "5e-3" : "1e-3",
                    Patterns::Double(0.),
                    "Stage 2 ends here if the interface has not separated before [m]; range > 0.");
  prm.leave_subsection();
}

ShearBox::ShearBox(dealii::ParameterHandler &prm, const Flavor flavor) : flavor(flavor), prm(prm)
{
  common.parse_parameters(prm);
  check_entry(common.dimension == 2, "Dimension", double(common.dimension), "2 for this scene");
  prm.enter_subsection("Geometry");
  width            = prm.get_double("Width");
  height           = prm.get_double("Height");
  thickness        = prm.get_double("Thickness");
  interface_height = prm.get_double("Interface height");
  cells_x          = prm.get_integer("Cells along width");
  cells_y          = prm.get_integer("Cells along height");
  prm.leave_subsection();
  prm.enter_subsection("Loading");
  if (flavor == Flavor::mode_II)
    normal_stresses = {prm.get_double("Normal stress")};
  else
    for (const std::string &value :
         dealii::Utilities::split_string_list(prm.get("Normal stresses")))
      normal_stresses.push_back(dealii::Utilities::string_to_double(value));
  maximum_shear_displacement = prm.get_double("Maximum shear displacement");
  prm.leave_subsection();

  check_block_geometry(width, height, thickness, interface_height, cells_y);
  check_entry(maximum_shear_displacement > 0.,
              "Loading/Maximum shear displacement",
              maximum_shear_displacement,
              "> 0 (m)");

  // The law's inputs, for the Mohr-Coulomb envelope the direct shear fit is held against
  // (and the law checked before the first sample).
  law_inputs = CohesiveLaws::create_cohesive_law<2>(prm)->nominal_inputs();
}

ShearBox::Sample
ShearBox::run_sample(const double normal_stress, const std::string &directory, const bool is_series)
{
  SimulationParameters parameters = common;
  parameters.output_directory     = directory;
  // The series does not resume (run()): its samples keep no checkpoints.
  parameters.checkpoint.resumable = !is_series;
  Simulation<2> runner(parameters, prm);

  auto &mesh = runner.model().triangulation();
  dealii::GridGenerator::subdivided_hyper_rectangle(
      mesh, {cells_x, cells_y}, dealii::Point<2>(), dealii::Point<2>(width, height), true);
  // Ids 0 left, 1 right, 2 bottom, 3 top; 4 the upper half of the left edge (pushed),
  // 5 the lower half of the right edge (held).
  for (const auto &cell : mesh.active_cell_iterators())
    for (const unsigned int f : cell->face_indices())
      if (cell->at_boundary(f))
        {
          const auto   face = cell->face(f);
          const double y    = face->center()[1];
          if (face->boundary_id() == 0 && y > interface_height)
            face->set_boundary_id(4);
          else if (face->boundary_id() == 1 && y < interface_height)
            face->set_boundary_id(5);
        }

  const double        tolerance = 1e-9 * height;
  ModelDescription<2> description;
  description.thickness   = thickness;
  description.n_loads     = 2;
  description.load_names  = {"normal", "shear"};
  description.is_cohesive = [this, tolerance](const auto &cell, const unsigned int f) {
    return std::abs(cell->face(f)->center()[1] - interface_height) < tolerance;
  };
  DirichletCondition<2> bottom, pushed, held;
  bottom.boundary_id     = 2;
  bottom.components      = {{true, true}};
  pushed.boundary_id     = 4;
  pushed.components      = {{true, false}};
  pushed.displacement[0] = 1.;
  pushed.load            = 1;
  held.boundary_id       = 5;
  held.components        = {{true, false}};
  held.load              = 1;
  description.dirichlet  = {bottom, pushed, held};

  LoadStage compression, shear;
  compression.name             = "compression";
  compression.load             = 0;
  compression.until_separation = false;
  // A rigid platen on the top edge (uniform u_y, free in x) moves down until its
  // force gives the normal stress. Mode II then holds the platen still; the direct
  // shear test holds its force (a servo), as a shear box does.
  DirichletCondition<2> platen;
  platen.boundary_id     = 3;
  platen.components      = {{false, true}};
  platen.displacement[1] = -1.;
  description.dirichlet.push_back(platen);
  compression.target       = 0.01 * height;
  compression.target_force = normal_stress * width * thickness;
  shear.name               = "shear";
  shear.load               = 1;
  shear.target             = maximum_shear_displacement;
  if (flavor == Flavor::direct_shear)
    {
      shear.servo_load  = 0;
      shear.servo_force = compression.target_force;
    }

  Sample     sample{normal_stress, 0., false};
  const auto figures = [&](const RunResults<2> &results, JsonObject &json) {
    const InterfaceTotals totals = results.model.interface().totals(results.model.communicator());
    const double          area   = totals.area * thickness;
    sample.peak_shear_stress     = results.peak_force / area;
    const double mu              = results.model.cohesive_law().figures().friction_coefficient;
    // The normal stress changes while the block is sheared (the top edge is held in
    // Mode II; the half-edge loads tilt the block): the envelope at the peak's.
    const double normal_at_peak =
        results.forces_at_peak.empty() ? normal_stress : std::abs(results.forces_at_peak[0]) / area;
    json.add_figure("peak_shear_stress",
                    sample.peak_shear_stress,
                    "Pa",
                    law_inputs.shear_strength + mu * normal_at_peak,
                    "tau_max + mu sigma_n at the peak (Mohr-Coulomb envelope of the inputs)");
    json.add_figure("normal_stress", normal_stress, "Pa");
    json.add_figure("normal_stress_at_peak", normal_at_peak, "Pa");
    if (totals.broken_area > 0.)
      json.add_figure("dissipation_cohesive_per_broken_area",
                      totals.dissipation_cohesive / totals.broken_area,
                      "J/m^2",
                      law_inputs.mode_II_fracture_energy,
                      "G_II");
    json.add_figure("dissipation_friction", results.final_state.dissipation_friction, "J");
    json.add_figure("crack_ratio", results.final_state.crack_ratio, "-");
    if (!is_series)
      {
        // The paper's middle spring: the point nearest the centre of the interface.
        const CohesiveInterface<2> &interface = results.model.interface();
        const MPI_Comm              comm      = results.model.communicator();
        const dealii::Point<2>      centre(0.5 * width, interface_height);
        const double                per_area = interface.dissipation_nearest(centre, comm);
        json.add_figure("spring_dissipation",
                        per_area * spring_area,
                        "J",
                        paper_spring_energy,
                        "paper: middle spring of 5e-4 m^2 (= G_II x area)");
      }
  };
  sample.finished = runner.run(flavor == Flavor::mode_II ? "mode II shear" : "direct shear",
                               description,
                               {compression, shear},
                               figures);
  return sample;
}

bool
ShearBox::run()
{
  if (flavor == Flavor::mode_II)
    return run_sample(normal_stresses[0], common.output_directory, false).finished;

  // The series' state (its samples' figures, the fit) is no checkpoint's, and a sample
  // resumed alone would not go on to the rest: a series keeps no checkpoints.
  check_entry(!common.checkpoint.resume,
              "Checkpoint/Resume",
              "true",
              "false for a direct shear series (Loading/Normal stresses has " +
                  std::to_string(normal_stresses.size()) +
                  " values), which writes no checkpoints and does not resume: run it again");
  dealii::Timer clock;
  prepare_output_directory(common.output_directory);
  const bool          root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  std::vector<Sample> samples;
  for (unsigned int i = 0; i < normal_stresses.size(); ++i)
    {
      if (root)
        std::cout << "Direct shear sample " << i + 1 << " of " << normal_stresses.size()
                  << ": normal stress " << normal_stresses[i] << " Pa" << std::endl;
      samples.push_back(
          run_sample(normal_stresses[i],
                     common.output_directory + "/sample-" + dealii::Utilities::int_to_string(i, 2),
                     true));
      // A stop signal ends the series too (it would stop each sample left at its start).
      if (!samples.back().finished &&
          dealii::Utilities::MPI::max(stop_signal(), MPI_COMM_WORLD) != 0)
        break;
    }

  // Least-squares line tau = tan(phi) sigma_n + c.
  double sx = 0., sy = 0., sxx = 0., sxy = 0.;
  bool   all_finished = true;
  for (const Sample &sample : samples)
    {
      sx += sample.normal_stress;
      sy += sample.peak_shear_stress;
      sxx += sample.normal_stress * sample.normal_stress;
      sxy += sample.normal_stress * sample.peak_shear_stress;
      all_finished &= sample.finished;
    }
  const double n      = samples.size();
  const double spread = n * sxx - sx * sx;
  // A line needs two distinct normal stresses; one sample is run for its own figures.
  const bool   fitted   = spread > 1e-12 * n * sxx;
  const double slope    = fitted ? (n * sxy - sx * sy) / spread : 0.;
  const double cohesion = (sy - slope * sx) / n;
  const double angle    = std::atan(slope) * 180. / M_PI;

  if (root)
    {
      CsvWriter series(common.output_directory + "/series.csv",
                       {"normal_stress", "peak_shear_stress"});
      for (const Sample &sample : samples)
        series.write_row({sample.normal_stress, sample.peak_shear_stress});

      JsonObject figures;
      if (fitted)
        {
          figures.add_figure(
              "friction_angle", angle, "degree", experiment_angle, "experiment (Cho et al.)");
          figures.add_figure(
              "cohesion", cohesion, "Pa", experiment_cohesion, "experiment (Cho et al.)");
          figures.add_figure(
              "friction_angle_vs_paper", angle, "degree", paper_angle, "paper (CDEM)");
          figures.add_figure("cohesion_vs_paper", cohesion, "Pa", paper_cohesion, "paper (CDEM)");
          figures.add_figure("friction_angle_vs_inputs",
                             angle,
                             "degree",
                             law_inputs.friction_angle,
                             "input friction angle (Mohr-Coulomb envelope of the inputs)");
          figures.add_figure("cohesion_vs_inputs",
                             cohesion,
                             "Pa",
                             law_inputs.shear_strength,
                             "tau_max of the law (Mohr-Coulomb envelope of the inputs)");
        }
      const std::string finished_message =
          "all " + std::to_string(samples.size()) + " samples finished" +
          (fitted ? "" : " (one normal stress: no Mohr-Coulomb fit)");
      JsonObject summary;
      summary.add("scene", "direct shear")
          .add("converged", all_finished)
          .add("message",
               all_finished ? finished_message
                            : "some samples stopped early: see sample-NN/summary.json")
          .add("samples", static_cast<unsigned int>(samples.size()))
          .add("wall_seconds", clock.wall_time())
          .add("mpi_ranks", dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD))
          .add("figures", figures);
      write_json_file(common.output_directory + "/summary.json", summary);
      if (fitted)
        std::cout << "Direct shear: fitted tau = " << slope << " sigma_n + " << cohesion
                  << " Pa: friction angle " << angle << " deg, cohesion " << cohesion
                  << " Pa (experiment 38.8 deg, 2.81 MPa). ";
      else
        std::cout << "Direct shear: one normal stress, no fit. ";
      std::cout << "series.csv and summary.json in " << common.output_directory << "/" << std::endl;
    }
  return all_finished;
}

LJCZ_REGISTER_SCENE(ModeIIShear,
                    "mode II shear",
                    "compressed block sheared along one cohesive interface (paper 4.2.2)")
LJCZ_REGISTER_SCENE(DirectShear,
                    "direct shear",
                    "direct shear tests at a series of normal stresses, Mohr-Coulomb fit "
                    "(paper 4.2.2, Cho et al.)")
} // namespace ljcz::Scenes
