#include <ljcz/base/parameter_checks.h>
#include <ljcz/output/output_schedule.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace ljcz
{
namespace
{
// About 20 frames for a softening curve such as Mode I's (measured on the shipped
// scenes: 20 for mode_I.prm, 39 for mode_II.prm).
const char *const default_force_change       = "0.1";
const char *const default_crack_ratio_change = "0.05";
} // namespace

OutputSchedule::OutputSchedule()
    : force_change(std::stod(default_force_change)),
      crack_ratio_change(std::stod(default_crack_ratio_change))
{
}

OutputSchedule::OutputSchedule(const unsigned int interval) : OutputSchedule()
{
  this->interval = interval;
}

void
OutputSchedule::declare_parameters(dealii::ParameterHandler &prm)
{
  prm.declare_entry("Output interval",
                    "automatic",
                    dealii::Patterns::Anything(),
                    "When to write the solution and interface fields (solution.pvd, "
                    "interface.pvd): every this many steps, 0 = only the final state; or "
                    "automatic = when the force or the crack ratio has changed by more than "
                    "'Field output/Force change' or 'Crack ratio change', at each stage's "
                    "peak and at the end.");
  prm.enter_subsection("Field output");
  prm.declare_entry("Force change",
                    default_force_change,
                    dealii::Patterns::Double(0., 1.),
                    "Output interval = automatic: a frame when the force has changed by "
                    "more than this fraction of the stage's peak so far since the last "
                    "frame [-].");
  prm.declare_entry("Crack ratio change",
                    default_crack_ratio_change,
                    dealii::Patterns::Double(0., 1.),
                    "Output interval = automatic: a frame when the crack ratio (broken / "
                    "cohesive area) has changed by more than this since the last frame [-].");
  prm.leave_subsection();
}

void
OutputSchedule::parse_parameters(dealii::ParameterHandler &prm)
{
  const std::string value = prm.get("Output interval");
  if (value == "automatic")
    interval.reset();
  else
    {
      const bool is_count = !value.empty() && value.size() < 10 &&
                            std::all_of(value.begin(), value.end(), [](const char c) {
                              return c >= '0' && c <= '9';
                            });
      check_entry(is_count,
                  "Output interval",
                  value,
                  "automatic or a number of steps (0 = only the final state)");
      interval = std::stoul(value);
    }
  prm.enter_subsection("Field output");
  force_change       = prm.get_double("Force change");
  crack_ratio_change = prm.get_double("Crack ratio change");
  prm.leave_subsection();
}

void
OutputSchedule::start_stage()
{
  provisional_peak = false;
  reference_force  = 0.;
  stage_peak       = 0.;
}

std::optional<unsigned int>
OutputSchedule::frame_after(const ConvergedStep &step)
{
  std::optional<unsigned int> frame;
  if (interval)
    {
      if (*interval > 0 && step.step % *interval == 0)
        frame = n_frames++;
      last_step_has_frame = frame.has_value();
      return frame;
    }

  stage_peak     = std::max(stage_peak, std::abs(step.force));
  const bool due = std::abs(step.force - reference_force) > force_change * stage_peak ||
                   std::abs(step.crack_ratio - reference_crack_ratio) > crack_ratio_change;
  if (provisional_peak && step.new_peak)
    frame = n_frames - 1;
  else if (due || step.new_peak)
    frame = n_frames++;
  // The frame of a peak stays provisional until a higher peak replaces it, a change
  // makes it due, or the force falls (then it is the peak).
  provisional_peak = frame && !due && step.new_peak;
  if (due)
    {
      reference_force       = step.force;
      reference_crack_ratio = step.crack_ratio;
    }
  last_step_has_frame = frame.has_value();
  return frame;
}

std::optional<unsigned int>
OutputSchedule::final_frame()
{
  if (last_step_has_frame)
    return {};
  last_step_has_frame = true;
  return n_frames++;
}
} // namespace ljcz
