#ifndef ljcz_output_run_summary_h
#define ljcz_output_run_summary_h

#include <ljcz/base/json_writer.h>
#include <ljcz/model/dg_model.h>
#include <ljcz/solver/state_figures.h>

#include <deal.II/base/timer.h>

#include <string>

namespace ljcz
{
/// How a run got where it is, for summary.json.
struct RunTally
{
  bool         converged = false;
  std::string  message;
  unsigned int steps             = 0;
  unsigned int newton_iterations = 0;
  double       wall_seconds      = 0.;
};

/**
 * The entries of summary.json every solver writes (doc/outputs.md), in the documented
 * order: the run, its peak, the energies of `figures` and their `energy_balance_error`,
 * and the size of `model`. A solver adds its own entries after these, then timings().
 */
template <int dim>
JsonObject
run_summary(const DGModel<dim> &model,
            const std::string  &scene,
            const RunTally     &tally,
            const StateFigures &figures,
            const PeakRecord   &peak,
            double              energy_balance_error);

/// The wall time of every timer section, summary.json's "timings".
JsonObject
timings(const dealii::TimerOutput &timers);
} // namespace ljcz

#endif
