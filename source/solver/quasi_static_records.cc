// What the quasi-static solver keeps of a step: the committed state and its history row, the
// field frames, the summary, and the checkpoints a run is resumed from.
#include <ljcz/base/binary_archive.h>
#include <ljcz/output/run_summary.h>
#include <ljcz/solver/quasi_static_solver.h>

#include <deal.II/base/mpi.h>
#include <deal.II/lac/vector.h>

#include <cmath>

namespace ljcz
{
template <int dim, class VectorType>
bool
QuasiStaticSolver<dim, VectorType>::checkpoint_or_stop()
{
  const std::string message = ljcz::checkpoint_or_stop(
      checkpoints,
      n_steps,
      clock.wall_time(),
      dg.communicator(),
      timers,
      [this]() {
        BinaryWriter archive;
        serialize(archive);
        return archive.bytes();
      },
      "after step " + std::to_string(n_steps));
  if (message.empty())
    return false;
  stop_message = message;
  return true;
}

template <int dim, class VectorType>
template <class Archive>
void
QuasiStaticSolver<dim, VectorType>::serialize(Archive &archive)
{
  // A mesh rebuilt from the prm must be the one the state belongs to, on every rank.
  const std::uint64_t fingerprint = mesh_fingerprint(dg);
  std::uint64_t       stored      = fingerprint;

  archive &stored;
  AssertThrow(dealii::Utilities::MPI::min(stored == fingerprint ? 1 : 0, dg.communicator()) == 1,
              dealii::ExcMessage("Checkpoint/Resume = true: the mesh built from the prm is not "
                                 "the checkpoint's (its dofs, cells or partition differ)"));

  // Locally owned values: the layout is the mesh's, checked above.
  for (VectorType *vector : {&x_committed, &x_change})
    {
      std::vector<double> values(vector->begin(), vector->end());
      archive            &values;
      if constexpr (Archive::loading)
        {
          AssertThrow(values.size() == std::size_t(vector->end() - vector->begin()),
                      dealii::ExcMessage("a checkpoint's solution has another size"));
          std::copy(values.begin(), values.end(), vector->begin());
        }
    }

  archive &stages_started &stage_start_load &loads &figures &stage_peak &last_slope &last_imbalance
      &step_release &travelled &n_steps &n_iterations &stop_message &change_increment
          &committed_dashpot_rate;

  CohesiveInterface<dim> &points = dg.interface();

  archive &control &ledger &newton &frames &fields &points &history;

  archive_scene_state(archive, dg.description());
}

template <int dim, class VectorType>
unsigned int
QuasiStaticSolver<dim, VectorType>::resume(const std::string &state)
{
  BinaryReader archive(state);
  serialize(archive);
  AssertThrow(archive.at_end(), dealii::ExcMessage("a checkpoint holds more than a state"));
  // The next step would start from the tangent factorised at the end of the last one:
  // the last evaluation again, from the history before that step, gives it bit for bit.
  if (newton.tangent_is_current())
    {
      CohesiveInterface<dim> &interface = dg.interface();
      interface.uncommit();
      system.evaluate(x_committed, ledger.committed_factors(), true);
      interface.commit();
    }
  x        = x_committed;
  loads    = ledger.committed_factors();
  resuming = true;
  pcout << "Resumed from the checkpoint after step " << n_steps << std::endl;
  return stages_started - 1;
}

template <int dim, class VectorType>
void
QuasiStaticSolver<dim, VectorType>::record_step(const LoadStage    &stage,
                                                const NewtonResult &result,
                                                const bool          displacement_step)
{
  figures.dissipation_stabilisation += dashpot_work();
  committed_dashpot_rate            = dashpot_rate;
  CohesiveInterface<dim> &interface = dg.interface();
  interface.commit();
  const unsigned int k = stage.load;
  x_change             = x;
  x_change -= x_committed;
  change_increment = displacement_step ? loads[k] - ledger.committed_factors()[k] : 0.;
  x_committed      = x;

  travelled += std::abs(loads[k] - ledger.committed_factors()[k]);
  ledger.commit(loads, current_conjugates());
  const std::vector<double> &conjugates = ledger.committed_conjugates();

  const InterfaceTotals totals       = interface.totals(dg.communicator());
  const double          load_before  = figures.load_factor;
  const double          force_before = figures.force;
  figures.load_factor                = loads[k];
  if (dg.is_displacement_load(k))
    {
      figures.displacement = loads[k];
      figures.force        = conjugates[k] * thickness;
    }
  else
    {
      // Mean displacement along the traction, and the total applied force.
      figures.displacement = conjugates[k] / dg.traction_area(k);
      figures.force        = loads[k] * dg.traction_area(k) * thickness;
    }
  figures.crack_ratio          = totals.area > 0. ? totals.broken_area / totals.area : 0.;
  figures.work_external        = ledger.work_external();
  figures.energy_elastic       = system.elastic_energy() * thickness;
  figures.energy_interface     = totals.stored_energy * thickness;
  figures.dissipation_cohesive = totals.dissipation_cohesive * thickness;
  figures.dissipation_friction = totals.dissipation_friction * thickness;
  last_imbalance               = -1.;
  last_slope                   = (std::abs(figures.force) - std::abs(force_before)) /
               std::max(std::abs(figures.load_factor - load_before), 1e-300);
  const bool new_peak = std::abs(figures.force) > stage_peak.force;
  if (new_peak)
    {
      stage_peak.forces.resize(loads.size());
      for (unsigned int j = 0; j < loads.size(); ++j)
        stage_peak.forces[j] =
            (dg.is_displacement_load(j) ? conjugates[j] : loads[j] * dg.traction_area(j)) *
            thickness;
      stage_peak.force        = std::abs(figures.force);
      stage_peak.displacement = figures.displacement;
    }

  ++n_steps;
  n_iterations += result.iterations;

  HistoryRow row;
  row.step       = n_steps;
  row.time       = travelled / stepping.loading_velocity;
  row.iterations = result.iterations;
  row.residual   = result.residual;
  row.wall       = clock.wall_time();
  row.figures    = figures;
  for (unsigned int j = 0; j < loads.size(); ++j)
    row.load_columns.insert(row.load_columns.end(),
                            {loads[j],
                             dg.is_displacement_load(j) ? conjugates[j] * thickness
                                                        : conjugates[j] / dg.traction_area(j)});
  // Collective (distributed dot products).
  for (unsigned int m = 0; m < measure_gradients.size(); ++m)
    row.measures.push_back(MeasureConstraint<dim, VectorType>::measure(
        measure_gradients[m], measure_load_weights[m], x, loads));
  if (dashpot_mass.size() > 0)
    row.extras = {figures.dissipation_stabilisation};
  history.record(row);

  if (dg.description().after_step)
    dg.description().after_step(new_peak, figures.force, figures.displacement);
  if (const auto frame =
          frames.frame_after({n_steps, figures.force, figures.crack_ratio, new_peak}))
    write_frame(*frame);
}

template <int dim, class VectorType>
void
QuasiStaticSolver<dim, VectorType>::write_fields()
{
  if (const auto frame = frames.final_frame())
    write_frame(*frame);
}

template <int dim, class VectorType>
void
QuasiStaticSolver<dim, VectorType>::write_frame(const unsigned int frame)
{
  dealii::TimerOutput::Scope scope(timers, "output");
  system.evaluate(x_committed, ledger.committed_factors(), false);
  fields.write(frame, travelled / stepping.loading_velocity, system.displacement());
}

template <int dim, class VectorType>
JsonObject
QuasiStaticSolver<dim, VectorType>::summary(const std::string &scene, const bool converged) const
{
  const double balance = std::abs(figures.work_external - figures.energy_accounted()) /
                         std::max(std::abs(figures.work_external), 1e-300);

  JsonObject json = run_summary(dg,
                                scene,
                                {converged, stop_message, n_steps, n_iterations, clock.wall_time()},
                                figures,
                                stage_peak,
                                balance);

  if (dashpot_mass.size() > 0)
    json.add("viscous_stabilisation", stepping.viscous_stabilisation)
        .add("dissipation_stabilisation", figures.dissipation_stabilisation);
  json.add("timings", timings(timers));
  return json;
}

// The members the other files of the solver, and its users, call.
#define LJCZ_INSTANTIATE(dim, VectorType)                                                          \
  template bool         QuasiStaticSolver<dim, VectorType>::checkpoint_or_stop();                  \
  template unsigned int QuasiStaticSolver<dim, VectorType>::resume(const std::string &);           \
  template void         QuasiStaticSolver<dim, VectorType>::record_step(                           \
      const LoadStage &, const NewtonResult &, bool);                                      \
  template void       QuasiStaticSolver<dim, VectorType>::write_fields();                          \
  template JsonObject QuasiStaticSolver<dim, VectorType>::summary(const std::string &, bool) const;
LJCZ_INSTANTIATE(2, dealii::Vector<double>)
LJCZ_INSTANTIATE(3, dealii::Vector<double>)
LJCZ_INSTANTIATE(2, dealii::TrilinosWrappers::MPI::Vector)
LJCZ_INSTANTIATE(3, dealii::TrilinosWrappers::MPI::Vector)
#undef LJCZ_INSTANTIATE
} // namespace ljcz
