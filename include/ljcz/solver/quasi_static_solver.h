#ifndef ljcz_solver_quasi_static_solver_h
#define ljcz_solver_quasi_static_solver_h

#include <ljcz/base/json_writer.h>
#include <ljcz/output/checkpoint.h>
#include <ljcz/output/field_output.h>
#include <ljcz/output/history_recorder.h>
#include <ljcz/output/output_schedule.h>
#include <ljcz/solver/bordered_newton.h>
#include <ljcz/solver/energy_ledger.h>
#include <ljcz/solver/equilibrium_system.h>
#include <ljcz/solver/load_stage.h>
#include <ljcz/solver/path_constraint.h>
#include <ljcz/solver/solver_parameters.h>
#include <ljcz/solver/state_figures.h>
#include <ljcz/solver/step_control.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ljcz
{
/**
 * Quasi-static load stepping: each load stage is followed step by step, every step
 * solved by bordered Newton under the constraint StepControl picks, converged steps
 * reviewed (peak resolution, energy consistency) before they are committed and
 * recorded, failed ones retried smaller. History is committed only for converged
 * steps. Writes history.csv row by row and the fields when the OutputSchedule says;
 * summary() gives the common keys of summary.json.
 */
template <int dim, class VectorType> class QuasiStaticSolver
{
public:
  using System = EquilibriumSystem<dim, VectorType>;

  QuasiStaticSolver(System                        &system,
                    const NewtonParameters        &newton,
                    const PathFollowingParameters &stepping,
                    const std::string             &output_directory,
                    const OutputSchedule          &output_schedule,
                    const FieldEncoding           &field_encoding,
                    const dealii::Timer           &run_clock);

  /// Drive one stage; false when the run had to stop (message() says why).
  bool
  run_stage(const LoadStage &stage);

  /// Write checkpoints as `checkpoints` says, and one when a stop signal came.
  void
  use_checkpoints(Checkpoints &checkpoints)
  {
    this->checkpoints = &checkpoints;
  }

  /// Continue from a checkpoint's `state` (Checkpoints::read_newest()): returns the
  /// number of the stage it was taken in, which the next run_stage() continues; the
  /// stages before it are done.
  unsigned int
  resume(const std::string &state);

  /// Write the fields of the final state, unless the last step's frame is it.
  void
  write_fields();

  /// The common summary.json keys; the scene adds its figures.
  JsonObject
  summary(const std::string &scene, bool converged) const;

  const std::string &
  message() const
  {
    return stop_message;
  }

  const StateFigures &
  current() const
  {
    return figures;
  }

  /// The peak of the last stage.
  const PeakRecord &
  peak() const
  {
    return stage_peak;
  }

  unsigned int
  steps() const
  {
    return n_steps;
  }

  unsigned int
  total_iterations() const
  {
    return n_iterations;
  }

  double
  wall_seconds() const
  {
    return clock.wall_time();
  }

  dealii::ConditionalOStream &
  out()
  {
    return pcout;
  }

private:
  /// What became of one attempt at a step, after its review.
  enum class Verdict
  {
    /// Converged and consistent: commit it.
    accept,
    /// Converged, but redone differently (the review restored the state and chose).
    redo,
    /// Failed or turned down: cut back.
    reject
  };

  /// Between steps: write a checkpoint if one is due or a stop signal came (on any rank);
  /// true when the run has to stop for the signal.
  bool
  checkpoint_or_stop();

  /// Everything a run continues from (checkpoints): the committed state, the step
  /// control's, the records of the outputs.
  template <class Archive>
  void
  serialize(Archive &archive);

  /// Has the stage ended? true: finished, false: stopped; empty: go on.
  std::optional<bool>
  stage_end(const LoadStage &stage, double direction, double start_load);

  /// What to change in the prm file when the run stopped after a failed step of `failed_mode`.
  std::string
  advice_after_failure(StepMode failed_mode) const;

  /// The constraint of the next step (none: displacement control) and its mode.
  std::unique_ptr<PathConstraint<dim, VectorType>>
  plan_step(const LoadStage &stage, double direction, StepMode &step_mode, double &increment);

  /// Newton from the committed state, with the stage's load prescribed (`constraint`
  /// empty: incremented by `increment`) or bordered, and a servo if the stage has one.
  NewtonResult
  newton_step(const LoadStage                       &stage,
              const PathConstraint<dim, VectorType> *constraint,
              double                                 increment,
              unsigned int                           max_iterations,
              bool                                   watch_branches);

  /// Review a converged step before it is committed; `rejection` says why it was not.
  Verdict
  review(const LoadStage &stage, double direction, bool converged, std::string &rejection);

  /// Commit the step just computed and write its history row; `displacement_step`: was it
  /// solved without a path constraint (so that the next step may be predicted from it)?
  void
  record_step(const LoadStage &stage, const NewtonResult &result, bool displacement_step);

  /// Write the fields of the last converged state as frame `frame`.
  void
  write_frame(unsigned int frame);

  /// The energies of the step just computed, from the last converged state (per the
  /// thickness like the figures).
  struct StepEnergies
  {
    /// Trapezoidal external work.
    double work = 0.;
    /// Change of the interface's stored energy, and what the faces dissipated.
    double interface_stored = 0., dissipated = 0.;
    /// What the dashpots of Viscous stabilisation took.
    double stabilisation = 0.;
    /// Change of everything stored and dissipated, bulk included, and the dashpots' work.
    double change = 0.;
  };
  StepEnergies
  step_energies() const;

  /// Does the trapezoidal work of the step just computed match the change of stored and
  /// dissipated energy (Path following/Energy tolerance of the larger of the two, or of
  /// the step's dissipation if `of_dissipation`)?
  bool
  energy_consistent(bool of_dissipation) const;

  /// Does the trapezoidal work of the step just computed match the change of stored and
  /// dissipated energy to Path following/Balance tolerance of the interface's share of it?
  bool
  balanced();

  /// The dashpots' work in the step just computed (per the thickness), trapezoidal as the
  /// external work: their force at the committed state and at the current one.
  double
  dashpot_work() const;

  /// Set the dashpots of the next step (none under a path constraint) from its increment.
  void
  set_dashpots(const PathConstraint<dim, VectorType> *constraint, double increment);

  /// The energy scale of dissipation increments: the external work so far.
  double
  work_scale() const;

  /// Back to the last converged state.
  void
  restore();

  /// The force column of the state just computed (not yet committed).
  double
  trial_force(const LoadStage &stage) const;

  /// The conjugates of the last evaluation.
  std::vector<double>
  current_conjugates() const;

  System                 &system;
  DGModel<dim>           &dg;
  NewtonParameters        newton_parameters;
  PathFollowingParameters stepping;
  OutputSchedule          frames;
  const double            thickness;

  const dealii::Timer        &clock;
  dealii::ConditionalOStream  pcout;
  mutable dealii::TimerOutput timers;

  BorderedNewton<dim, VectorType> newton;
  StepControl                     control;
  EnergyLedger                    ledger;

  VectorType x, x_committed;
  /// Path following/Viscous stabilisation: the lumped mass of the free dofs (zero on the
  /// prescribed ones; empty without dashpots) and the dashpots' c / dt in the step being
  /// computed and in the last committed one (0: none). The committed state carries the
  /// force committed_dashpot_rate x mass x x_change.
  VectorType dashpot_mass;
  double     dashpot_rate = 0., committed_dashpot_rate = 0.;
  /// The change of x in the last committed step, and that step's load increment where it
  /// was a displacement step of the current stage (else 0): the next one's prediction.
  VectorType x_change;
  double     change_increment = 0.;
  /// The load factors of the state being computed.
  std::vector<double> loads;
  /// The model's measures (history columns; 'two-point' controls the first) as
  /// a . x + b . lambda: constant, the measures being linear.
  std::vector<VectorType>          measure_gradients;
  std::vector<std::vector<double>> measure_load_weights;

  StateFigures figures;
  PeakRecord   stage_peak;
  /// Slope of |force| over the stage's load factor in the last step.
  double last_slope = 0.;
  /// What the trapezoidal work missed in the last unbalanced try of the current step, -1
  /// after a recorded step.
  double last_imbalance = -1.;
  /// The energy the last recorded step released (per the thickness).
  double       step_release = 0.;
  double       travelled    = 0.;
  unsigned int n_steps      = 0;
  unsigned int n_iterations = 0;
  std::string  stop_message;
  /// The stages begun, and the current one's load factor at its start.
  unsigned int stages_started   = 0;
  double       stage_start_load = 0.;
  /// resume() has set the state in the middle of a stage: the next run_stage() goes on.
  bool         resuming    = false;
  Checkpoints *checkpoints = nullptr;

  HistoryRecorder  history;
  FieldOutput<dim> fields;
};
} // namespace ljcz

#endif
