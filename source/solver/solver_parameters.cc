#include <ljcz/base/parameter_checks.h>
#include <ljcz/solver/solver_parameters.h>

#include <deal.II/base/utilities.h>

namespace ljcz
{
using namespace dealii;

void
NewtonParameters::declare_parameters(ParameterHandler &prm)
{
  prm.enter_subsection("Nonlinear solver");
  prm.declare_entry("Maximum iterations",
                    "12",
                    Patterns::Integer(1),
                    "Newton iterations per load step before the step is cut back [-]; range >= 1.");
  prm.declare_entry("Residual tolerance",
                    "1e-8",
                    Patterns::Double(0.),
                    "Convergence when |R| <= tolerance * (norm of the reactions and applied "
                    "forces, floored at 1e-3 of the largest seen) [-]; range (0, 1).");
  prm.declare_entry(
      "Line search steps",
      "4",
      Patterns::Integer(0),
      "Halvings of a Newton update that does not reduce the residual [-]; range >= 0.");
  prm.declare_entry("Verbose",
                    "false",
                    Patterns::Bool(),
                    "Print the residual of every Newton iteration (shows the convergence rate).");
  prm.declare_entry(
      "Hold branches from iteration",
      "0",
      Patterns::Integer(0),
      "An active set for responses with many kinks (friction that sticks or slides, secant "
      "unloading): from this Newton iteration of each step on, every cohesive point keeps the "
      "side of each kink its jump selected then, so that Newton solves a smooth problem and "
      "cannot cycle between sides; a solution is accepted only where every point's jump "
      "selects the sides it was held on (else those points switch, see Branch rounds). 0: "
      "never (each iteration takes the sides the jumps select) [-]; range >= 0.");
  prm.declare_entry("Branch rounds",
                    "4",
                    Patterns::Integer(0),
                    "Hold branches from iteration > 0: how often a converged solve whose points "
                    "are not all on the sides their jumps select may switch those points and "
                    "solve again (each time with Maximum iterations of its own) before the "
                    "step is cut back [-]; range >= 0.");
  prm.declare_entry(
      "Branch tolerance",
      "0",
      Patterns::Double(0.),
      "Hold branches from iteration > 0: a converged solve whose points are not all on the sides "
      "their jumps select is kept as it is where those sides would change its residual by at "
      "most this fraction of the force scale (points that sit at a kink, which every round moves "
      "to its other side); 0: only states whose every point is on the side its jump selects "
      "[-]; range [0, 1).");
  prm.leave_subsection();
}

void
NewtonParameters::parse_parameters(ParameterHandler &prm)
{
  prm.enter_subsection("Nonlinear solver");
  max_iterations     = prm.get_integer("Maximum iterations");
  residual_tolerance = prm.get_double("Residual tolerance");
  line_search_steps  = prm.get_integer("Line search steps");
  verbose            = prm.get_bool("Verbose");
  hold_branches_from = prm.get_integer("Hold branches from iteration");
  branch_rounds      = prm.get_integer("Branch rounds");
  branch_tolerance   = prm.get_double("Branch tolerance");
  prm.leave_subsection();
  check_entry(branch_tolerance < 1.,
              "Nonlinear solver/Branch tolerance",
              branch_tolerance,
              "a value in [0, 1)");
  check_entry(residual_tolerance > 0. && residual_tolerance < 1.,
              "Nonlinear solver/Residual tolerance",
              residual_tolerance,
              "a value in (0, 1)");
}

void
LinearSolverParameters::declare_parameters(ParameterHandler &prm)
{
  prm.enter_subsection("Linear solver");
  prm.declare_entry("Strategy",
                    "automatic",
                    Patterns::Selection("automatic|sparse direct|sparse iterative|condensed"),
                    "How each Newton system is solved: 'sparse direct' factorises the whole "
                    "tangent; 'sparse iterative' solves it by GMRES with algebraic multigrid "
                    "(Trilinos ML), for large meshes whose every face is cohesive; 'condensed' "
                    "factorises the linear bulk once and solves a small dense system on the "
                    "cohesive-face dofs; 'automatic' condenses when those are few, else "
                    "factorises the whole tangent.");
  prm.declare_entry("Direct solver",
                    "Amesos_Mumps",
                    Patterns::Selection("Amesos_Klu|Amesos_Mumps|Amesos_Lapack"),
                    "Trilinos Amesos package of the sparse direct solve; MUMPS was measured 2 "
                    "to 4 times faster than KLU on DG elasticity from 65k dofs on.");
  prm.declare_entry("Iterative tolerance",
                    "1e-10",
                    Patterns::Double(0.),
                    "Strategy = sparse iterative, and Factorisation reuse: the residual of each "
                    "GMRES solve relative to its right-hand side; Newton's own Residual "
                    "tolerance decides convergence.");
  prm.declare_entry("Maximum linear iterations",
                    "1000",
                    Patterns::Integer(1),
                    "Strategy = sparse iterative: GMRES iterations of one solve before the Newton "
                    "iteration counts as failed (the step is then cut back).");
  prm.declare_entry("Factorisation reuse",
                    "0",
                    Patterns::Integer(0),
                    "Sparse direct: a tangent is first solved by GMRES preconditioned with the "
                    "last factorisation, to Iterative tolerance in at most this many iterations, "
                    "and factorised only when that fails; 0 factorises every tangent. Pays where "
                    "a factorisation costs many solves with it (large 3D meshes).");
  prm.leave_subsection();
}

void
LinearSolverParameters::parse_parameters(ParameterHandler &prm)
{
  prm.enter_subsection("Linear solver");
  const std::string chosen = prm.get("Strategy");
  strategy                 = chosen == "condensed"          ? Strategy::condensed
                             : chosen == "sparse direct"    ? Strategy::sparse_direct
                             : chosen == "sparse iterative" ? Strategy::sparse_iterative
                                                            : Strategy::automatic;
  direct_solver            = prm.get("Direct solver");
  iterative_tolerance      = prm.get_double("Iterative tolerance");
  max_linear_iterations    = prm.get_integer("Maximum linear iterations");
  factorisation_reuse      = prm.get_integer("Factorisation reuse");
  prm.leave_subsection();
  check_entry(iterative_tolerance > 0. && iterative_tolerance < 1.,
              "Linear solver/Iterative tolerance",
              iterative_tolerance,
              "in (0, 1)");
  check_entry(factorisation_reuse == 0 || strategy == Strategy::sparse_direct ||
                  strategy == Strategy::automatic,
              "Linear solver/Strategy",
              chosen,
              "sparse direct or automatic with Linear solver/Factorisation reuse > 0 (it reuses "
              "the factorisation of the whole tangent)");
}

void
PathFollowingParameters::declare_parameters(ParameterHandler  &prm,
                                            const std::string &initial_increment,
                                            const std::string &maximum_increment)
{
  prm.enter_subsection("Path following");
  prm.declare_entry(
      "Control",
      "automatic",
      Patterns::Selection("displacement|opening|slip|two-point|dissipation|automatic"),
      "The constraint that fixes each load step, the load factor being an unknown "
      "otherwise: 'displacement' prescribes the load factor; 'opening' makes the "
      "opening of the intact cohesive point the stage has opened most grow by the "
      "increment (indirect displacement control, passes snap-backs); 'slip' the same "
      "with the slip of the point the stage has slipped most (shear tests); "
      "'dissipation' prescribes the energy each step releases (Gutierrez 2004; "
      "Verhoosel, Remmers and Gutierrez 2009); 'automatic' (the default: it passes any "
      "snap-back and costs nothing where there is none) does the same, and returns to "
      "displacement control where the response is stable: when it hardens again, and "
      "when an energy step moves the load factor forward by more than Maximum "
      "increment (it then stays there up to the next limit point). Each starts under "
      "displacement control and takes over once the faces dissipate or at a limit "
      "point. 'two-point' makes the measure of subsection Two-point measure (a CMOD) "
      "grow by the increment from the first step.");
  prm.declare_entry("Initial increment",
                    initial_increment,
                    Patterns::Double(0.),
                    "First load-factor increment [m for displacement loads, Pa for tractions]; "
                    "range > 0. Later increments adapt to the Newton iteration count.");
  prm.declare_entry("Minimum increment",
                    "1e-12",
                    Patterns::Double(0.),
                    "Cutbacks below this increment stop the run [same unit]; range > 0.");
  prm.declare_entry("Maximum increment",
                    maximum_increment,
                    Patterns::Double(0.),
                    "Largest increment [same unit]; range >= Initial increment.");
  prm.declare_entry("Maximum steps",
                    "2000",
                    Patterns::Integer(1),
                    "The run stops after this many converged steps [-]; range >= 1.");
  prm.declare_entry("Maximum cutbacks",
                    "12",
                    Patterns::Integer(0),
                    "Successive halvings of a failing step before the run stops [-]; range >= 0.");
  prm.declare_entry("Target iterations",
                    "4",
                    Patterns::Integer(1),
                    "Increments grow when Newton needs fewer iterations, shrink when it needs "
                    "more [-]; range >= 1.");
  prm.declare_entry("Peak resolution",
                    "0.01",
                    Patterns::Double(0.),
                    "Under displacement control a step whose force-displacement slope falls "
                    "below half the previous one (near a peak) is repeated with halved "
                    "increments until it is shorter than this fraction of the load factor, so "
                    "the peak is resolved whatever the increments elsewhere [-]; range > 0.");
  prm.declare_entry("Peak overshoot",
                    "0.05",
                    Patterns::Double(0.),
                    "Under displacement control a step may carry a cohesive point past its peak "
                    "opening (or slip) by at most this fraction of it; a step that goes further "
                    "is redone, aimed at half of it. A brittle interface (stiff compared with the "
                    "bulk) reaches its peak within a small fraction of the load factor, so this, "
                    "not Peak resolution, resolves its peak: the peak traction is then sampled "
                    "to about 0.4 x (this value)^2 of the strength [-]; range > 0.");
  prm.declare_entry(
      "Energy measure",
      "release",
      Patterns::Selection("release|dissipation"),
      "What an energy step (control 'dissipation', or 'automatic' past a peak) prescribes: "
      "'release', the energy (Q0 dP - P0 dQ) / 2 the loads release, which is what the "
      "faces dissipate where they unload along the secant; 'dissipation', the energy the "
      "cohesive faces dissipate as their laws count it (cohesive and friction). Where most "
      "faces are still on the nonlinear rise of their law (every face cohesive, as in "
      "prm/ucs.prm), the release counts recoverable energy too, and an elastic unloading of "
      "the whole body meets it: there 'dissipation' follows the fracture. Where contacts "
      "with friction may slide while the body unloads (the SCB's pin and supports), an "
      "unloading meets 'dissipation' too: keep 'release' there (doc/meshes.md).");
  prm.declare_entry("Initial dissipation increment",
                    "0.005",
                    Patterns::Double(0.),
                    "Largest energy the first dissipation-controlled step releases, as a fraction "
                    "of the external work done so far [-]; range > 0.");
  prm.declare_entry("Maximum dissipation increment",
                    "0.03",
                    Patterns::Double(0.),
                    "Largest energy one step releases, as a fraction of the external work done so "
                    "far [-]; range >= Initial dissipation increment.");
  prm.declare_entry("Balance tolerance",
                    "0.005",
                    Patterns::Double(0.),
                    "Every step, whatever its control, is redone with half the increment while "
                    "its trapezoidal external work misses the change of stored and dissipated "
                    "energy by more than this fraction of what the interface stored and "
                    "dissipated in it (only the interface responds nonlinearly, so only it makes "
                    "the trapezoidal rule err); the run's energy balance then stays within about "
                    "this fraction of the energy the faces took [-]; range > 0.");
  prm.declare_entry("Energy tolerance",
                    "0.05",
                    Patterns::Double(0.),
                    "Under displacement control a converged step is accepted only if its "
                    "trapezoidal external work matches "
                    "the change of stored and dissipated energy to this fraction; otherwise it "
                    "is redone with half the increment (this catches steps that jump over a "
                    "peak). Under dissipation control a step that dissipated more than the "
                    "largest release (beyond this fraction) and whose work misses this "
                    "fraction of its dissipation is redone [-]; range > 0.");
  prm.declare_entry("Stop force fraction",
                    "0",
                    Patterns::Double(0., 1.),
                    "After the peak, stop when the force falls below this fraction of it; 0 = "
                    "run on (to separation or the target) [-]; range [0, 1).");
  prm.declare_entry("Loading velocity",
                    "1e-8",
                    Patterns::Double(0.),
                    "For the 'time' column: time = accumulated control displacement / "
                    "velocity, the paper's axis (its runs used 1e-8 m/s); and the time step of "
                    "Viscous stabilisation [m/s]; range > 0.");
  prm.declare_entry(
      "Viscous stabilisation",
      "0",
      Patterns::Double(0.),
      "A dashpot on every free dof to its position at the last step, c m_i dx_i / dt, with m_i "
      "its lumped mass (Elastic material/Density) and dt the step's increment of the 'time' "
      "column: a displacement step that would snap (a brittle peak, faces that fail "
      "together) then converges, the released energy going into the dashpots, and a cut "
      "back step is damped harder. The dashpots' work is counted in the energy balance and "
      "written as dissipation_stabilisation (history.csv, summary.json); keep it a few per "
      "cent of the work. Before the peak the dashpots carry about c rho L v of stress "
      "(L the body's size, v Loading velocity): keep that well below the strength. Only "
      "the product c v matters, so set Loading velocity with it (prm/ucs_stabilised.prm: "
      "2000 /s at 0.1 m/s; the default velocity of 1e-8 m/s makes any c negligible). 0 = "
      "none; only with Control = displacement and a sparse Linear solver/Strategy [1/s]; "
      "range >= 0.");
  prm.enter_subsection("Two-point measure");
  prm.declare_entry("Name",
                    "cmod",
                    Patterns::Anything(),
                    "Its history.csv column: (u(Second point) - u(First point)) . Direction, "
                    "the opening between two points of the body (a crack-mouth opening "
                    "displacement) [m].");
  prm.declare_entry("First point",
                    "",
                    Patterns::List(Patterns::Double(), 0, 3),
                    "Coordinates x, y (, z) inside the body; empty = no measure [m]. A point on "
                    "a face between cells takes its value from the cell whose centre is "
                    "nearest: place the points inside cells, off the cohesive faces.");
  prm.declare_entry("Second point",
                    "",
                    Patterns::List(Patterns::Double(), 0, 3),
                    "Coordinates x, y (, z) inside the body [m].");
  prm.declare_entry("Direction",
                    "",
                    Patterns::List(Patterns::Double(), 0, 3),
                    "The component of the displacement difference measured (normalised); "
                    "empty = from First point to Second point [-].");
  prm.leave_subsection();
  prm.leave_subsection();
}

std::string
PathFollowingParameters::name(const Control control)
{
  switch (control)
    {
    case Control::displacement:
      return "displacement";
    case Control::opening:
      return "opening";
    case Control::slip:
      return "slip";
    case Control::two_point:
      return "two-point";
    case Control::dissipation:
      return "dissipation";
    case Control::automatic:
      return "automatic";
    }
  return "";
}

void
PathFollowingParameters::parse_parameters(ParameterHandler &prm)
{
  prm.enter_subsection("Path following");
  const std::string chosen = prm.get("Control");
  control                  = chosen == "opening"       ? Control::opening
                             : chosen == "slip"        ? Control::slip
                             : chosen == "two-point"   ? Control::two_point
                             : chosen == "dissipation" ? Control::dissipation
                             : chosen == "automatic"   ? Control::automatic
                                                       : Control::displacement;
  initial_increment        = prm.get_double("Initial increment");
  minimum_increment        = prm.get_double("Minimum increment");
  maximum_increment        = prm.get_double("Maximum increment");
  maximum_steps            = prm.get_integer("Maximum steps");
  maximum_cutbacks         = prm.get_integer("Maximum cutbacks");
  target_iterations        = prm.get_integer("Target iterations");
  peak_resolution          = prm.get_double("Peak resolution");
  peak_overshoot           = prm.get_double("Peak overshoot");
  energy_measure           = prm.get("Energy measure") == "dissipation" ? EnergyMeasure::dissipation
                                                                        : EnergyMeasure::release;
  initial_dissipation_increment = prm.get_double("Initial dissipation increment");
  maximum_dissipation_increment = prm.get_double("Maximum dissipation increment");
  stop_force_fraction           = prm.get_double("Stop force fraction");
  energy_tolerance              = prm.get_double("Energy tolerance");
  balance_tolerance             = prm.get_double("Balance tolerance");
  loading_velocity              = prm.get_double("Loading velocity");
  viscous_stabilisation         = prm.get_double("Viscous stabilisation");
  prm.enter_subsection("Two-point measure");
  const auto coordinates = [&](const std::string &entry) {
    std::vector<double> values;
    for (const std::string &text : Utilities::split_string_list(prm.get(entry)))
      values.push_back(Utilities::string_to_double(text));
    return values;
  };
  measure_name      = prm.get("Name");
  measure_first     = coordinates("First point");
  measure_second    = coordinates("Second point");
  measure_direction = coordinates("Direction");
  prm.leave_subsection();
  prm.leave_subsection();
  const std::string path = "Path following/";
  check_entry(initial_increment > 0., path + "Initial increment", initial_increment, "> 0");
  check_entry(minimum_increment > 0. && minimum_increment <= initial_increment,
              path + "Minimum increment",
              minimum_increment,
              "a value in (0, Initial increment]");
  check_entry(maximum_increment >= initial_increment,
              path + "Maximum increment",
              maximum_increment,
              ">= Initial increment");
  check_entry(peak_resolution > 0., path + "Peak resolution", peak_resolution, "> 0");
  check_entry(peak_overshoot > 0., path + "Peak overshoot", peak_overshoot, "> 0");
  check_entry(initial_dissipation_increment > 0.,
              path + "Initial dissipation increment",
              initial_dissipation_increment,
              "> 0");
  check_entry(maximum_dissipation_increment >= initial_dissipation_increment,
              path + "Maximum dissipation increment",
              maximum_dissipation_increment,
              ">= Initial dissipation increment");
  check_entry(energy_tolerance > 0., path + "Energy tolerance", energy_tolerance, "> 0");
  check_entry(balance_tolerance > 0., path + "Balance tolerance", balance_tolerance, "> 0");
  check_entry(stop_force_fraction < 1.,
              path + "Stop force fraction",
              stop_force_fraction,
              "a value in [0, 1)");
  check_entry(loading_velocity > 0., path + "Loading velocity", loading_velocity, "> 0 (m/s)");
  check_entry(viscous_stabilisation == 0. || control == Control::displacement,
              path + "Viscous stabilisation",
              viscous_stabilisation,
              "0 unless Control = displacement (a path constraint's step has no time step)");
  check_entry(control != Control::two_point || !measure_first.empty(),
              path + "Two-point measure/First point",
              "",
              "the measure's points (Control = two-point)");
  check_entry(!measure_name.empty() || measure_first.empty(),
              path + "Two-point measure/Name",
              measure_name,
              "a column name");
}

void
SolverParameters::declare_parameters(ParameterHandler &prm)
{
  prm.enter_subsection("Solver");
  prm.declare_entry(
      "Type",
      "implicit",
      Patterns::Selection("implicit|explicit"),
      "'implicit': quasi-static load stepping by Newton with path following (subsections "
      "Nonlinear solver, Linear solver, Path following). 'explicit': the dynamic baseline "
      "of the paper's CDEM runs, central differences on the same DG discretisation (the "
      "bulk matrix applied, never factorised; the same cohesive faces) with a lumped mass "
      "from Elastic material/Density, damping and each stage's load factor driven at "
      "Explicit/Loading velocity; of Path following it uses only Stop force fraction, and "
      "Output interval counts history rows. Only displacement loads can be driven.");
  prm.enter_subsection("Explicit");
  prm.declare_entry("Loading velocity",
                    "1e-2",
                    Patterns::Double(0.),
                    "Rate of the load factor each stage drives (a grip or platen velocity; the "
                    "paper's 1e-8 would take 1e10 steps): the slower, the closer to "
                    "quasi-static [m/s]; range > 0.");
  prm.declare_entry("Velocity ramp",
                    "1",
                    Patterns::Double(0.),
                    "Each stage's velocity rises smoothly from zero over this many periods "
                    "2 pi / omega_min of the slowest mode; 0 = at once, which sends a stress "
                    "wave rho c v through the body [-]; range >= 0.");
  prm.declare_entry("Damping",
                    "local",
                    Patterns::Selection("local|mass-proportional|none"),
                    "'local': CDEM's local non-viscous damping, a force -alpha |f| sign(v) on "
                    "each dof with f its unbalanced force; 'mass-proportional': C = beta M; "
                    "'none'.");
  prm.declare_entry("Damping coefficient",
                    "0.8",
                    Patterns::Double(0.),
                    "'local': alpha, CDEM's default 0.8 [-], range [0, 1); "
                    "'mass-proportional': the fraction of critical damping of the slowest "
                    "mode, beta = 2 zeta omega_min [-], range >= 0.");
  prm.declare_entry("Time step safety factor",
                    "0.9",
                    Patterns::Double(0.),
                    "The time step as a fraction of the critical step 2 / omega_max (over "
                    "sqrt(1 + alpha) with local damping), omega_max estimated (Lanczos) for "
                    "the lumped mass and the bulk matrix plus the cohesive faces at the law's "
                    "stiffest response; printed at the start [-]; range > 0 (above 1 the run "
                    "is unstable and stops; on the Mode-I block 1.0 ran, 1.02 did not).");
  prm.declare_entry("Mass scaling",
                    "1",
                    Patterns::Double(0.),
                    "Multiplies the density of the mass matrix: the time step grows with its "
                    "square root, and so does the inertia, as a faster loading would [-]; "
                    "range > 0.");
  prm.declare_entry("History interval",
                    "1000",
                    Patterns::Integer(1),
                    "A history.csv row every this many time steps (and at the end of each "
                    "stage) [-]; range >= 1.");
  prm.declare_entry("Maximum time steps",
                    "100000000",
                    Patterns::Integer(1),
                    "The run stops (not converged) after this many time steps [-]; range >= 1.");
  prm.leave_subsection();
  prm.leave_subsection();
}

std::string
SolverParameters::name(const Damping damping)
{
  switch (damping)
    {
    case Damping::local:
      return "local";
    case Damping::mass_proportional:
      return "mass-proportional";
    case Damping::none:
      return "none";
    }
  return "";
}

void
SolverParameters::parse_parameters(ParameterHandler &prm)
{
  prm.enter_subsection("Solver");
  type = prm.get("Type") == "explicit" ? Type::explicit_dynamics : Type::implicit;
  prm.enter_subsection("Explicit");
  loading_velocity         = prm.get_double("Loading velocity");
  velocity_ramp            = prm.get_double("Velocity ramp");
  const std::string chosen = prm.get("Damping");
  damping                  = chosen == "local"               ? Damping::local
                             : chosen == "mass-proportional" ? Damping::mass_proportional
                                                             : Damping::none;
  damping_coefficient      = prm.get_double("Damping coefficient");
  time_step_factor         = prm.get_double("Time step safety factor");
  mass_scaling             = prm.get_double("Mass scaling");
  history_interval         = prm.get_integer("History interval");
  maximum_time_steps       = prm.get_integer("Maximum time steps");
  prm.leave_subsection();
  prm.leave_subsection();
  const std::string path = "Solver/Explicit/";
  check_entry(loading_velocity > 0., path + "Loading velocity", loading_velocity, "> 0 (m/s)");
  check_entry(damping != Damping::local || damping_coefficient < 1.,
              path + "Damping coefficient",
              damping_coefficient,
              "a value in [0, 1) with Damping = local");
  check_entry(time_step_factor > 0., path + "Time step safety factor", time_step_factor, "> 0");
  check_entry(mass_scaling > 0., path + "Mass scaling", mass_scaling, "> 0");
}
} // namespace ljcz
