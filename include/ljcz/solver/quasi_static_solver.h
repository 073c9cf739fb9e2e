#ifndef ljcz_solver_quasi_static_solver_h
#define ljcz_solver_quasi_static_solver_h

#include <ljcz/base/csv_writer.h>
#include <ljcz/base/json_writer.h>
#include <ljcz/solver/dg_model.h>
#include <ljcz/solver/field_output.h>
#include <ljcz/solver/solver_parameters.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace ljcz
{
  /// One loading stage: a load factor driven from its current value towards `target`.
  struct LoadStage
  {
    std::string  name;
    unsigned int load = 0;
    /// The stage ends when the load factor reaches this value.
    double target = std::numeric_limits<double>::infinity();
    /// ... or when every cohesive point is broken.
    bool until_separation = true;
  };

  /// The figures of one converged state, per the scene's thickness in 2D.
  struct StateFigures
  {
    double load_factor          = 0.;
    double displacement         = 0.;
    double force                = 0.;
    double crack_ratio          = 0.;
    double work_external        = 0.;
    double energy_elastic       = 0.;
    double energy_interface     = 0.;
    double dissipation_cohesive = 0.;
    double dissipation_friction = 0.;
  };

  /**
   * Quasi-static load stepping with Newton's method: each step increments the
   * stage's load factor, iterates with line search, cuts the step back and
   * retries when Newton fails, grows it when Newton converges fast. History
   * is committed only for converged steps. Writes history.csv row by row and
   * the fields every `output interval` steps; summary() gives the common keys
   * of summary.json.
   *
   * `System` is the equilibrium system (SparseSystem, CondensedSystem): it
   * evaluates residual and tangent and solves with the factorised tangent.
   */
  template <int dim, class System>
  class QuasiStaticSolver
  {
  public:
    using VectorType = typename System::VectorType;

    QuasiStaticSolver(System                        &system,
                      const NewtonParameters        &newton,
                      const PathFollowingParameters &stepping,
                      const std::string             &output_directory,
                      unsigned int                   output_interval,
                      const dealii::Timer           &run_clock);

    /// Drive one stage; false when the run had to stop (message() says why).
    bool
    run_stage(const LoadStage &stage);

    /// Write the fields of the current state (also called at the end of a run).
    void
    write_fields();

    /// The common summary.json keys; the scene adds its figures.
    JsonObject
    summary(const std::string &scene, bool converged) const;

    const std::string &
    message() const;

    const StateFigures &
    current() const;

    const std::vector<double> &
    load_factors() const;

    /// Largest |force| over the run and the displacement where it occurred.
    double
    peak_force() const;
    double
    displacement_at_peak() const;

    unsigned int
    steps() const;

    unsigned int
    total_iterations() const;

    double
    wall_seconds() const;

    dealii::ConditionalOStream &
    out();

  private:
    /// How the current step is constrained.
    enum class Control
    {
      /// The stage's load factor is prescribed.
      displacement,
      /// The opening of the widest-open intact point grows by the increment.
      opening,
      /// The energy released, (Q0 dP - P0 dQ) / 2 (Gutierrez 2004), equals the increment.
      dissipation
    };

    /// The constraint g(x, lambda) = 0 of one step, with the committed state it starts from.
    struct StepConstraint
    {
      Control      control   = Control::displacement;
      double       increment = 0.;
      unsigned int point     = 0;
      double       start_opening = 0.;
      double       start_P = 0., start_Q = 0.;
      VectorType          opening_gradient;
      std::vector<double> opening_load_weights;
    };

    bool
    newton_step(const LoadStage &stage, StepConstraint &constraint, unsigned int &iterations);

    /// g at the last evaluation, and its linearisation a . dx + b dlambda.
    double
    constraint_value(const LoadStage &stage, const StepConstraint &constraint) const;
    void
    linearize_constraint(const LoadStage      &stage,
                         const StepConstraint &constraint,
                         VectorType           &a,
                         double               &b) const;

    /// The work-conjugate pair of the stage's load: P displacement-like, Q force-like.
    void
    conjugate_pair(const LoadStage &stage, double factor, double conjugate, double &P, double &Q) const;

    double &
    increment_of(Control control);

    void
    record_step(const LoadStage &stage, unsigned int iterations);

    /// Does the trapezoidal work of the step just computed match the change of
    /// stored and dissipated energy (Path following/Energy tolerance)?
    bool
    energy_consistent(const LoadStage &stage) const;

    /// The energy scale of dissipation increments: the external work so far.
    double
    work_scale() const;

    /// Back to the last converged state.
    void
    restore();

    /// The force column of the state just computed (not yet committed).
    double
    trial_force(const LoadStage &stage) const;

    double
    residual_norm() const;

    System                 &system;
    DGModel<dim>           &dg;
    NewtonParameters        newton;
    PathFollowingParameters stepping;
    std::string             directory;
    unsigned int            output_interval;

    const dealii::Timer       &clock;
    dealii::ConditionalOStream pcout;
    mutable dealii::TimerOutput timers;

    VectorType          x, x_committed, dx;
    std::vector<double> loads, loads_committed;
    std::vector<double> conjugates_committed;
    bool                tangent_current = false;
    double              largest_scale   = 0.;
    double              last_residual   = 0.;
    double              increment_displacement = 0.;
    double              increment_opening      = 0.;
    double              increment_dissipation  = 0.;
    Control             control                = Control::displacement;
    double              fracture_energy_scale  = 0.;

    StateFigures  figures;
    double        peak        = 0.;
    double        peak_at     = 0.;
    double        last_slope     = 0.;
    double        step_release   = 0.;
    double        travelled   = 0.;
    unsigned int  n_steps     = 0;
    unsigned int  n_iterations = 0;
    unsigned int  n_outputs   = 0;
    std::string   stop_message;

    std::unique_ptr<CsvWriter> history;
    FieldOutput<dim>           fields;
  };
} // namespace ljcz

#endif
