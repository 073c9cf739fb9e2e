// The review of a converged quasi-static step before it is committed: force targets, peaks
// and limit points resolved, energy steps kept on the path, the step's energies balanced.
#include <ljcz/base/number_text.h>
#include <ljcz/solver/quasi_static_solver.h>

#include <deal.II/lac/vector.h>

#include <cmath>

namespace ljcz
{
template <int dim, class VectorType>
typename QuasiStaticSolver<dim, VectorType>::Verdict
QuasiStaticSolver<dim, VectorType>::review(const LoadStage &stage,
                                           const double     direction,
                                           bool             converged,
                                           std::string     &rejection)
{
  const unsigned int k            = stage.load;
  const StepMode     mode         = control.mode();
  const bool         displacement = mode == StepMode::displacement;
  const double       step         = loads[k] - ledger.committed_factors()[k];

  // A force target: aim the step that would overshoot it by a secant.
  if (converged && displacement && std::isfinite(stage.target_force) &&
      std::abs(trial_force(stage)) > std::abs(stage.target_force) * (1. + 1e-6))
    {
      const double F0 = std::abs(figures.force), F1 = std::abs(trial_force(stage));
      const double aimed = std::abs(step) * (std::abs(stage.target_force) - F0) / (F1 - F0);
      restore();
      control.increment(StepMode::displacement) = std::max(aimed, stepping.minimum_increment);
      return Verdict::redo;
    }
  // A brittle interface reaches its peak within a small fraction of the load factor
  // (stiff compared with the bulk, it takes only a little of the grip motion before its
  // peak, all of it at its peak): the step that carries points past their peak is aimed
  // back, so that the peak is sampled within Peak overshoot of the peak opening.
  if (converged && displacement && std::abs(step) > stepping.minimum_increment)
    {
      const auto crossing =
          dg.interface().peak_crossing(1. + 0.5 * stepping.peak_overshoot, dg.communicator());
      if (crossing.overshoot > stepping.peak_overshoot)
        {
          restore();
          control.increment(StepMode::displacement) =
              std::max(crossing.aimed_fraction * std::abs(step), stepping.minimum_increment);
          return Verdict::redo;
        }
    }
  // Approaching a maximum of the force the response bends: a step whose slope falls
  // below half the last one (or turns negative) is redone finer until it is shorter
  // than the peak resolution, so no step jumps over the peak.
  const double slope =
      (std::abs(trial_force(stage)) - std::abs(figures.force)) / std::max(std::abs(step), 1e-300);
  if (converged && displacement && last_slope > 0. && slope < 0.5 * last_slope &&
      std::abs(step) > stepping.peak_resolution * std::abs(ledger.committed_factors()[k]))
    {
      restore();
      control.increment(StepMode::displacement) = 0.5 * std::abs(step);
      return Verdict::redo;
    }
  // The energy constraint also has elastic-unloading solutions far away; a step that
  // prescribes a release must open the interface further.
  if (converged && mode == StepMode::dissipation && !dg.interface().advances(dg.communicator()))
    {
      converged = false;
      rejection = "it does not open the interface further";
    }
  // Where an energy step moves the load factor forward by more than the largest
  // increment, the path is stable under displacement control, which follows it in
  // steps the trapezoidal work integrates well (the energy constraint would cross the
  // last of the softening, or the end of separation, in one step).
  if (converged && mode == StepMode::dissipation && control.overtakes(direction * step))
    {
      restore();
      control.hold_displacement_control();
      pcout << "    the path is stable: displacement control up to the next limit point"
            << std::endl;
      return Verdict::redo;
    }
  // The release (Q0 dP - P0 dQ) / 2 is what a step dissipates only to first order in the
  // step. Along a branch that reloads nearly linearly it stays about zero, so the
  // constraint is met only past the next peak, by a step that jumped over it and
  // dissipated more than any step may release (k0 / (E/h) = 1e3 in the stability
  // battery, reloading after its first faces broke: 2.7 J in one step for a release of
  // 0.072 J, at most 0.20 J, and the trapezoidal work missed 2.6 J of it, a quarter of
  // G x area). Such a step is told by its energies: a step that follows the path
  // dissipates what it releases up to the first-order error, which its trapezoidal work
  // balances, while this one dissipated more than the largest release beyond the energy
  // tolerance and its work misses much of that. It is redone, if it reloaded under
  // displacement control, which climbs to the next peak and resolves it, else with half
  // the release.
  if (converged && mode == StepMode::dissipation)
    {
      const double dissipated = step_energies().dissipated;
      const double largest    = control.largest_release(work_scale());
      if (dissipated > (1. + stepping.energy_tolerance) * largest && !energy_consistent(true))
        {
          const bool reloaded =
              direction * step > 0. && std::abs(trial_force(stage)) > std::abs(figures.force);
          pcout << "    the step dissipated " << scientific(dissipated, 3)
                << " J, more than the largest release " << scientific(largest, 3) << " J"
                << std::endl;
          if (reloaded)
            {
              restore();
              control.set_mode(StepMode::displacement);
              pcout << "    it reloaded: back to displacement control" << std::endl;
              return Verdict::redo;
            }
          converged = false;
          rejection = "it dissipated more than the largest release";
        }
    }
  // The trapezoidal work of the step misses the energy it stored and dissipated: the
  // step jumped over structure in the response. (Only under displacement control: the
  // path constraints size their steps by opening or energy, and their steps pass
  // turning points of the force, where the trapezoidal rule is poor by nature.)
  // Halved, it is redone; at the smallest increment it fails instead, so that the cutbacks
  // end the run (else the halving goes on past round-off: increments of 0 m once a
  // singular tangent had let a specimen free to move slide off its supports).
  if (converged && displacement && !energy_consistent(false))
    {
      if (std::abs(step) <= stepping.minimum_increment)
        {
          converged = false;
          rejection = "its work misses the energy it stored and dissipated, at Path "
                      "following/Minimum increment";
        }
      else
        {
          restore();
          double &increment = control.increment(mode);
          increment *= 0.5;
          pcout << "    step rejected by the energy check: increment " << scientific(increment, 3)
                << std::endl;
          return Verdict::redo;
        }
    }
  // The run's energy balance is the sum of what the trapezoidal rule misses in each
  // step, largest where the interface bends the path: near the peak of a brittle face,
  // down a snap-back and in the tail of the separation.
  if (converged && !balanced() && control.increment(mode) > control.smallest_increment())
    {
      restore();
      double &increment = control.increment(mode);
      increment         = std::max(0.5 * increment, control.smallest_increment());
      return Verdict::redo;
    }
  return converged ? Verdict::accept : Verdict::reject;
}

template <int dim, class VectorType>
double
QuasiStaticSolver<dim, VectorType>::work_scale() const
{
  return std::max(std::abs(figures.work_external), 1e-6 * control.fracture_energy_scale());
}

template <int dim, class VectorType>
typename QuasiStaticSolver<dim, VectorType>::StepEnergies
QuasiStaticSolver<dim, VectorType>::step_energies() const
{
  const InterfaceTotals totals = dg.interface().totals(dg.communicator());
  StepEnergies          step;
  step.work             = ledger.step_work(loads, current_conjugates());
  step.interface_stored = totals.stored_energy * thickness - figures.energy_interface;
  step.dissipated       = (totals.dissipation_cohesive + totals.dissipation_friction) * thickness -
                    (figures.dissipation_cohesive + figures.dissipation_friction);
  step.stabilisation = dashpot_work();
  step.change        = system.elastic_energy() * thickness - figures.energy_elastic +
                step.interface_stored + step.dissipated + step.stabilisation;
  return step;
}

template <int dim, class VectorType>
bool
QuasiStaticSolver<dim, VectorType>::energy_consistent(const bool of_dissipation) const
{
  const StepEnergies step  = step_energies();
  const double       scale = of_dissipation ? std::abs(step.dissipated)
                                            : std::max(std::abs(step.work), std::abs(step.change));
  return std::abs(step.work - step.change) <=
         stepping.energy_tolerance * scale + 1e-6 * control.fracture_energy_scale();
}

template <int dim, class VectorType>
bool
QuasiStaticSolver<dim, VectorType>::balanced()
{
  const StepEnergies step      = step_energies();
  const double       imbalance = std::abs(step.work - step.change);
  if (imbalance <=
      stepping.balance_tolerance * (std::abs(step.interface_stored) + std::abs(step.dissipated) +
                                    std::abs(step.stabilisation)) +
          1e-6 * control.fracture_energy_scale())
    return true;
  // Along a smooth path halving the step divides the trapezoidal error by about eight;
  // where it does not even halve it, the step holds a jump no step is short enough for
  // (a point that snaps open while its neighbours unload).
  const bool smooth = last_imbalance < 0. || imbalance < 0.5 * last_imbalance;
  last_imbalance    = imbalance;
  return !smooth;
}

// The members the step loop (quasi_static_solver.cc) calls.
#define LJCZ_INSTANTIATE(dim, VectorType)                                                          \
  template QuasiStaticSolver<dim, VectorType>::Verdict QuasiStaticSolver<dim, VectorType>::review( \
      const LoadStage &, double, bool, std::string &);                                             \
  template double QuasiStaticSolver<dim, VectorType>::work_scale() const;
LJCZ_INSTANTIATE(2, dealii::Vector<double>)
LJCZ_INSTANTIATE(3, dealii::Vector<double>)
LJCZ_INSTANTIATE(2, dealii::TrilinosWrappers::MPI::Vector)
LJCZ_INSTANTIATE(3, dealii::TrilinosWrappers::MPI::Vector)
#undef LJCZ_INSTANTIATE
} // namespace ljcz
