#include <ljcz/solver/condensed_system.h>
#include <ljcz/solver/quasi_static_solver.h>
#include <ljcz/solver/sparse_system.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace ljcz
{
namespace
{
const std::vector<std::string> history_columns = {"step",
                                                  "time",
                                                  "load_factor",
                                                  "displacement",
                                                  "force",
                                                  "crack_ratio",
                                                  "work_external",
                                                  "energy_elastic",
                                                  "energy_interface",
                                                  "dissipation_cohesive",
                                                  "dissipation_friction",
                                                  "newton_iterations",
                                                  "wall_seconds"};

std::string
scientific(const double value, const int digits = 4)
{
  std::ostringstream text;
  text << std::scientific << std::setprecision(digits) << value;
  return text.str();
}
} // namespace

template <int dim, class System>
QuasiStaticSolver<dim, System>::QuasiStaticSolver(System                        &system,
                                                  const NewtonParameters        &newton,
                                                  const PathFollowingParameters &stepping,
                                                  const std::string             &output_directory,
                                                  const unsigned int             output_interval,
                                                  const dealii::Timer           &run_clock)
    : system(system), dg(system.model()), newton(newton), stepping(stepping),
      directory(output_directory), output_interval(output_interval), clock(run_clock),
      pcout(std::cout, dealii::Utilities::MPI::this_mpi_process(dg.communicator()) == 0),
      timers(dg.communicator(), pcout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times),
      fields(dg, output_directory)
{
  system.initialize_vector(x);
  system.initialize_vector(x_committed);
  system.initialize_vector(dx);
  loads.assign(dg.description().n_loads, 0.);
  loads_committed      = loads;
  conjugates_committed = loads;
  // After the fixed columns, each load factor and its conjugate, named by the scene.
  std::vector<std::string>     columns     = history_columns;
  const ModelDescription<dim> &description = dg.description();
  for (unsigned int k = 0; k < description.n_loads; ++k)
    {
      const std::string name = k < description.load_names.size() ? description.load_names[k]
                                                                 : "load_" + std::to_string(k);
      if (dg.is_displacement_load(k))
        columns.insert(columns.end(), {name + "_displacement", name + "_force"});
      else
        columns.insert(columns.end(), {name + "_traction", name + "_displacement"});
    }
  measure_gradients.resize(description.measures.size());
  measure_load_weights.resize(description.measures.size());
  for (unsigned int m = 0; m < description.measures.size(); ++m)
    {
      system.measure_functional(m, measure_gradients[m], measure_load_weights[m]);
      columns.push_back(description.measures[m].name);
    }
  AssertThrow(stepping.control != "two-point" || !measure_gradients.empty(),
              dealii::ExcMessage("internal: control 'two-point' without a measure"));
  if (dealii::Utilities::MPI::this_mpi_process(dg.communicator()) == 0)
    {
      history = std::make_unique<CsvWriter>(directory + "/history.csv", columns);
      history->write_row(std::vector<double>(columns.size(), 0.));
    }
}

template <int dim, class System>
double
QuasiStaticSolver<dim, System>::residual_norm() const
{
  return system.residual().l2_norm();
}

template <int dim, class System>
double
QuasiStaticSolver<dim, System>::linear_value(const VectorType          &a,
                                             const std::vector<double> &b) const
{
  double value = a * x;
  for (unsigned int k = 0; k < b.size(); ++k)
    value += b[k] * loads[k];
  return value;
}

template <int dim, class System>
void
QuasiStaticSolver<dim, System>::conjugate_pairs(const std::vector<double> &factors,
                                                const std::vector<double> &conjugates,
                                                std::vector<double>       &P,
                                                std::vector<double>       &Q) const
{
  P.resize(factors.size());
  Q.resize(factors.size());
  for (unsigned int j = 0; j < factors.size(); ++j)
    {
      const bool displacement_load = dg.is_displacement_load(j);
      P[j]                         = displacement_load ? factors[j] : conjugates[j];
      Q[j]                         = displacement_load ? conjugates[j] : factors[j];
    }
}

template <int dim, class System>
double
QuasiStaticSolver<dim, System>::released_energy(const std::vector<double> &P0,
                                                const std::vector<double> &Q0,
                                                const std::vector<double> &P,
                                                const std::vector<double> &Q) const
{
  // Gutierrez (2004), summed over all load factors: for secant unloading and a linear
  // bulk, the energy a step dissipates.
  double released = 0.;
  for (unsigned int j = 0; j < P.size(); ++j)
    released += 0.5 * (Q0[j] * (P[j] - P0[j]) - P0[j] * (Q[j] - Q0[j]));
  return released;
}

template <int dim, class System>
std::vector<double>
QuasiStaticSolver<dim, System>::current_conjugates() const
{
  std::vector<double> conjugates(loads.size());
  for (unsigned int j = 0; j < loads.size(); ++j)
    conjugates[j] = system.conjugate(j);
  return conjugates;
}

template <int dim, class System>
double
QuasiStaticSolver<dim, System>::constraint_value(const StepConstraint &constraint) const
{
  switch (constraint.control)
    {
    case Control::displacement:
      return 0.;
    case Control::force:
      return system.conjugate(constraint.bordered_load) - constraint.target_force;
    case Control::opening:
      return linear_value(constraint.measure_gradient, constraint.measure_load_weights) -
             constraint.start_measure - constraint.increment;
    case Control::dissipation:
      {
        std::vector<double> P, Q;
        conjugate_pairs(loads, current_conjugates(), P, Q);
        return released_energy(constraint.start_P, constraint.start_Q, P, Q) - constraint.increment;
      }
    }
  return 0.;
}

template <int dim, class System>
double
QuasiStaticSolver<dim, System>::constraint_tolerance(const StepConstraint &constraint) const
{
  // The constraint only sizes the step: 1e-6 of the increment is plenty, and the
  // terms it is made of carry round-off (the reaction to about 1e-10), which for the
  // energy constraint are much larger than the increment.
  double magnitude = 0.;
  if (constraint.control == Control::force)
    return newton.residual_tolerance * std::abs(constraint.target_force) +
           1e-10 * std::abs(system.conjugate(constraint.bordered_load));
  if (constraint.control == Control::opening)
    magnitude =
        std::abs(linear_value(constraint.measure_gradient, constraint.measure_load_weights));
  else if (constraint.control == Control::dissipation)
    {
      std::vector<double> P, Q;
      conjugate_pairs(loads, current_conjugates(), P, Q);
      for (unsigned int j = 0; j < P.size(); ++j)
        magnitude +=
            std::abs(constraint.start_Q[j] * P[j]) + std::abs(constraint.start_P[j] * Q[j]);
    }
  return 1e-6 * std::abs(constraint.increment) + 1e-10 * magnitude;
}

template <int dim, class System>
void
QuasiStaticSolver<dim, System>::linearize_constraint(const StepConstraint &constraint,
                                                     VectorType           &a,
                                                     std::vector<double>  &b) const
{
  b.assign(loads.size(), 0.);
  if (constraint.control == Control::opening)
    {
      a = constraint.measure_gradient;
      b = constraint.measure_load_weights;
      return;
    }
  if (constraint.control == Control::force)
    {
      system.conjugate_derivatives(constraint.bordered_load, a, b);
      return;
    }
  // g = sum_j (Q0_j (P_j - P0_j) - P0_j (Q_j - Q0_j)) / 2 - increment; P_j is the load
  // factor (displacement loads) or the conjugate (tractions), Q_j the other one.
  a                            = 0.;
  VectorType          gradient = a;
  std::vector<double> d_conjugate;
  for (unsigned int j = 0; j < loads.size(); ++j)
    {
      const double P0 = constraint.start_P[j], Q0 = constraint.start_Q[j];
      if (P0 == 0. && Q0 == 0.)
        continue;
      system.conjugate_derivatives(j, gradient, d_conjugate);
      // d g / d conjugate_j and d g / d factor_j:
      const double by_conjugate = dg.is_displacement_load(j) ? -0.5 * P0 : 0.5 * Q0;
      const double by_factor    = dg.is_displacement_load(j) ? 0.5 * Q0 : -0.5 * P0;
      a.add(by_conjugate, gradient);
      for (unsigned int m = 0; m < b.size(); ++m)
        b[m] += by_conjugate * d_conjugate[m];
      b[j] += by_factor;
    }
}

template <int dim, class System>
bool
QuasiStaticSolver<dim, System>::newton_step(const LoadStage &stage,
                                            StepConstraint  &constraint,
                                            unsigned int    &iterations)
{
  // The load factors that are unknowns of this step, each with its constraint: the
  // stage's own under path following, a servo load under its force.
  std::vector<StepConstraint> borders;
  loads = loads_committed;
  if (constraint.control == Control::displacement)
    loads[stage.load] += constraint.increment;
  else
    borders.push_back(constraint);
  if (stage.servo_load != dealii::numbers::invalid_unsigned_int)
    {
      StepConstraint servo;
      servo.control       = Control::force;
      servo.bordered_load = stage.servo_load;
      servo.target_force  = stage.servo_force / (dim == 2 ? dg.description().thickness : 1.);
      borders.push_back(servo);
    }
  const unsigned int n_b = borders.size();

  x = x_committed;
  {
    dealii::TimerOutput::Scope scope(timers, "assembly and factorisation");
    system.evaluate(x, loads, !tangent_current);
  }
  tangent_current = false;

  VectorType start_x, rhs, a;
  system.initialize_vector(start_x);
  system.initialize_vector(rhs);
  system.initialize_vector(a);
  std::vector<VectorType> dx_load(n_b), gradients(n_b);
  for (unsigned int i = 0; i < n_b; ++i)
    {
      system.initialize_vector(dx_load[i]);
      system.initialize_vector(gradients[i]);
    }
  std::vector<double> g(n_b), g_scale(n_b);
  for (unsigned int i = 0; i < n_b; ++i)
    g_scale[i] = borders[i].control == Control::force
                     ? std::max(std::abs(borders[i].target_force), 1e-300)
                     : std::abs(borders[i].increment);
  const auto constraint_values = [&]() {
    for (unsigned int i = 0; i < n_b; ++i)
      g[i] = constraint_value(borders[i]);
  };
  const auto merit = [&](const double residual, const double scale) {
    double value = (residual / scale) * (residual / scale);
    for (unsigned int i = 0; i < n_b; ++i)
      value += (g[i] / g_scale[i]) * (g[i] / g_scale[i]);
    return value;
  };

  // Per iteration: did any point switch between dissipating and not since the last one?
  // (Only the energy constraint acts on cycling, see run_stage.)
  const bool        watch_branches = constraint.control == Control::dissipation;
  std::vector<bool> dissipating, dissipating_before, switched;
  branches_cycled = false;

  for (unsigned int it = 0;; ++it)
    {
      if (watch_branches)
        {
          dg.interface().dissipating_points(dissipating);
          unsigned int switches = 0;
          for (unsigned int p = 0; it > 0 && p < dissipating.size(); ++p)
            switches += dissipating[p] != dissipating_before[p] ? 1 : 0;
          switched.push_back(dealii::Utilities::MPI::sum(switches, dg.communicator()) > 0);
          dissipating_before.swap(dissipating);
        }

      last_residual      = residual_norm();
      const double scale = std::max(system.force_scale(), 1e-3 * largest_scale);
      constraint_values();
      bool constraints_met = true;
      for (unsigned int i = 0; i < n_b; ++i)
        constraints_met &=
            std::isfinite(g[i]) && std::abs(g[i]) <= constraint_tolerance(borders[i]);
      if (newton.verbose)
        {
          pcout << "      iteration " << it << "  |R| = " << scientific(last_residual)
                << "  |R|/scale = " << scientific(last_residual / scale);
          for (unsigned int i = 0; i < n_b; ++i)
            pcout << "  |g" << i << "| = " << scientific(std::abs(g[i]) / g_scale[i]);
          pcout << std::endl;
        }
      if (!std::isfinite(last_residual))
        return false;
      if (constraints_met &&
          last_residual <= std::max(newton.residual_tolerance * scale, system.roundoff_floor()))
        {
          iterations      = it;
          tangent_current = true;
          largest_scale   = std::max(largest_scale, system.force_scale());
          return true;
        }
      if (it == newton.max_iterations)
        {
          // Cycling between branches, not slow convergence on one: points still switch
          // in at least two of the last four iterations.
          branches_cycled = std::count(switched.end() - std::min<std::size_t>(4, switched.size()),
                                       switched.end(),
                                       true) >= 2;
          return false;
        }

      // Bordered solve, one factorisation: K dx1 = -R and K dx_i = -q_i for every
      // unknown load factor, then their increments from the linearised constraints
      // g_i + a_i . dx + sum_j b_ij dlambda_j = 0.
      rhs = system.residual();
      rhs *= -1.;
      {
        dealii::TimerOutput::Scope scope(timers, "linear solve");
        system.solve(rhs, dx);
        for (unsigned int i = 0; i < n_b; ++i)
          {
            rhs = system.load_derivative(borders[i].bordered_load);
            rhs *= -1.;
            system.solve(rhs, dx_load[i]);
          }
      }
      std::vector<double> d_lambda(n_b, 0.);
      if (n_b > 0)
        {
          dealii::FullMatrix<double> M(n_b, n_b);
          dealii::Vector<double>     right(n_b), solution(n_b);
          std::vector<double>        b;
          for (unsigned int i = 0; i < n_b; ++i)
            {
              linearize_constraint(borders[i], a, b);
              right[i] = -(g[i] + a * dx);
              for (unsigned int j = 0; j < n_b; ++j)
                M(i, j) = a * dx_load[j] + b[borders[j].bordered_load];
            }
          if (n_b == 1)
            {
              if (!(std::abs(M(0, 0)) > 0.))
                return false;
              solution[0] = right[0] / M(0, 0);
            }
          else
            {
              if (!(std::abs(M.determinant()) > 0.))
                return false;
              M.gauss_jordan();
              M.vmult(solution, right);
            }
          for (unsigned int i = 0; i < n_b; ++i)
            {
              d_lambda[i] = solution[i];
              dx.add(d_lambda[i], dx_load[i]);
            }
        }

      // Backtracking line search on the residual (and the constraints). The trial
      // state is x itself: the constraints read the state last evaluated. From rest
      // (no force yet, scale 0) the merit is undefined and the full step is taken.
      const double        start = merit(last_residual, scale);
      std::vector<double> start_loads(n_b);
      for (unsigned int i = 0; i < n_b; ++i)
        start_loads[i] = loads[borders[i].bordered_load];
      start_x      = x;
      double alpha = 1.;
      for (unsigned int search = 0;; ++search)
        {
          x = start_x;
          x.add(alpha, dx);
          for (unsigned int i = 0; i < n_b; ++i)
            loads[borders[i].bordered_load] = start_loads[i] + alpha * d_lambda[i];
          {
            dealii::TimerOutput::Scope scope(timers, "assembly and factorisation");
            system.evaluate(x, loads, true);
          }
          constraint_values();
          if (!std::isfinite(start) || merit(residual_norm(), scale) < start ||
              search == newton.line_search_steps)
            break;
          alpha *= 0.5;
        }
    }
}

template <int dim, class System>
void
QuasiStaticSolver<dim, System>::record_step(const LoadStage &stage, const unsigned int iterations)
{
  CohesiveInterface<dim> &interface = dg.interface();
  interface.commit();
  x_committed = x;

  const double thickness = dim == 2 ? dg.description().thickness : 1.;
  for (unsigned int k = 0; k < loads.size(); ++k)
    {
      const double conjugate = system.conjugate(k);
      const double change    = loads[k] - loads_committed[k];
      if (dg.is_displacement_load(k))
        figures.work_external += 0.5 * (conjugates_committed[k] + conjugate) * change * thickness;
      else
        figures.work_external += 0.5 * (loads_committed[k] + loads[k]) *
                                 (conjugate - conjugates_committed[k]) * thickness;
      conjugates_committed[k] = conjugate;
    }
  travelled += std::abs(loads[stage.load] - loads_committed[stage.load]);
  loads_committed = loads;

  const InterfaceTotals totals       = interface.totals(dg.communicator());
  const unsigned int    k            = stage.load;
  const double          load_before  = figures.load_factor;
  const double          force_before = figures.force;
  figures.load_factor                = loads[k];
  if (dg.is_displacement_load(k))
    {
      figures.displacement = loads[k];
      figures.force        = system.conjugate(k) * thickness;
    }
  else
    {
      // Mean displacement along the traction, and the total applied force.
      figures.displacement = system.conjugate(k) / dg.traction_area(k);
      figures.force        = loads[k] * dg.traction_area(k) * thickness;
    }
  figures.crack_ratio          = totals.area > 0. ? totals.broken_area / totals.area : 0.;
  figures.energy_elastic       = system.elastic_energy() * thickness;
  figures.energy_interface     = totals.stored_energy * thickness;
  figures.dissipation_cohesive = totals.dissipation_cohesive * thickness;
  figures.dissipation_friction = totals.dissipation_friction * thickness;
  last_slope                   = (std::abs(figures.force) - std::abs(force_before)) /
               std::max(std::abs(figures.load_factor - load_before), 1e-300);
  if (std::abs(figures.force) > peak)
    {
      peak_forces.resize(loads.size());
      for (unsigned int j = 0; j < loads.size(); ++j)
        peak_forces[j] = (dg.is_displacement_load(j) ? conjugates_committed[j]
                                                     : loads[j] * dg.traction_area(j)) *
                         thickness;
      peak    = std::abs(figures.force);
      peak_at = figures.displacement;
    }

  ++n_steps;
  n_iterations += iterations;
  const double time = travelled / stepping.loading_velocity;
  // Collective (a distributed dot product): before the rank-0 part.
  std::vector<double> measure_values;
  for (unsigned int m = 0; m < measure_gradients.size(); ++m)
    measure_values.push_back(linear_value(measure_gradients[m], measure_load_weights[m]));
  if (history)
    {
      std::vector<double> row = {double(n_steps),
                                 time,
                                 figures.load_factor,
                                 figures.displacement,
                                 figures.force,
                                 figures.crack_ratio,
                                 figures.work_external,
                                 figures.energy_elastic,
                                 figures.energy_interface,
                                 figures.dissipation_cohesive,
                                 figures.dissipation_friction,
                                 double(iterations),
                                 clock.wall_time()};
      for (unsigned int j = 0; j < loads.size(); ++j)
        if (dg.is_displacement_load(j))
          row.insert(row.end(), {loads[j], conjugates_committed[j] * thickness});
        else
          row.insert(row.end(), {loads[j], conjugates_committed[j] / dg.traction_area(j)});
      row.insert(row.end(), measure_values.begin(), measure_values.end());
      history->write_row(row);
    }

  pcout << "  step " << std::setw(4) << n_steps << "  load " << std::setw(11)
        << scientific(figures.load_factor, 4) << "  it " << std::setw(2) << iterations << "  |R| "
        << scientific(last_residual, 2) << "  crack " << std::fixed << std::setprecision(3)
        << figures.crack_ratio << "  force " << scientific(figures.force, 4) << std::endl;

  if (output_interval > 0 && n_steps % output_interval == 0)
    write_fields();
}

template <int dim, class System>
double &
QuasiStaticSolver<dim, System>::increment_of(const Control mode)
{
  return mode == Control::displacement ? increment_displacement
         : mode == Control::opening    ? increment_opening
                                       : increment_dissipation;
}

template <int dim, class System>
bool
QuasiStaticSolver<dim, System>::run_stage(const LoadStage &stage)
{
  const unsigned int k             = stage.load;
  const double       direction     = stage.target >= loads_committed[k] ? 1. : -1.;
  const double       thickness     = dim == 2 ? dg.description().thickness : 1.;
  const std::string &choice        = stepping.control;
  const bool         may_dissipate = choice == "dissipation" || choice == "automatic";
  // What the faces can dissipate: the floor of energy increments.
  fracture_energy_scale = std::max(dg.cohesive_law().mode_I_fracture_energy(),
                                   dg.cohesive_law().mode_II_fracture_energy()) *
                          dg.interface().totals(dg.communicator()).area * thickness;
  increment_displacement =
      stage.initial_increment > 0. ? stage.initial_increment : stepping.initial_increment;
  increment_opening = stepping.initial_increment;
  maximum_increment =
      stage.maximum_increment > 0. ? stage.maximum_increment : stepping.maximum_increment;
  // The peak, the slope and the force columns are those of this stage's load.
  peak          = 0.;
  peak_at       = 0.;
  last_slope    = 0.;
  figures.force = dg.is_displacement_load(k) ? conjugates_committed[k] * thickness
                                             : loads_committed[k] * dg.traction_area(k) * thickness;
  // Opening and slip control start under displacement control: up to the first limit
  // point it follows the one stable path and resolves the peak. A single point's jump
  // cannot stand in for the load before the failure has chosen it: early in a stage the
  // largest jumps are those the bulk and friction make near the supports, whose sense
  // need not follow the load (the most slipped point of the sheared box moves the same
  // way under either sense of push). A two-point measure is the user's choice of what
  // the load opens: it controls from the start.
  const bool indirect = choice == "opening" || choice == "slip";
  control             = choice == "two-point" ? Control::opening : Control::displacement;
  AssertThrow(stage.servo_load == dealii::numbers::invalid_unsigned_int ||
                  (stage.servo_load < loads.size() && stage.servo_load != k &&
                   dg.is_displacement_load(stage.servo_load)),
              dealii::ExcMessage("internal: a servo needs another, displacement load"));
  unsigned int cutbacks   = 0;
  const double start_load = loads_committed[k];
  // Failures of a step whose Newton solve cycled between branches, enlargements of its
  // release (see below), and the release it first cycled at.
  constexpr unsigned int maximum_enlargements   = 3;
  unsigned int           cycled_failures        = 0;
  unsigned int           enlargements           = 0;
  double                 release_at_first_cycle = 0.;
  dg.interface().set_reference_jumps();
  pcout << "Stage '" << stage.name << "' (control: " << choice << ")" << std::endl;

  while (true)
    {
      if (stage.until_separation && figures.crack_ratio >= 1. - 1e-12)
        {
          stop_message = "complete separation (crack ratio 1)";
          return true;
        }
      const double remaining = stage.target - loads_committed[k];
      if (direction * remaining <= 1e-12 * std::max(1., std::abs(stage.target)))
        {
          stop_message = "stage '" + stage.name + "' reached its target load";
          return true;
        }
      if (peak > 0. && std::abs(figures.force) < peak)
        {
          if (stepping.stop_force_fraction > 0. &&
              std::abs(figures.force) <= stepping.stop_force_fraction * peak)
            {
              stop_message = "the force fell below " + scientific(stepping.stop_force_fraction, 2) +
                             " of its peak after the peak";
              return true;
            }
          if (direction * (loads_committed[k] - start_load) <= 0. && n_steps > 0)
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
                         std::to_string(stepping.maximum_steps) + ")";
          return false;
        }

      StepConstraint constraint;
      constraint.control       = control;
      constraint.bordered_load = k;
      if (control == Control::displacement)
        constraint.increment = direction * std::min(increment_displacement, std::abs(remaining));
      else if (control == Control::opening)
        {
          if (choice == "two-point")
            {
              constraint.measure_gradient     = measure_gradients[0];
              constraint.measure_load_weights = measure_load_weights[0];
            }
          else
            {
              const auto widest = dg.interface().largest_jump(choice == "slip", dg.communicator());
              if (widest.point == dealii::numbers::invalid_unsigned_int)
                control = constraint.control = Control::displacement;
              // Until the stage has opened or slipped a point, no point and no sense of
              // the jump says which way the stage loads: one step under displacement
              // control.
              else if (!(widest.since_reference > 0.))
                constraint.control = Control::displacement;
              else
                system.jump_functional(widest.point,
                                       widest.direction,
                                       constraint.measure_gradient,
                                       constraint.measure_load_weights);
            }
          if (constraint.control == Control::opening)
            {
              // At the committed state (the step starts there).
              constraint.start_measure =
                  linear_value(constraint.measure_gradient, constraint.measure_load_weights);
              constraint.increment = increment_opening;
            }
          if (constraint.control == Control::displacement)
            constraint.increment =
                direction * std::min(increment_displacement, std::abs(remaining));
        }
      else
        {
          conjugate_pairs(
              loads_committed, conjugates_committed, constraint.start_P, constraint.start_Q);
          constraint.increment = increment_dissipation / thickness;
        }

      unsigned int iterations = 0;
      bool         converged  = newton_step(stage, constraint, iterations);
      const bool   cycled     = !converged && branches_cycled;
      // Why a converged step is turned down (the failure path below says so).
      std::string rejection;
      if (!converged)
        {
          // Retry with secant tangents in softening before cutting the step back.
          restore();
          dg.interface().use_secant_softening(true);
          const unsigned int full = newton.max_iterations;
          newton.max_iterations   = 4 * full;
          converged               = newton_step(stage, constraint, iterations);
          newton.max_iterations   = full;
          dg.interface().use_secant_softening(false);
          tangent_current = false;
        }
      // A force target: aim the step that would overshoot it by a secant.
      if (converged && control == Control::displacement && std::isfinite(stage.target_force) &&
          std::abs(trial_force(stage)) > std::abs(stage.target_force) * (1. + 1e-6))
        {
          const double F0 = std::abs(figures.force), F1 = std::abs(trial_force(stage));
          const double aimed = std::abs(loads[k] - loads_committed[k]) *
                               (std::abs(stage.target_force) - F0) / (F1 - F0);
          restore();
          increment_displacement = std::max(aimed, stepping.minimum_increment);
          continue;
        }
      // Approaching a maximum of the force the response bends: a step whose slope
      // falls below half the last one (or turns negative) is redone finer until it
      // is shorter than the peak resolution, so no step jumps over the peak.
      const double step  = loads[k] - loads_committed[k];
      const double slope = (std::abs(trial_force(stage)) - std::abs(figures.force)) /
                           std::max(std::abs(step), 1e-300);
      if (converged && control == Control::displacement && last_slope > 0. &&
          slope < 0.5 * last_slope &&
          std::abs(step) > stepping.peak_resolution * std::abs(loads_committed[k]))
        {
          restore();
          increment_displacement = 0.5 * std::abs(step);
          continue;
        }
      // The energy constraint also has elastic-unloading solutions far away; a
      // step that prescribes a release must open the interface further.
      if (converged && control == Control::dissipation &&
          !dg.interface().advances(dg.communicator()))
        {
          converged = false;
          rejection = "it does not open the interface further";
        }
      // The release (Q0 dP - P0 dQ) / 2 is what a step dissipates only to first order in
      // the step. Along a branch that reloads nearly linearly it stays about zero, so the
      // constraint is met only past the next peak, by a step that jumped over it and
      // dissipated more than any step may release (k0 / (E/h) = 1e3 in the stability
      // battery, reloading after its first faces broke: 2.7 J in one step for a release
      // of 0.072 J, at most 0.20 J, and the trapezoidal work missed 2.6 J of it, a quarter
      // of G x area). Such a step is told by its energies: a step that follows the path
      // dissipates what it releases up to the first-order error, which its trapezoidal
      // work balances, while this one dissipated more than the largest release beyond the
      // energy tolerance and its work misses much of that. It is redone, if it reloaded
      // under displacement control, which climbs to the next peak and resolves it, else
      // with half the release.
      if (converged && control == Control::dissipation)
        {
          const double dissipated = trial_dissipation();
          const double largest    = stepping.maximum_dissipation_increment * work_scale();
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
                  control = Control::displacement;
                  pcout << "    it reloaded: back to displacement control" << std::endl;
                  continue;
                }
              converged = false;
              rejection = "it dissipated more than the largest release";
            }
        }
      if (converged && control == Control::displacement && !energy_consistent(false))
        {
          // The trapezoidal work of the step misses the energy it stored and
          // dissipated: the step jumped over structure in the response. (Only
          // under displacement control: the path constraints size their steps by
          // opening or energy, and their steps pass turning points of the force,
          // where the trapezoidal rule is poor by nature.)
          restore();
          increment_of(control) *= 0.5;
          pcout << "    step rejected by the energy check: increment "
                << scientific(increment_of(control), 3) << std::endl;
          continue;
        }
      if (converged)
        {
          cutbacks                         = 0;
          cycled_failures                  = 0;
          enlargements                     = 0;
          const double        force_before = figures.force;
          const double        dissipated   = figures.dissipation_cohesive;
          std::vector<double> P0, Q0, P1, Q1;
          conjugate_pairs(loads_committed, conjugates_committed, P0, Q0);
          conjugate_pairs(loads, current_conjugates(), P1, Q1);
          step_release = released_energy(P0, Q0, P1, Q1) * thickness;
          record_step(stage, iterations);

          double      &increment = increment_of(control);
          const double largest   = control == Control::dissipation
                                       ? stepping.maximum_dissipation_increment * work_scale()
                                       : maximum_increment;
          const double smallest  = control == Control::dissipation ? 1e-12 * fracture_energy_scale
                                                                   : stepping.minimum_increment;
          if (iterations <= stepping.target_iterations / 2 + 1)
            increment = std::min(1.5 * increment, largest);
          else if (iterations > stepping.target_iterations)
            increment = std::max(0.6 * increment, smallest);

          // Automatic switching: to the path constraint once the faces dissipate (the
          // failure has begun where it will run), back to displacement control when, well
          // past the peak, the response hardens again without dissipating (reloading,
          // contact).
          if (indirect && control == Control::displacement &&
              figures.dissipation_cohesive > dissipated)
            {
              control = Control::opening;
              pcout << "    switching to " << choice << " control" << std::endl;
            }
          else if (may_dissipate && control != Control::dissipation &&
                   figures.dissipation_cohesive > dissipated && step_release > 0.)
            {
              control = Control::dissipation;
              increment_dissipation =
                  std::clamp(step_release,
                             1e-6 * fracture_energy_scale,
                             stepping.initial_dissipation_increment * work_scale());
              pcout << "    switching to dissipation control, increment "
                    << scientific(increment_dissipation, 3) << " J" << std::endl;
            }
          else if (choice == "automatic" && control == Control::dissipation &&
                   direction * step > 0. && std::abs(figures.force) > std::abs(force_before) &&
                   figures.dissipation_cohesive <= dissipated &&
                   std::abs(figures.force) < 0.9 * peak)
            {
              control = Control::displacement;
              pcout << "    the response hardens: back to displacement control" << std::endl;
            }
          continue;
        }

      // Failed: back to the last converged state, halve the step. Under displacement
      // control near a limit point the path constraint can take over.
      restore();
      if (indirect && control == Control::displacement)
        {
          control = Control::opening;
          pcout << "    switching to " << choice << " control at a limit point" << std::endl;
          continue;
        }
      if (may_dissipate && control == Control::displacement && step_release > 0.)
        {
          control               = Control::dissipation;
          increment_dissipation = std::clamp(step_release,
                                             1e-6 * fracture_energy_scale,
                                             stepping.initial_dissipation_increment * work_scale());
          pcout << "    switching to dissipation control at a limit point, increment "
                << scientific(increment_dissipation, 3) << " J" << std::endl;
          continue;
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
      if (control == Control::dissipation && constraint.control == Control::dissipation)
        {
          const double largest = stepping.maximum_dissipation_increment * work_scale();
          cycled_failures += cycled ? 1 : 0;
          if (cycled && cycled_failures == 1)
            release_at_first_cycle = increment_dissipation;
          else if (cycled && enlargements < maximum_enlargements &&
                   release_at_first_cycle * std::pow(2., enlargements) < largest)
            {
              ++enlargements;
              increment_dissipation =
                  std::min(release_at_first_cycle * std::pow(2., enlargements), largest);
              pcout << "    Newton cycles between loading and unloading branches: enlarging "
                       "the release to "
                    << scientific(increment_dissipation, 3) << " J" << std::endl;
              continue;
            }
          else if (enlargements > 0 && enlargements <= maximum_enlargements)
            {
              // Enlarging did not help: cut back on from the halved release.
              increment_dissipation = 0.5 * release_at_first_cycle;
              enlargements          = maximum_enlargements + 1;
            }
        }
      double &increment = increment_of(constraint.control);
      increment *= 0.5;
      ++cutbacks;
      const std::string failure =
          rejection.empty() ? "Newton did not converge (|R| = " + scientific(last_residual, 2) + ")"
                            : "step rejected: " + rejection;
      pcout << "    " << failure << ": cutting the increment to " << scientific(increment, 3)
            << std::endl;
      if (control == Control::dissipation && cutbacks >= 4)
        {
          // Near the end of the softening the constraint degenerates (no energy left).
          control = Control::displacement;
          pcout << "    falling back to displacement control" << std::endl;
        }
      const double smallest = control == Control::dissipation ? 1e-12 * fracture_energy_scale
                                                              : stepping.minimum_increment;
      if (cutbacks > stepping.maximum_cutbacks || increment_of(control) < smallest)
        {
          stop_message = (rejection.empty() ? "Newton did not converge" : "no step accepted") +
                         std::string(" at step ") + std::to_string(n_steps + 1) + " (stage '" +
                         stage.name + "', load factor " + scientific(loads_committed[k]) +
                         ", residual " + scientific(last_residual, 2) + ") after " +
                         std::to_string(cutbacks) + " cutbacks of the increment" +
                         (rejection.empty() ? "" : " (" + rejection + ")");
          return false;
        }
    }
}

template <int dim, class System>
double
QuasiStaticSolver<dim, System>::work_scale() const
{
  return std::max(std::abs(figures.work_external), 1e-6 * fracture_energy_scale);
}

template <int dim, class System>
bool
QuasiStaticSolver<dim, System>::energy_consistent(const bool of_dissipation) const
{
  const double thickness = dim == 2 ? dg.description().thickness : 1.;
  double       work      = 0.;
  for (unsigned int k = 0; k < loads.size(); ++k)
    {
      const double change = loads[k] - loads_committed[k];
      if (dg.is_displacement_load(k))
        work += 0.5 * (conjugates_committed[k] + system.conjugate(k)) * change;
      else
        work +=
            0.5 * (loads_committed[k] + loads[k]) * (system.conjugate(k) - conjugates_committed[k]);
    }
  work *= thickness;
  const InterfaceTotals totals       = dg.interface().totals(dg.communicator());
  const double          stored_after = (system.elastic_energy() + totals.stored_energy +
                               totals.dissipation_cohesive + totals.dissipation_friction) *
                              thickness;
  const double stored_before = figures.energy_elastic + figures.energy_interface +
                               figures.dissipation_cohesive + figures.dissipation_friction;
  const double change = stored_after - stored_before;
  const double scale =
      of_dissipation ? std::abs(trial_dissipation()) : std::max(std::abs(work), std::abs(change));
  return std::abs(work - change) <=
         stepping.energy_tolerance * scale + 1e-6 * fracture_energy_scale;
}

template <int dim, class System>
void
QuasiStaticSolver<dim, System>::restore()
{
  x     = x_committed;
  loads = loads_committed;
  dg.interface().reset_trial();
  tangent_current = false;
}

template <int dim, class System>
double
QuasiStaticSolver<dim, System>::trial_force(const LoadStage &stage) const
{
  const double thickness = dim == 2 ? dg.description().thickness : 1.;
  return (dg.is_displacement_load(stage.load) ? system.conjugate(stage.load)
                                              : loads[stage.load] * dg.traction_area(stage.load)) *
         thickness;
}

template <int dim, class System>
double
QuasiStaticSolver<dim, System>::trial_dissipation() const
{
  const double          thickness = dim == 2 ? dg.description().thickness : 1.;
  const InterfaceTotals totals    = dg.interface().totals(dg.communicator());
  return (totals.dissipation_cohesive + totals.dissipation_friction) * thickness -
         (figures.dissipation_cohesive + figures.dissipation_friction);
}

template <int dim, class System>
void
QuasiStaticSolver<dim, System>::write_fields()
{
  dealii::TimerOutput::Scope scope(timers, "output");
  system.evaluate(x_committed, loads_committed, false);
  fields.write(n_outputs++, travelled / stepping.loading_velocity, system.displacement());
}

template <int dim, class System>
JsonObject
QuasiStaticSolver<dim, System>::summary(const std::string &scene, const bool converged) const
{
  const InterfaceTotals totals    = dg.interface().totals(dg.communicator());
  const double          thickness = dim == 2 ? dg.description().thickness : 1.;
  const double          stored    = figures.energy_elastic + figures.energy_interface +
                        figures.dissipation_cohesive + figures.dissipation_friction;
  const double balance =
      std::abs(figures.work_external - stored) / std::max(std::abs(figures.work_external), 1e-300);

  JsonObject json;
  json.add("scene", scene)
      .add("converged", converged)
      .add("message", stop_message)
      .add("peak_force", peak)
      .add("displacement_at_peak", peak_at)
      .add("peak_traction", totals.area > 0. ? peak / (totals.area * thickness) : 0.)
      .add("dissipation_cohesive", figures.dissipation_cohesive)
      .add("dissipation_friction", figures.dissipation_friction)
      .add("work_external", figures.work_external)
      .add("energy_elastic", figures.energy_elastic)
      .add("energy_interface", figures.energy_interface)
      .add("energy_balance_error", balance)
      .add("crack_ratio", figures.crack_ratio)
      .add("steps", n_steps)
      .add("newton_iterations", n_iterations)
      .add("wall_seconds", clock.wall_time())
      .add("n_dofs", static_cast<unsigned long>(dg.dof_handler().n_dofs()))
      .add("n_cells",
           static_cast<unsigned long>(dg.dof_handler().get_triangulation().n_global_active_cells()))
      .add("n_cohesive_faces",
           dealii::Utilities::MPI::sum(dg.interface().n_faces(), dg.communicator()))
      .add("n_bonded_faces", dg.n_bonded_faces())
      .add("cohesive_area", totals.area * thickness)
      .add("mpi_ranks", dealii::Utilities::MPI::n_mpi_processes(dg.communicator()));

  JsonObject timing;
  for (const auto &[section, seconds] :
       timers.get_summary_data(dealii::TimerOutput::total_wall_time))
    timing.add(section, seconds);
  json.add("timings", timing);
  return json;
}

template <int dim, class System>
const std::string &
QuasiStaticSolver<dim, System>::message() const
{
  return stop_message;
}

template <int dim, class System>
const StateFigures &
QuasiStaticSolver<dim, System>::current() const
{
  return figures;
}

template <int dim, class System>
double
QuasiStaticSolver<dim, System>::peak_force() const
{
  return peak;
}

template <int dim, class System>
double
QuasiStaticSolver<dim, System>::displacement_at_peak() const
{
  return peak_at;
}

template <int dim, class System>
const std::vector<double> &
QuasiStaticSolver<dim, System>::forces_at_peak() const
{
  return peak_forces;
}

template <int dim, class System>
unsigned int
QuasiStaticSolver<dim, System>::steps() const
{
  return n_steps;
}

template <int dim, class System>
unsigned int
QuasiStaticSolver<dim, System>::total_iterations() const
{
  return n_iterations;
}

template <int dim, class System>
double
QuasiStaticSolver<dim, System>::wall_seconds() const
{
  return clock.wall_time();
}

template <int dim, class System>
dealii::ConditionalOStream &
QuasiStaticSolver<dim, System>::out()
{
  return pcout;
}

template class QuasiStaticSolver<2, SparseSystem<2>>;
template class QuasiStaticSolver<3, SparseSystem<3>>;
template class QuasiStaticSolver<2, CondensedSystem<2>>;
template class QuasiStaticSolver<3, CondensedSystem<3>>;
} // namespace ljcz
