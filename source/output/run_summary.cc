#include <ljcz/output/run_summary.h>

#include <deal.II/base/mpi.h>

namespace ljcz
{
template <int dim>
JsonObject
run_summary(const DGModel<dim> &model,
            const std::string  &scene,
            const RunTally     &tally,
            const StateFigures &figures,
            const PeakRecord   &peak,
            const double        energy_balance_error)
{
  const InterfaceTotals totals    = model.interface().totals(model.communicator());
  const double          thickness = dim == 2 ? model.description().thickness : 1.;

  JsonObject json;
  json.add("scene", scene)
      .add("converged", tally.converged)
      .add("message", tally.message)
      .add("peak_force", peak.force)
      .add("displacement_at_peak", peak.displacement)
      .add("peak_traction", totals.area > 0. ? peak.force / (totals.area * thickness) : 0.)
      .add("dissipation_cohesive", figures.dissipation_cohesive)
      .add("dissipation_friction", figures.dissipation_friction)
      .add("work_external", figures.work_external)
      .add("energy_elastic", figures.energy_elastic)
      .add("energy_interface", figures.energy_interface)
      .add("energy_balance_error", energy_balance_error)
      .add("crack_ratio", figures.crack_ratio)
      .add("steps", tally.steps)
      .add("newton_iterations", tally.newton_iterations)
      .add("wall_seconds", tally.wall_seconds)
      .add("n_dofs", static_cast<unsigned long>(model.dof_handler().n_dofs()))
      .add("n_cells",
           static_cast<unsigned long>(
               model.dof_handler().get_triangulation().n_global_active_cells()))
      .add("n_cohesive_faces",
           dealii::Utilities::MPI::sum(model.interface().n_faces(), model.communicator()))
      .add("n_bonded_faces", model.n_bonded_faces())
      .add("cohesive_area", totals.area * thickness)
      .add("mpi_ranks", dealii::Utilities::MPI::n_mpi_processes(model.communicator()));
  return json;
}

JsonObject
timings(const dealii::TimerOutput &timers)
{
  JsonObject timing;
  for (const auto &[section, seconds] :
       timers.get_summary_data(dealii::TimerOutput::total_wall_time))
    timing.add(section, seconds);
  return timing;
}

template JsonObject
run_summary(const DGModel<2> &,
            const std::string &,
            const RunTally &,
            const StateFigures &,
            const PeakRecord &,
            double);
template JsonObject
run_summary(const DGModel<3> &,
            const std::string &,
            const RunTally &,
            const StateFigures &,
            const PeakRecord &,
            double);
} // namespace ljcz
