// The quasi-static step loop: each stage followed step by step, every step planned, solved
// by Newton and, after its review (quasi_static_review.cc), committed and recorded
// (quasi_static_records.cc) or cut back.
#include <ljcz/base/number_text.h>
#include <ljcz/model/lumped_mass.h>
#include <ljcz/solver/quasi_static_solver.h>

#include <deal.II/base/mpi.h>
#include <deal.II/lac/vector.h>

#include <cmath>
#include <type_traits>

namespace ljcz
{
namespace
{
template <int dim>
std::vector<bool>
displacement_loads(const DGModel<dim> &model)
{
  std::vector<bool> flags(model.description().n_loads);
  for (unsigned int k = 0; k < flags.size(); ++k)
    flags[k] = model.is_displacement_load(k);
  return flags;
}

/// The solver's own history columns.
std::vector<std::string>
extra_columns(const PathFollowingParameters &stepping)
{
  if (stepping.viscous_stabilisation > 0.)
    return {"dissipation_stabilisation"};
  return {};
}
} // namespace

template <int dim, class VectorType>
QuasiStaticSolver<dim, VectorType>::QuasiStaticSolver(System                        &system,
                                                      const NewtonParameters        &newton,
                                                      const PathFollowingParameters &stepping,
                                                      const std::string    &output_directory,
                                                      const OutputSchedule &output_schedule,
                                                      const FieldEncoding  &field_encoding,
                                                      const dealii::Timer  &run_clock)
    : system(system), dg(system.model()), newton_parameters(newton), stepping(stepping),
      frames(output_schedule), thickness(dim == 2 ? dg.description().thickness : 1.),
      clock(run_clock),
      pcout(std::cout, dealii::Utilities::MPI::this_mpi_process(dg.communicator()) == 0),
      timers(dg.communicator(), pcout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times),
      newton(system, newton_parameters, timers, pcout), control(this->stepping, pcout),
      ledger(displacement_loads(dg), thickness), history(output_directory + "/history.csv",
                                                         history_load_columns(dg),
                                                         history_measure_names(dg),
                                                         dg.communicator(),
                                                         pcout,
                                                         extra_columns(stepping)),
      fields(dg, output_directory, field_encoding)
{
  system.initialize_vector(x);
  system.initialize_vector(x_committed);
  system.initialize_vector(x_change);
  if (stepping.viscous_stabilisation > 0.)
    {
      if constexpr (std::is_same_v<VectorType, typename DGModel<dim>::VectorType>)
        {
          system.initialize_vector(dashpot_mass);
          assemble_lumped_mass(dg, dg.material().density, dashpot_mass);
          for (const ConstrainedDof &dof : dg.constrained_dofs())
            dashpot_mass[dof.index] = 0.;
          dashpot_mass.compress(dealii::VectorOperation::insert);
        }
      else
        AssertThrow(false, dealii::ExcMessage("internal: dashpots need the sparse system"));
    }
  loads.assign(dg.description().n_loads, 0.);
  const unsigned int n_measures = dg.description().measures.size();
  measure_gradients.resize(n_measures);
  measure_load_weights.resize(n_measures);
  for (unsigned int m = 0; m < n_measures; ++m)
    system.measure_functional(m, measure_gradients[m], measure_load_weights[m]);
  AssertThrow(stepping.control != PathFollowingParameters::Control::two_point || n_measures > 0,
              dealii::ExcMessage("internal: control 'two-point' without a measure"));
}

template <int dim, class VectorType>
std::vector<double>
QuasiStaticSolver<dim, VectorType>::current_conjugates() const
{
  std::vector<double> conjugates(loads.size());
  for (unsigned int j = 0; j < loads.size(); ++j)
    conjugates[j] = system.conjugate(j);
  return conjugates;
}

template <int dim, class VectorType>
bool
QuasiStaticSolver<dim, VectorType>::run_stage(const LoadStage &stage)
{
  const unsigned int k       = stage.load;
  const bool         resumed = std::exchange(resuming, false);
  if (!resumed)
    stage_start_load = ledger.committed_factors()[k];
  const double start_load = stage_start_load;
  const double direction  = stage.target >= start_load ? 1. : -1.;
  AssertThrow(!stage.has_servo() || (stage.servo_load < loads.size() && stage.servo_load != k &&
                                     dg.is_displacement_load(stage.servo_load)),
              dealii::ExcMessage("internal: a servo needs another, displacement load"));

  if (!resumed)
    {
      ++stages_started;
      control.start_stage(stage,
                          std::max(dg.cohesive_law().nominal_inputs().mode_I_fracture_energy,
                                   dg.cohesive_law().nominal_inputs().mode_II_fracture_energy) *
                              dg.interface().totals(dg.communicator()).area * thickness);
      frames.start_stage();
      change_increment = 0.;
      // The peak, the slope and the force columns are those of this stage's load.
      stage_peak    = PeakRecord();
      last_slope    = 0.;
      figures.force = dg.is_displacement_load(k)
                          ? ledger.committed_conjugates()[k] * thickness
                          : ledger.committed_factors()[k] * dg.traction_area(k) * thickness;
      dg.interface().set_reference_jumps();
    }
  pcout << "Stage '" << stage.name
        << "' (control: " << PathFollowingParameters::name(stepping.control) << ")"
        << (resumed ? ", resumed after step " + std::to_string(n_steps) : std::string())
        << std::endl;

  while (true)
    {
      if (const std::optional<bool> finished = stage_end(stage, direction, start_load))
        return *finished;
      if (checkpoint_or_stop())
        return false;

      StepMode     step_mode  = StepMode::displacement;
      double       increment  = 0.;
      const auto   constraint = plan_step(stage, direction, step_mode, increment);
      const bool   watch      = step_mode == StepMode::dissipation;
      NewtonResult result =
          newton_step(stage, constraint.get(), increment, newton_parameters.max_iterations, watch);
      const bool cycled = !result.converged && result.branches_cycled;
      // Retry with secant tangents in softening before cutting the step back; not where the
      // load factor is prescribed: there a failure is a snap-back or too long a step, and
      // none of the 117 such retries of the test suite (scene_ucs aside) converged; of the
      // energy and measure steps' retries 43 of 91 did.
      if (!result.converged && step_mode != StepMode::displacement)
        {
          restore();
          dg.interface().use_secant_softening(true);
          result = newton_step(
              stage, constraint.get(), increment, 4 * newton_parameters.max_iterations, watch);
          dg.interface().use_secant_softening(false);
          newton.invalidate_tangent();
        }

      std::string   rejection;
      const Verdict verdict = review(stage, direction, result.converged, rejection);
      if (verdict == Verdict::redo)
        continue;
      if (verdict == Verdict::accept)
        {
          RecordedStep recorded;
          recorded.iterations         = result.iterations;
          recorded.advance            = direction * (loads[k] - ledger.committed_factors()[k]);
          recorded.force_before       = figures.force;
          recorded.dissipation_before = figures.dissipation_cohesive;
          step_release =
              stepping.energy_measure == PathFollowingParameters::EnergyMeasure::dissipation
                  ? dg.interface().dissipation_since_commit(dg.communicator()) * thickness
                  : ledger.release_since_commit(loads, current_conjugates());
          record_step(stage, result, constraint == nullptr);
          recorded.force_after       = figures.force;
          recorded.dissipation_after = figures.dissipation_cohesive;
          recorded.release           = step_release;
          recorded.peak              = stage_peak.force;
          control.after_success(recorded, work_scale());
          continue;
        }

      restore();
      const std::string failure =
          !result.linear_failure.empty() ? result.linear_failure
          : rejection.empty()
              ? "Newton did not converge (|R| = " + scientific(result.residual, 2) + ")"
              : "step rejected: " + rejection;
      if (!control.after_failure(step_mode, cycled, step_release, work_scale(), failure))
        {
          stop_message =
              (rejection.empty() ? "Newton did not converge" : "no step accepted") +
              std::string(" at step ") + std::to_string(n_steps + 1) + " (stage '" + stage.name +
              "', load factor " + scientific(ledger.committed_factors()[k]) + ", residual " +
              scientific(result.residual, 2) + ") after " + std::to_string(control.cutbacks()) +
              " cutbacks of the increment" + (rejection.empty() ? "" : " (" + rejection + ")") +
              ". " +
              (result.linear_failure.empty() ? advice_after_failure(step_mode)
                                             : "The last failure: " + result.linear_failure);
          return false;
        }
    }
}

template <int dim, class VectorType>
std::string
QuasiStaticSolver<dim, VectorType>::advice_after_failure(const StepMode failed_mode) const
{
  using Control = PathFollowingParameters::Control;
  if (stepping.control == Control::displacement)
    return "The response may snap back here, which displacement control cannot follow: set "
           "Path following/Control = automatic";
  const std::string more_iterations = "Nonlinear solver/Maximum iterations = " +
                                      std::to_string(2 * newton_parameters.max_iterations);
  if (failed_mode == StepMode::dissipation)
    return "Try smaller energy steps, Path following/Maximum dissipation increment = " +
           scientific(0.3 * stepping.maximum_dissipation_increment, 2) +
           " and Initial dissipation increment = " +
           scientific(0.3 * stepping.initial_dissipation_increment, 2) + ", or " + more_iterations;
  return "Try smaller steps, Path following/Maximum increment = " +
         scientific(0.25 * stepping.maximum_increment, 2) + ", or " + more_iterations;
}

template <int dim, class VectorType>
std::optional<bool>
QuasiStaticSolver<dim, VectorType>::stage_end(const LoadStage &stage,
                                              const double     direction,
                                              const double     start_load)
{
  const double committed = ledger.committed_factors()[stage.load];
  if (stage.until_separation && figures.crack_ratio >= 1. - 1e-12)
    {
      stop_message = "complete separation (crack ratio 1)";
      return true;
    }
  const double remaining = stage.target - committed;
  if (direction * remaining <= 1e-12 * std::max(1., std::abs(stage.target)))
    {
      stop_message = "stage '" + stage.name + "' reached its target load";
      return true;
    }
  if (stage_peak.force > 0. && std::abs(figures.force) < stage_peak.force)
    {
      if (stepping.stop_force_fraction > 0. &&
          std::abs(figures.force) <= stepping.stop_force_fraction * stage_peak.force)
        {
          stop_message = "the force fell below " + scientific(stepping.stop_force_fraction, 2) +
                         " of its peak after the peak";
          return true;
        }
      if (direction * (committed - start_load) <= 0. && n_steps > 0)
        {
          stop_message = "the load factor returned to its start value after the peak";
          return true;
        }
    }
  if (std::isfinite(stage.target_force) &&
      std::abs(figures.force) >= std::abs(stage.target_force) * (1. - 1e-6))
    {
      stop_message = "stage '" + stage.name + "' reached its target force";
      return true;
    }
  if (n_steps >= stepping.maximum_steps)
    {
      stop_message = "stopped at the step limit (Path following/Maximum steps = " +
                     std::to_string(stepping.maximum_steps) + "). To go on: set Maximum steps = " +
                     std::to_string(2 * stepping.maximum_steps) +
                     ", or a larger Path following/Maximum increment (now " +
                     scientific(stepping.maximum_increment, 2) + ")";
      return false;
    }
  return {};
}

template <int dim, class VectorType>
std::unique_ptr<PathConstraint<dim, VectorType>>
QuasiStaticSolver<dim, VectorType>::plan_step(const LoadStage &stage,
                                              const double     direction,
                                              StepMode        &step_mode,
                                              double          &increment)
{
  const unsigned int k                 = stage.load;
  const double       remaining         = stage.target - ledger.committed_factors()[k];
  const auto         displacement_step = [&]() {
    step_mode = StepMode::displacement;
    increment =
        direction * std::min(control.increment(StepMode::displacement), std::abs(remaining));
    return nullptr;
  };

  if (control.mode() == StepMode::displacement)
    return displacement_step();
  if (control.mode() == StepMode::dissipation)
    {
      step_mode            = StepMode::dissipation;
      const double release = control.increment(StepMode::dissipation) / thickness;
      if (stepping.energy_measure == PathFollowingParameters::EnergyMeasure::dissipation)
        return std::make_unique<DissipationConstraint<dim, VectorType>>(
            k, dg.interface(), dg.communicator(), release);
      return std::make_unique<EnergyReleaseConstraint<dim, VectorType>>(k, ledger, release);
    }

  VectorType          gradient;
  std::vector<double> load_weights;
  if (control.chosen() == PathFollowingParameters::Control::two_point)
    {
      gradient     = measure_gradients[0];
      load_weights = measure_load_weights[0];
    }
  else
    {
      // Automatic control follows whichever jump has gone further towards its peak.
      bool slip = control.chosen() == PathFollowingParameters::Control::slip;
      if (control.chosen() == PathFollowingParameters::Control::automatic)
        {
          const auto &interface = dg.interface();
          slip                  = interface.largest_jump(true, dg.communicator()).since_reference /
                     interface.peak_jump(true) >
                 interface.largest_jump(false, dg.communicator()).since_reference /
                     interface.peak_jump(false);
        }
      const auto widest = dg.interface().largest_jump(slip, dg.communicator());
      if (widest.point == dealii::numbers::invalid_unsigned_int)
        {
          control.set_mode(StepMode::displacement);
          return displacement_step();
        }
      // Until the stage has opened or slipped a point, no point and no sense of the
      // jump says which way the stage loads: one step under displacement control.
      if (!(widest.since_reference > 0.))
        return displacement_step();
      system.jump_functional(widest.point, widest.direction, gradient, load_weights);
    }
  step_mode = StepMode::measure;
  // At the committed state (the step starts there).
  const double start = MeasureConstraint<dim, VectorType>::measure(
      gradient, load_weights, x_committed, ledger.committed_factors());
  return std::make_unique<MeasureConstraint<dim, VectorType>>(
      k, gradient, load_weights, start, control.increment(StepMode::measure));
}

template <int dim, class VectorType>
NewtonResult
QuasiStaticSolver<dim, VectorType>::newton_step(const LoadStage                       &stage,
                                                const PathConstraint<dim, VectorType> *constraint,
                                                const double                           increment,
                                                const unsigned int max_iterations,
                                                const bool         watch_branches)
{
  std::vector<const PathConstraint<dim, VectorType> *> borders;
  loads = ledger.committed_factors();
  if (constraint == nullptr)
    loads[stage.load] += increment;
  else
    borders.push_back(constraint);
  std::unique_ptr<ForceConstraint<dim, VectorType>> servo;
  if (stage.has_servo())
    {
      servo = std::make_unique<ForceConstraint<dim, VectorType>>(
          stage.servo_load, stage.servo_force / thickness, newton_parameters.residual_tolerance);
      borders.push_back(servo.get());
    }
  // The tangent of the last converged state was assembled with the history before the
  // commit. Under a path constraint it is the better start: it knows which points were
  // dissipating, where one assembled at the committed state sees them sticking or at
  // their kink (the SCB band's first energy step then found the elastic unloading root).
  // Under displacement control, where friction sticks again or faces unload after the
  // commit, it is not the new step's tangent (UCS cylinder, 20 mm: the first Newton
  // attempt of every third step failed after its 12 iterations, then converged in 6 from
  // a tangent assembled at the step's start). Where the factorisation waits for a solve,
  // a fresh tangent costs only its assembly, so such a step assembles its own.
  //
  // A displacement step after another of the same stage starts from the last step's change,
  // scaled to this increment, rather than from the committed state: where faces go into
  // contact or stick, Newton from the committed state spends its first iterations finding
  // which (UCS cylinder, 20 mm: 7 iterations a step before the peak, 3 from the prediction).
  // The predicted state is not the committed one, so its tangent is assembled there.
  set_dashpots(constraint, increment);
  x                    = x_committed;
  const bool predicted = constraint == nullptr && change_increment != 0.;
  if (predicted)
    x.add(increment / change_increment, x_change);
  if (constraint == nullptr && (predicted || system.factorises_on_demand()))
    newton.invalidate_tangent();
  return newton.solve(x, loads, borders, max_iterations, watch_branches, predicted);
}

template <int dim, class VectorType>
void
QuasiStaticSolver<dim, VectorType>::set_dashpots(const PathConstraint<dim, VectorType> *constraint,
                                                 const double                           increment)
{
  if (dashpot_mass.size() == 0)
    return;
  // dt is the step's increment of the time column: a step cut back is damped harder.
  dashpot_rate =
      constraint == nullptr && increment != 0.
          ? stepping.viscous_stabilisation * stepping.loading_velocity / std::abs(increment)
          : 0.;
  system.set_dashpots(dashpot_rate > 0. ? &dashpot_mass : nullptr, dashpot_rate, &x_committed);
}

template <int dim, class VectorType>
double
QuasiStaticSolver<dim, VectorType>::dashpot_work() const
{
  if (dashpot_mass.size() == 0)
    return 0.;
  VectorType change = x;
  change -= x_committed;
  VectorType weighted = change;
  weighted.scale(dashpot_mass);
  return 0.5 *
         (committed_dashpot_rate * (weighted * x_change) + dashpot_rate * (weighted * change)) *
         thickness;
}

template <int dim, class VectorType>
void
QuasiStaticSolver<dim, VectorType>::restore()
{
  x     = x_committed;
  loads = ledger.committed_factors();
  dg.interface().reset_trial();
  newton.invalidate_tangent();
}

template <int dim, class VectorType>
double
QuasiStaticSolver<dim, VectorType>::trial_force(const LoadStage &stage) const
{
  return (dg.is_displacement_load(stage.load) ? system.conjugate(stage.load)
                                              : loads[stage.load] * dg.traction_area(stage.load)) *
         thickness;
}

template class QuasiStaticSolver<2, dealii::Vector<double>>;
template class QuasiStaticSolver<3, dealii::Vector<double>>;
template class QuasiStaticSolver<2, dealii::TrilinosWrappers::MPI::Vector>;
template class QuasiStaticSolver<3, dealii::TrilinosWrappers::MPI::Vector>;
} // namespace ljcz
