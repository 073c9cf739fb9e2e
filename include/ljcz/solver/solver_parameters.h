#ifndef ljcz_solver_solver_parameters_h
#define ljcz_solver_solver_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace ljcz
{
/// Entries of subsection "Nonlinear solver".
struct NewtonParameters
{
  unsigned int max_iterations     = 12;
  double       residual_tolerance = 1e-8;
  unsigned int line_search_steps  = 4;
  bool         verbose            = false;
  /// The active set: from this iteration of each solve on the points keep the sides of their
  /// kinks (0: never, every iteration takes the sides the jumps select).
  unsigned int hold_branches_from = 0;
  /// How often a held solve may move the points off their held sides onto those selected
  /// and go on, before the step fails.
  unsigned int branch_rounds = 4;
  /// A converged held solve whose points are not all on the sides their jumps select is
  /// accepted, on the sides selected, where its residual there is at most this fraction of
  /// the force scale.
  double branch_tolerance = 0.;

  static void
  declare_parameters(dealii::ParameterHandler &prm);
  void
  parse_parameters(dealii::ParameterHandler &prm);
};

/// Entries of subsection "Linear solver".
struct LinearSolverParameters
{
  enum class Strategy
  {
    /// Condense when the cohesive-face dofs are few, else sparse direct.
    automatic,
    sparse_direct,
    /// GMRES with algebraic multigrid on the whole tangent.
    sparse_iterative,
    condensed
  };

  Strategy strategy = Strategy::automatic;
  /// The Amesos package of the sparse direct solve.
  std::string direct_solver = "Amesos_Mumps";
  /// Sparse iterative: residual reduction relative to the right-hand side, and the
  /// iteration limit of one solve.
  double       iterative_tolerance   = 1e-10;
  unsigned int max_linear_iterations = 1000;
  /// Sparse direct: GMRES iterations with an earlier factorisation as the preconditioner
  /// before a tangent is factorised itself (0: every tangent is factorised).
  unsigned int factorisation_reuse = 0;

  static void
  declare_parameters(dealii::ParameterHandler &prm);
  void
  parse_parameters(dealii::ParameterHandler &prm);
};

/// Entries of subsection "Path following".
struct PathFollowingParameters
{
  /// What constrains a load step (the entry's documentation says what each does).
  enum class Control
  {
    displacement,
    opening,
    slip,
    two_point,
    dissipation,
    automatic
  };

  /// The entry's value of a control.
  static std::string
  name(Control control);

  /// What an energy step prescribes (entry "Energy measure").
  enum class EnergyMeasure
  {
    /// (Q0 dP - P0 dQ) / 2 from the load factors and their conjugates.
    release,
    /// The dissipation of the interface's points, as their laws count it.
    dissipation
  };

  Control       control                       = Control::automatic;
  double        initial_increment             = 1e-6;
  double        minimum_increment             = 1e-12;
  double        maximum_increment             = 1e-4;
  unsigned int  maximum_steps                 = 2000;
  unsigned int  maximum_cutbacks              = 12;
  unsigned int  target_iterations             = 4;
  double        peak_resolution               = 0.01;
  double        peak_overshoot                = 0.05;
  EnergyMeasure energy_measure                = EnergyMeasure::release;
  double        initial_dissipation_increment = 0.005;
  double        maximum_dissipation_increment = 0.03;
  double        stop_force_fraction           = 0.;
  double        energy_tolerance              = 0.05;
  double        balance_tolerance             = 0.005;
  double        loading_velocity              = 1e-8;
  /// Dashpots on the free dofs in displacement steps, c in 1/s (0: none).
  double viscous_stabilisation = 0.;

  /// Subsection "Two-point measure": recorded in history.csv when First point is set,
  /// prescribed under control 'two-point'. Coordinates as given (dim checked by the scene).
  std::string         measure_name = "cmod";
  std::vector<double> measure_first, measure_second, measure_direction;

  static void
  declare_parameters(dealii::ParameterHandler &prm,
                     const std::string        &initial_increment,
                     const std::string        &maximum_increment);
  void
  parse_parameters(dealii::ParameterHandler &prm);
};
/**
 * Entries of subsection "Solver": which solver runs a meshed scene. 'implicit' is the
 * quasi-static Newton solver (subsections Nonlinear solver, Linear solver, Path
 * following); 'explicit' the dynamic baseline of the paper's CDEM runs (subsection
 * Explicit): central differences on the same DG discretisation, a lumped mass from the
 * density, damping, each stage's load factor driven at a loading velocity.
 */
struct SolverParameters
{
  enum class Type
  {
    implicit,
    explicit_dynamics
  };

  enum class Damping
  {
    /// CDEM's (and FLAC's) local non-viscous damping: a force -alpha |f| sign(v) per dof.
    local,
    /// C = beta M, beta set from a fraction of critical damping of the slowest mode.
    mass_proportional,
    none
  };

  Type         type                = Type::implicit;
  double       loading_velocity    = 1e-2;
  double       velocity_ramp       = 1.;
  Damping      damping             = Damping::local;
  double       damping_coefficient = 0.8;
  double       time_step_factor    = 0.9;
  double       mass_scaling        = 1.;
  unsigned int history_interval    = 1000;
  unsigned int maximum_time_steps  = 100000000;

  /// The entry's value of a damping.
  static std::string
  name(Damping damping);

  static void
  declare_parameters(dealii::ParameterHandler &prm);
  void
  parse_parameters(dealii::ParameterHandler &prm);
};
} // namespace ljcz

#endif
