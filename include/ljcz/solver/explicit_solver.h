#ifndef ljcz_solver_explicit_solver_h
#define ljcz_solver_explicit_solver_h

#include <ljcz/base/json_writer.h>
#include <ljcz/model/dg_model.h>
#include <ljcz/output/checkpoint.h>
#include <ljcz/output/field_output.h>
#include <ljcz/output/history_recorder.h>
#include <ljcz/output/output_schedule.h>
#include <ljcz/solver/load_stage.h>
#include <ljcz/solver/solver_parameters.h>
#include <ljcz/solver/stable_time_step.h>
#include <ljcz/solver/state_figures.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

#include <Epetra_Export.h>
#include <Epetra_Import.h>
#include <Epetra_Vector.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ljcz
{
/**
 * The explicit dynamic baseline (the paper's CDEM scheme) on the DG model: central
 * differences M a = f_ext - K u - f_cohesive(u) + f_damping with the lumped mass, the bulk
 * matrix applied (never factorised) and the cohesive faces evaluated and committed every
 * step. Each stage drives its load factor at the loading velocity (a servo load follows
 * its force target by feedback); the step is a safety factor times the critical step
 * estimated at the start. Writes the history.csv columns of the quasi-static solver
 * (time is physical time, displacement the stage's grip displacement) with kinetic and
 * damping energy at the end, every History interval steps and at every stage end.
 *
 * The energy terms follow the scheme: the external work is the trapezoidal sum of the
 * reactions over the grip motion, the kinetic energy uses the mean of the half-step
 * velocities, the damping work the damping force on that mean velocity; their balance
 * with the stored and dissipated energies holds to O(dt^2) while the run is stable. A run
 * whose kinetic energy exceeds ten times the work put in has gone unstable and stops.
 *
 * Checkpoints and stop signals are taken at the history rows (a collective every time
 * step would cost more than the step).
 */
template <int dim> class ExplicitSolver
{
public:
  using VectorType = dealii::TrilinosWrappers::MPI::Vector;

  ExplicitSolver(DGModel<dim>           &model,
                 const SolverParameters &parameters,
                 double                  stop_force_fraction,
                 const std::string      &output_directory,
                 const OutputSchedule   &schedule,
                 const FieldEncoding    &encoding,
                 const dealii::Timer    &run_clock);

  /// Write checkpoints as `checkpoints` says, and one when a stop signal came.
  void
  use_checkpoints(Checkpoints &checkpoints)
  {
    this->checkpoints = &checkpoints;
  }

  /// Continue from a checkpoint's `state` (Checkpoints::read_newest()): returns the
  /// index of the stage it was taken in, which the next run_stage() continues.
  unsigned int
  resume(const std::string &state);

  /// Drive one stage; false when the run had to stop (message() says why).
  bool
  run_stage(const LoadStage &stage);

  /// Write the fields of the final state unless its row already has them.
  void
  write_fields();

  /// The common summary.json keys, the explicit ones added; the scene adds its figures.
  JsonObject
  summary(const std::string &scene, bool converged) const;

  const std::string &
  message() const
  {
    return stop_message;
  }

  /// The state of the last history row.
  const StateFigures &
  current() const
  {
    return figures;
  }

  /// The peak of the last stage, over every time step.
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

  double
  time_step() const
  {
    return dt;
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
  /// Has the stage ended at the current state? true: finished, false: stopped; empty: go on.
  std::optional<bool>
  stage_end(const LoadStage &stage, double direction);

  /// u = x + sum_k lambda_k g_k with its ghosts, the traction loads and K u at the current
  /// (x, loads).
  void
  update_displacement();

  /// The internal forces, reactions and cohesive histories at the current (x, loads); then
  /// the velocity update to the next half step with its kinetic and damping energy.
  void
  evaluate_and_accelerate();

  /// One time step of the stage: move, evaluate, accelerate.
  void
  advance(const LoadStage &stage, double direction);

  /// Is the state just computed still bounded?
  bool
  stable() const;

  /// Keep the stage's peak force (over every time step).
  void
  note_peak(const LoadStage &stage);

  /// Write the history row of the current state.
  void
  record(const LoadStage &stage);

  /// At a history row: write a checkpoint if one is due or a stop signal came (on any
  /// rank); true when the run is to stop.
  bool
  checkpoint_or_stop();

  /// Everything a run continues from (checkpoints): the displacement and velocity, the
  /// time step and its estimates, the load factors and reactions, the energy sums, the
  /// stage's start and peak, every cohesive point's history, the field series' records
  /// and the history rows so far.
  template <class Archive>
  void
  serialize(Archive &archive);

  /// Write the fields of the current state as frame `frame`.
  void
  write_frame(unsigned int frame);

  DGModel<dim>          &dg;
  const SolverParameters parameters;
  const double           stop_force_fraction;
  OutputSchedule         frames;
  const double           thickness;

  const dealii::Timer        &clock;
  dealii::ConditionalOStream  pcout;
  mutable dealii::TimerOutput timers;

  /// The free part of the displacement (zero on prescribed dofs), u = x + sum_k lambda_k g_k.
  VectorType                     x, u, u_ghosted;
  std::unique_ptr<Epetra_Import> ghost_import;
  /// The velocity at the half step after the current state.
  VectorType velocity;
  VectorType bulk_force, cohesive_force, internal_force;
  /// Every cohesive face's dofs (CohesiveInterface::dofs_of_face) as positions in the local
  /// storage of u_ghosted, face by face: the faces gather their values and add their forces
  /// there without a global-to-local lookup per dof (the 20 mm cylinder's time steps: 19 %
  /// less time).
  std::vector<int> face_dof_positions;
  /// The cohesive forces on the locally relevant dofs, and their sum into cohesive_force.
  std::unique_ptr<Epetra_Vector> relevant_force;
  std::unique_ptr<Epetra_Export> force_export;
  VectorType mass, inverse_mass;
  /// Traction loads of the held load factors.
  VectorType external_force;

  FrequencyEstimate frequencies;
  /// The stable limit of the step (with the damping's share) and the step taken.
  double critical_step = 0.;
  double dt            = 0.;
  /// The time over which each stage's velocity rises from zero.
  double ramp_time = 0.;
  /// Mass-proportional damping C = beta M, 1/s.
  double beta = 0.;
  /// Per displacement load, g_k . K g_k: the servo's gain scale.
  std::vector<double> lift_stiffness;

  std::vector<double> loads, previous_loads, rates, conjugates, previous_conjugates;
  double              time = 0.;
  /// Per the thickness: external work, kinetic energy at the current state, damping work.
  double work = 0., kinetic = 0., damping_work = 0.;
  /// Of the current state, reduced every step for the stage ends (per the thickness).
  double       crack_ratio = 0., dissipation_cohesive = 0.;
  double       stage_start_dissipation = 0., stage_start_time = 0., stage_start_load = 0.;
  unsigned int stages_started = 0;
  double       interface_area = 0.;
  /// Below this energy (1e-12 of the fracture energy of the interface) nothing is unstable.
  double energy_floor = 0.;

  /// The state of the last history row: its figures and the explicit solver's own.
  StateFigures figures;
  double       recorded_time = 0., recorded_kinetic = 0., recorded_damping = 0.;
  unsigned int last_recorded_step = 0;

  PeakRecord   stage_peak;
  unsigned int n_steps = 0;
  unsigned int n_rows  = 0;
  std::string  stop_message;

  HistoryRecorder  history;
  FieldOutput<dim> fields;

  /// resume() has set the state in the middle of a stage: the next run_stage() goes on.
  bool         resuming    = false;
  Checkpoints *checkpoints = nullptr;
};
} // namespace ljcz

#endif
