#include <ljcz/base/parameter_checks.h>
#include <ljcz/output/output_directory.h>
#include <ljcz/solver/condensed_system.h>
#include <ljcz/solver/simulation.h>
#include <ljcz/solver/sparse_system.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <sstream>
#include <type_traits>

namespace ljcz
{
void
SimulationParameters::declare_parameters(dealii::ParameterHandler &prm,
                                         const std::string        &initial_increment,
                                         const std::string        &maximum_increment,
                                         const bool                dimension_entry)
{
  if (dimension_entry)
    prm.declare_entry("Dimension",
                      "2",
                      dealii::Patterns::Integer(2, 3),
                      "Space dimension: 2 (plane strain, per the thickness) or 3 [-].");
  OutputSchedule::declare_parameters(prm);
  FieldEncoding::declare_parameters(prm);
  ElasticMaterial::declare_parameters(prm);
  CohesiveLaws::declare_parameters(prm);
  DiscretizationParameters::declare_parameters(prm);
  NewtonParameters::declare_parameters(prm);
  LinearSolverParameters::declare_parameters(prm);
  PathFollowingParameters::declare_parameters(prm, initial_increment, maximum_increment);
  SolverParameters::declare_parameters(prm);
  CheckpointParameters::declare_parameters(prm);
}

void
SimulationParameters::parse_parameters(dealii::ParameterHandler &prm, const bool dimension_entry)
{
  if (dimension_entry)
    dimension = prm.get_integer("Dimension");
  output_directory = ljcz::output_directory(prm);
  output_schedule.parse_parameters(prm);
  field_encoding.parse_parameters(prm);
  material.parse_parameters(prm);
  discretization.parse_parameters(prm);
  newton.parse_parameters(prm);
  linear_solver.parse_parameters(prm);
  path_following.parse_parameters(prm);
  solver.parse_parameters(prm);
  checkpoint.parse_parameters(prm);
  check_entry(solver.type == SolverParameters::Type::implicit || material.density > 0.,
              "Elastic material/Density",
              material.density,
              "> 0 (kg/m^3) with Solver/Type = explicit");
  check_entry(path_following.viscous_stabilisation == 0. ||
                  solver.type == SolverParameters::Type::implicit,
              "Path following/Viscous stabilisation",
              path_following.viscous_stabilisation,
              "0 with Solver/Type = explicit (its damping: subsection Solver/Explicit)");
  check_entry(path_following.viscous_stabilisation == 0. || material.density > 0.,
              "Elastic material/Density",
              material.density,
              "> 0 (kg/m^3) with Path following/Viscous stabilisation > 0");
  check_entry(path_following.viscous_stabilisation == 0. ||
                  linear_solver.strategy != LinearSolverParameters::Strategy::condensed,
              "Linear solver/Strategy",
              "condensed",
              "a sparse strategy with Path following/Viscous stabilisation > 0 (the dashpots "
              "act on every dof; the condensed system keeps the faces' dofs only)");
}

namespace
{
/// The measure of Path following/Two-point measure, checked against the dimension.
template <int dim>
PointMeasure<dim>
two_point_measure(const PathFollowingParameters &parameters)
{
  const std::string path = "Path following/Two-point measure/";
  const auto point_of    = [&](const std::vector<double> &coordinates, const std::string &entry) {
    std::ostringstream text;
    for (unsigned int d = 0; d < coordinates.size(); ++d)
      text << (d > 0 ? ", " : "") << coordinates[d];
    check_entry(coordinates.size() == dim,
                path + entry,
                text.str(),
                std::to_string(dim) + " coordinates (Dimension = " + std::to_string(dim) + ")");
    dealii::Point<dim> point;
    for (unsigned int d = 0; d < dim; ++d)
      point[d] = coordinates[d];
    return point;
  };
  PointMeasure<dim> measure;
  measure.name   = parameters.measure_name;
  measure.entry  = "Path following/Two-point measure";
  measure.first  = point_of(parameters.measure_first, "First point");
  measure.second = point_of(parameters.measure_second, "Second point");
  measure.direction =
      parameters.measure_direction.empty()
          ? measure.second - measure.first
          : dealii::Tensor<1, dim>(point_of(parameters.measure_direction, "Direction"));
  check_entry(measure.direction.norm() > 0.,
              path + "Direction",
              measure.direction.norm(),
              "a nonzero vector (or distinct points when it is empty)");
  measure.direction /= measure.direction.norm();
  return measure;
}
} // namespace

template <int dim>
Simulation<dim>::Simulation(const SimulationParameters &parameters, dealii::ParameterHandler &prm)
    : parameters(parameters), prm(prm), cohesive_law(CohesiveLaws::create_cohesive_law<dim>(prm)),
      dg(std::make_unique<DGModel<dim>>(
          MPI_COMM_WORLD, parameters.material, cohesive_law, parameters.discretization))
{
}

template <int dim>
DGModel<dim> &
Simulation<dim>::model()
{
  return *dg;
}

template <int dim>
bool
Simulation<dim>::run(const std::string                                                &scene,
                     const ModelDescription<dim>                                      &description,
                     const std::vector<LoadStage>                                     &stages,
                     const std::function<void(const RunResults<dim> &, JsonObject &)> &figures)
{
  const bool explicit_dynamics =
      parameters.solver.type == SolverParameters::Type::explicit_dynamics;
  // A refused resume stops here, before any output is touched.
  Checkpoints checkpoints(parameters.checkpoint, prm, parameters.output_directory, MPI_COMM_WORLD);
  const std::string resumed_state = parameters.checkpoint.resume ? checkpoints.read_newest() : "";

  ModelDescription<dim> with_measures = description;
  if (!parameters.path_following.measure_first.empty())
    with_measures.measures.push_back(two_point_measure<dim>(parameters.path_following));
  dg->setup(with_measures);
  prepare_output_directory(parameters.output_directory);

  if (explicit_dynamics)
    {
      ExplicitSolver<dim> solver(*dg,
                                 parameters.solver,
                                 parameters.path_following.stop_force_fraction,
                                 parameters.output_directory,
                                 parameters.output_schedule,
                                 parameters.field_encoding,
                                 clock);
      if (parameters.checkpoint.resumable)
        solver.use_checkpoints(checkpoints);
      const unsigned int first_stage = resumed_state.empty() ? 0 : solver.resume(resumed_state);
      return run_stages(solver, scene, stages, figures, first_stage);
    }

  // Condense when the cohesive-face dofs are a small part of the problem.
  const double interface_dofs = dealii::Utilities::MPI::sum(
      double(dg->interface().n_faces() * dg->interface().dofs_per_face()), dg->communicator());
  using Strategy          = LinearSolverParameters::Strategy;
  const Strategy strategy = parameters.linear_solver.strategy;
  const bool     condense =
      strategy == Strategy::condensed ||
      (strategy == Strategy::automatic && parameters.path_following.viscous_stabilisation == 0. &&
       interface_dofs > 0. && interface_dofs <= 4000. &&
       interface_dofs <= 0.25 * dg->dof_handler().n_dofs());
  if (condense)
    {
      CondensedSystem<dim> system(*dg);
      return drive(system, scene, stages, figures, checkpoints, resumed_state);
    }
  SparseSystem<dim> system(*dg, parameters.linear_solver);
  return drive(system, scene, stages, figures, checkpoints, resumed_state);
}

template <int dim>
template <class System>
bool
Simulation<dim>::drive(System                                                           &system,
                       const std::string                                                &scene,
                       const std::vector<LoadStage>                                     &stages,
                       const std::function<void(const RunResults<dim> &, JsonObject &)> &figures,
                       Checkpoints       &checkpoints,
                       const std::string &resumed_state)
{
  QuasiStaticSolver<dim, typename System::VectorType> solver(system,
                                                             parameters.newton,
                                                             parameters.path_following,
                                                             parameters.output_directory,
                                                             parameters.output_schedule,
                                                             parameters.field_encoding,
                                                             clock);
  if (parameters.checkpoint.resumable)
    solver.use_checkpoints(checkpoints);
  const unsigned int first_stage = resumed_state.empty() ? 0 : solver.resume(resumed_state);
  const bool         finished    = run_stages(solver, scene, stages, figures, first_stage);
  if constexpr (std::is_same_v<System, SparseSystem<dim>>)
    {
      const TangentSolver::Statistics &spent = system.linear_statistics();
      solver.out() << "Sparse system: " << spent.factorisations << " factorisations, "
                   << spent.factorisation_seconds << " s; cohesive faces "
                   << system.cohesive_face_seconds() << " s (rank 0)" << std::endl;
      if (spent.reused_solves > 0)
        solver.out() << "Factorisation reuse: " << spent.reused_solves
                     << " solves by GMRES on earlier factors, " << spent.reuse_iterations
                     << " iterations; " << spent.reuse_fallbacks
                     << " attempts that did not converge and factorised" << std::endl;
    }
  return finished;
}

namespace
{
/// What a run did, for its closing line.
template <int dim, class VectorType>
std::string
work_done(const QuasiStaticSolver<dim, VectorType> &solver)
{
  return std::to_string(solver.steps()) + " steps, " + std::to_string(solver.total_iterations()) +
         " Newton iterations";
}

template <int dim>
std::string
work_done(const ExplicitSolver<dim> &solver)
{
  std::ostringstream text;
  text << solver.steps() << " time steps of " << solver.time_step() << " s";
  return text.str();
}
} // namespace

template <int dim>
template <class Solver>
bool
Simulation<dim>::run_stages(
    Solver                                                           &solver,
    const std::string                                                &scene,
    const std::vector<LoadStage>                                     &stages,
    const std::function<void(const RunResults<dim> &, JsonObject &)> &figures,
    const unsigned int                                                first_stage)
{
  solver.out() << "Scene '" << scene << "': " << dg->dof_handler().n_dofs() << " dofs, "
               << dg->dof_handler().get_triangulation().n_global_active_cells() << " cells, "
               << dealii::Utilities::MPI::sum(dg->interface().n_faces(), dg->communicator())
               << " cohesive faces, " << dg->n_bonded_faces() << " bonded faces" << std::endl;

  bool finished = true;
  for (unsigned int s = first_stage; s < stages.size(); ++s)
    if (!(finished = solver.run_stage(stages[s])))
      break;
  solver.write_fields();

  const RunResults<dim> results{*dg,
                                solver.peak().force,
                                solver.peak().displacement,
                                solver.current(),
                                dim == 2 ? dg->description().thickness : 1.,
                                solver.peak().forces};
  JsonObject            summary = solver.summary(scene, finished);
  JsonObject            scene_figures;
  figures(results, scene_figures);
  summary.add("figures", scene_figures);
  if (dealii::Utilities::MPI::this_mpi_process(dg->communicator()) == 0)
    write_json_file(parameters.output_directory + "/summary.json", summary);

  solver.out() << (finished ? "Finished: " : "Stopped: ") << solver.message() << " after "
               << work_done(solver) << ", " << solver.wall_seconds() << " s. Results in "
               << parameters.output_directory << "/" << std::endl;
  return finished;
}

template class Simulation<2>;
template class Simulation<3>;
} // namespace ljcz
