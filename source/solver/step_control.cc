#include <ljcz/base/number_text.h>
#include <ljcz/solver/step_control.h>

#include <algorithm>
#include <cmath>

namespace ljcz
{
namespace
{
/// Enlargements of the release of an energy step whose Newton solve cycles.
constexpr unsigned int maximum_enlargements = 3;
} // namespace

StepControl::StepControl(const PathFollowingParameters &parameters, dealii::ConditionalOStream &out)
    : parameters(parameters), out(out), choice(parameters.control),
      may_dissipate(choice == Control::dissipation || choice == Control::automatic)
{
}

void
StepControl::start_stage(const LoadStage &stage, const double fracture_energy_)
{
  fracture_energy = fracture_energy_;
  increment_displacement =
      stage.initial_increment > 0. ? stage.initial_increment : parameters.initial_increment;
  increment_measure = parameters.initial_increment;
  maximum_increment =
      stage.maximum_increment > 0. ? stage.maximum_increment : parameters.maximum_increment;
  // A point's jump cannot stand in for the load before the failure has chosen the
  // point: early in a stage the largest jumps are those the bulk and friction make
  // near the supports, whose sense need not follow the load (the most slipped point
  // of the sheared box moves the same way under either sense of push). A two-point
  // measure is the user's choice of what the load opens: it controls from the start.
  current          = choice == Control::two_point ? StepMode::measure : StepMode::displacement;
  holding          = false;
  fell_back        = false;
  crawling         = 0;
  last_iterations  = 0;
  accepted_in_mode = 0;
  n_cutbacks       = 0;
  cycled_failures  = 0;
  enlargements     = 0;
  release_at_first_cycle = 0.;
}

double &
StepControl::increment(const StepMode mode)
{
  return mode == StepMode::displacement ? increment_displacement
         : mode == StepMode::measure    ? increment_measure
                                        : increment_energy;
}

double
StepControl::smallest_increment() const
{
  return current == StepMode::dissipation ? 1e-12 * fracture_energy : parameters.minimum_increment;
}

double
StepControl::largest_release(const double work_scale) const
{
  return parameters.maximum_dissipation_increment * work_scale;
}

double
StepControl::first_release(const double release, const double work_scale) const
{
  return std::clamp(
      release, 1e-6 * fracture_energy, parameters.initial_dissipation_increment * work_scale);
}

void
StepControl::after_success(const RecordedStep &step, const double work_scale)
{
  n_cutbacks      = 0;
  cycled_failures = 0;
  enlargements    = 0;
  fell_back       = false;
  ++accepted_in_mode;

  double      &size = increment(current);
  const double largest =
      current == StepMode::dissipation ? largest_release(work_scale) : maximum_increment;
  // Newton takes a few iterations however short an energy step is where faces switch
  // between stick and slip or soften on their secant (Mode II at G_II = 1000 J/m^2 and 45
  // degrees: 4 or 5 at 4e-3 J of at most 10.7 J, for 2000 steps without an end): while a
  // grown release costs no more iterations than the last, it grows on.
  const bool effort_flat = current == StepMode::dissipation && accepted_in_mode > 1 &&
                           step.iterations <= parameters.target_iterations + 1 &&
                           step.iterations <= last_iterations;
  last_iterations = step.iterations;
  if (step.iterations <= parameters.target_iterations / 2 + 1 || effort_flat)
    size = std::min(1.5 * size, largest);
  else if (step.iterations > parameters.target_iterations)
    size = std::max(0.6 * size, smallest_increment());

  const bool dissipated = step.dissipation_after > step.dissipation_before;
  // Energy steps that spend their release on friction while the faces barely soften
  // (a sheared interface under high friction) move the load by a trace each: the path
  // is stable, and displacement control follows it.
  crawling = current == StepMode::dissipation && std::abs(step.advance) < 1e-3 * maximum_increment
                 ? crawling + 1
                 : 0;
  if (choice == Control::automatic && crawling >= 10)
    {
      crawling = 0;
      set_mode(StepMode::displacement);
      holding = true;
      out << "    the energy steps hardly move the load: displacement control up to the next "
             "limit point"
          << std::endl;
      return;
    }
  if (follows_point() && current == StepMode::displacement && dissipated)
    {
      set_mode(StepMode::measure);
      out << "    switching to " << PathFollowingParameters::name(choice) << " control"
          << std::endl;
    }
  else if (may_dissipate && !holding && current != StepMode::dissipation && dissipated &&
           step.release > 0.)
    {
      set_mode(StepMode::dissipation);
      increment_energy = first_release(step.release, work_scale);
      out << "    switching to dissipation control, increment " << scientific(increment_energy, 3)
          << " J" << std::endl;
    }
  else if (choice == Control::automatic && current == StepMode::dissipation && step.advance > 0. &&
           std::abs(step.force_after) > std::abs(step.force_before) && !dissipated &&
           std::abs(step.force_after) < 0.9 * step.peak)
    {
      set_mode(StepMode::displacement);
      out << "    the response hardens: back to displacement control" << std::endl;
    }
}

bool
StepControl::after_failure(const StepMode     step_mode,
                           const bool         cycled,
                           const double       last_release,
                           const double       work_scale,
                           const std::string &failure)
{
  holding = false;
  // Under displacement control near a limit point the path constraint can take over.
  if (follows_point() && current == StepMode::displacement)
    {
      set_mode(StepMode::measure);
      out << "    switching to " << PathFollowingParameters::name(choice)
          << " control at a limit point" << std::endl;
      return true;
    }
  // Where neither holds (a reloading branch whose next point snaps open: displacement
  // control jumps, and energy steps find only elastic unloading), the widest opening
  // grows by the increment, which passes the snap; energy steps take over after it.
  if (choice == Control::automatic && current == StepMode::displacement && fell_back)
    {
      set_mode(StepMode::measure);
      fell_back = false;
      out << "    switching to opening (or slip) control at a limit point" << std::endl;
      return true;
    }
  if (may_dissipate && current == StepMode::displacement && last_release > 0.)
    {
      set_mode(StepMode::dissipation);
      increment_energy = first_release(last_release, work_scale);
      out << "    switching to dissipation control at a limit point, increment "
          << scientific(increment_energy, 3) << " J" << std::endl;
      return true;
    }
  // Under the energy constraint, a Newton solve that keeps switching the same points
  // between loading past their kink and secant unloading may have no solution near the
  // committed state: with the point unloading the iterate opens it past its history,
  // with it loading it closes again. Then the point has to snap open, and the step
  // must contain the energy that releases; cutting the release back only lowers the
  // residual the iteration stalls at (the snap-back of k0 / (E/h) = 10 in the
  // stability battery: |R| 1.7e3, 3.9e2, 1.1e2, 38 N at 0.106, 0.053, 0.027 and
  // 0.013 J, never converging). Near a peak the cycling is often only a step too
  // long, so the release is cut back once first; if the halved step cycles as well,
  // the release is doubled from the first one, up to the largest allowed, and only
  // then cut back further.
  if (current == StepMode::dissipation && step_mode == StepMode::dissipation)
    {
      const double largest = largest_release(work_scale);
      cycled_failures += cycled ? 1 : 0;
      if (cycled && cycled_failures == 1)
        release_at_first_cycle = increment_energy;
      else if (cycled && enlargements < maximum_enlargements &&
               release_at_first_cycle * std::pow(2., enlargements) < largest)
        {
          ++enlargements;
          increment_energy = std::min(release_at_first_cycle * std::pow(2., enlargements), largest);
          out << "    Newton cycles between loading and unloading branches: enlarging "
                 "the release to "
              << scientific(increment_energy, 3) << " J" << std::endl;
          return true;
        }
      else if (enlargements > 0 && enlargements <= maximum_enlargements)
        {
          // Enlarging did not help: cut back on from the halved release.
          increment_energy = 0.5 * release_at_first_cycle;
          enlargements     = maximum_enlargements + 1;
        }
    }
  double &size = increment(step_mode);
  size *= 0.5;
  ++n_cutbacks;
  out << "    " << failure << ": cutting the increment to " << scientific(size, 3) << std::endl;
  if (current == StepMode::dissipation && n_cutbacks >= 4)
    {
      // Near the end of the softening the constraint degenerates (no energy left).
      set_mode(StepMode::displacement);
      fell_back = true;
      out << "    falling back to displacement control" << std::endl;
    }
  return n_cutbacks <= parameters.maximum_cutbacks && increment(current) >= smallest_increment();
}
} // namespace ljcz
