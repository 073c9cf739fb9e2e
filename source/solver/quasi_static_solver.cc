#include <ljcz/solver/condensed_system.h>
#include <ljcz/solver/quasi_static_solver.h>
#include <ljcz/solver/sparse_system.h>

#include <deal.II/base/mpi.h>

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
                                                    const std::string &output_directory,
                                                    const unsigned int output_interval,
                                                    const dealii::Timer &run_clock)
    : system(system)
    , dg(system.model())
    , newton(newton)
    , stepping(stepping)
    , directory(output_directory)
    , output_interval(output_interval)
    , clock(run_clock)
    , pcout(std::cout, dealii::Utilities::MPI::this_mpi_process(dg.communicator()) == 0)
    , timers(dg.communicator(), pcout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times)
    , fields(dg, output_directory)
  {
    system.initialize_vector(x);
    system.initialize_vector(x_committed);
    system.initialize_vector(dx);
    loads.assign(dg.description().n_loads, 0.);
    loads_committed      = loads;
    conjugates_committed = loads;
    if (dealii::Utilities::MPI::this_mpi_process(dg.communicator()) == 0)
      {
        history = std::make_unique<CsvWriter>(directory + "/history.csv", history_columns);
        history->write_row(std::vector<double>(history_columns.size(), 0.));
      }
  }


  template <int dim, class System>
  double
  QuasiStaticSolver<dim, System>::residual_norm() const
  {
    return system.residual().l2_norm();
  }


  template <int dim, class System>
  void
  QuasiStaticSolver<dim, System>::conjugate_pair(const LoadStage &stage,
                                                 const double     factor,
                                                 const double     conjugate,
                                                 double          &P,
                                                 double          &Q) const
  {
    const bool displacement_load = dg.is_displacement_load(stage.load);
    P                            = displacement_load ? factor : conjugate;
    Q                            = displacement_load ? conjugate : factor;
  }


  template <int dim, class System>
  double
  QuasiStaticSolver<dim, System>::constraint_value(const LoadStage      &stage,
                                                   const StepConstraint &constraint) const
  {
    switch (constraint.control)
      {
        case Control::displacement:
          return 0.;
        case Control::opening:
          return dg.interface().opening(constraint.point, dg.communicator()) -
                 constraint.start_opening - constraint.increment;
        case Control::dissipation:
          {
            double P = 0., Q = 0.;
            conjugate_pair(stage, loads[stage.load], system.conjugate(stage.load), P, Q);
            return 0.5 * (constraint.start_Q * (P - constraint.start_P) -
                          constraint.start_P * (Q - constraint.start_Q)) -
                   constraint.increment;
          }
      }
    return 0.;
  }


  template <int dim, class System>
  void
  QuasiStaticSolver<dim, System>::linearize_constraint(const LoadStage      &stage,
                                                       const StepConstraint &constraint,
                                                       VectorType           &a,
                                                       double               &b) const
  {
    const unsigned int k = stage.load;
    if (constraint.control == Control::opening)
      {
        a = constraint.opening_gradient;
        b = constraint.opening_load_weights[k];
        return;
      }
    double d_lambda = 0.;
    system.conjugate_derivatives(k, a, d_lambda);
    if (dg.is_displacement_load(k))
      {
        // g = (Q0 (lambda - lambda0) - lambda0 (F - F0)) / 2
        a *= -0.5 * constraint.start_P;
        b = 0.5 * constraint.start_Q - 0.5 * constraint.start_P * d_lambda;
      }
    else
      {
        // g = (lambda0 (d - d0) - d0 (lambda - lambda0)) / 2
        a *= 0.5 * constraint.start_Q;
        b = -0.5 * constraint.start_P + 0.5 * constraint.start_Q * d_lambda;
      }
  }


  template <int dim, class System>
  bool
  QuasiStaticSolver<dim, System>::newton_step(const LoadStage &stage,
                                              StepConstraint  &constraint,
                                              unsigned int    &iterations)
  {
    const unsigned int k = stage.load;
    loads                = loads_committed;
    if (constraint.control == Control::displacement)
      loads[k] += constraint.increment;
    x = x_committed;
    {
      dealii::TimerOutput::Scope scope(timers, "assembly and factorisation");
      system.evaluate(x, loads, !tangent_current);
    }
    tangent_current = false;

    const bool bordered = constraint.control != Control::displacement;
    VectorType trial, rhs, dx_load, a;
    system.initialize_vector(trial);
    system.initialize_vector(rhs);
    system.initialize_vector(dx_load);
    system.initialize_vector(a);
    const double g_scale = std::abs(constraint.increment);
    const auto   merit   = [&](const double residual, const double g, const double scale) {
      const double r = residual / scale, c = bordered ? g / g_scale : 0.;
      return r * r + c * c;
    };

    for (unsigned int it = 0;; ++it)
      {
        last_residual      = residual_norm();
        const double scale = std::max(system.force_scale(), 1e-3 * largest_scale);
        const double g     = constraint_value(stage, constraint);
        if (newton.verbose)
          pcout << "      iteration " << it << "  |R| = " << scientific(last_residual)
                << "  |R|/scale = " << scientific(last_residual / scale)
                << (bordered ? "  |g|/increment = " + scientific(std::abs(g) / g_scale) : "")
                << std::endl;
        if (!std::isfinite(last_residual) || !std::isfinite(g))
          return false;
        if (last_residual <= std::max(newton.residual_tolerance * scale, system.roundoff_floor()) &&
            std::abs(g) <= newton.residual_tolerance * g_scale)
          {
            iterations      = it;
            tangent_current = true;
            largest_scale   = std::max(largest_scale, system.force_scale());
            return true;
          }
        if (it == newton.max_iterations)
          return false;

        // Bordered solve, one factorisation: K dx1 = -R, K dx2 = -q, then the load
        // increment from the linearised constraint g + a . dx + b dlambda = 0.
        rhs = system.residual();
        rhs *= -1.;
        double d_lambda = 0.;
        {
          dealii::TimerOutput::Scope scope(timers, "linear solve");
          system.solve(rhs, dx);
          if (bordered)
            {
              rhs = system.load_derivative(k);
              rhs *= -1.;
              system.solve(rhs, dx_load);
            }
        }
        if (bordered)
          {
            double b = 0.;
            linearize_constraint(stage, constraint, a, b);
            const double denominator = a * dx_load + b;
            if (!(std::abs(denominator) > 0.))
              return false;
            d_lambda = -(g + a * dx) / denominator;
            dx.add(d_lambda, dx_load);
          }

        // Backtracking line search on the residual (and the constraint).
        const double start  = merit(last_residual, g, scale);
        const double load_0 = loads[k];
        double       alpha  = 1.;
        for (unsigned int search = 0;; ++search)
          {
            trial = x;
            trial.add(alpha, dx);
            loads[k] = load_0 + alpha * d_lambda;
            {
              dealii::TimerOutput::Scope scope(timers, "assembly and factorisation");
              system.evaluate(trial, loads, true);
            }
            const double now =
              merit(residual_norm(), constraint_value(stage, constraint), scale);
            if (now < start || search == newton.line_search_steps)
              break;
            alpha *= 0.5;
          }
        x = trial;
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

    const InterfaceTotals totals = interface.totals(dg.communicator());
    const unsigned int    k      = stage.load;
    const double          load_before = figures.load_factor;
    const double force_before    = figures.force;
    figures.load_factor          = loads[k];
    if (dg.is_displacement_load(k))
      {
        figures.displacement = loads[k];
        figures.force        = system.conjugate(k) * thickness;
      }
    else
      {
        figures.displacement = system.conjugate(k);
        figures.force        = loads[k];
      }
    figures.crack_ratio          = totals.area > 0. ? totals.broken_area / totals.area : 0.;
    figures.energy_elastic       = system.elastic_energy() * thickness;
    figures.energy_interface     = totals.stored_energy * thickness;
    figures.dissipation_cohesive = totals.dissipation_cohesive * thickness;
    figures.dissipation_friction = totals.dissipation_friction * thickness;
    last_slope = (std::abs(figures.force) - std::abs(force_before)) /
                 std::max(std::abs(figures.load_factor - load_before), 1e-300);
    if (std::abs(figures.force) > peak)
      {
        peak    = std::abs(figures.force);
        peak_at = figures.displacement;
      }

    ++n_steps;
    n_iterations += iterations;
    const double time = travelled / stepping.loading_velocity;
    if (history)
      history->write_row({double(n_steps),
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
                          clock.wall_time()});

    pcout << "  step " << std::setw(4) << n_steps << "  load " << std::setw(11)
          << scientific(figures.load_factor, 4) << "  it " << std::setw(2) << iterations
          << "  |R| " << scientific(last_residual, 2) << "  crack " << std::fixed
          << std::setprecision(3) << figures.crack_ratio << "  force "
          << scientific(figures.force, 4) << std::endl;

    if (output_interval > 0 && n_steps % output_interval == 0)
      write_fields();
  }


  template <int dim, class System>
  double &
  QuasiStaticSolver<dim, System>::increment_of(const Control mode)
  {
    return mode == Control::displacement ? increment_displacement :
           mode == Control::opening      ? increment_opening :
                                           increment_dissipation;
  }


  template <int dim, class System>
  bool
  QuasiStaticSolver<dim, System>::run_stage(const LoadStage &stage)
  {
    const unsigned int k         = stage.load;
    const double       direction = stage.target >= loads_committed[k] ? 1. : -1.;
    const double       thickness = dim == 2 ? dg.description().thickness : 1.;
    const std::string &choice    = stepping.control;
    const bool         may_dissipate = choice == "dissipation" || choice == "automatic";
    // What the faces can dissipate: the floor of energy increments.
    fracture_energy_scale = std::max(dg.cohesive_law().mode_I_fracture_energy(),
                                     dg.cohesive_law().mode_II_fracture_energy()) *
                            dg.interface().totals(dg.communicator()).area * thickness;
    if (increment_displacement == 0.)
      {
        increment_displacement = stepping.initial_increment;
        increment_opening      = stepping.initial_increment;
      }
    control = choice == "opening" ? Control::opening : Control::displacement;
    unsigned int cutbacks = 0;
    const double start_load = loads_committed[k];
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
        if (n_steps >= stepping.maximum_steps)
          {
            stop_message = "stopped at the step limit (Path following/Maximum steps = " +
                           std::to_string(stepping.maximum_steps) + ")";
            return false;
          }

        StepConstraint constraint;
        constraint.control = control;
        if (control == Control::displacement)
          constraint.increment = direction * std::min(increment_displacement, std::abs(remaining));
        else if (control == Control::opening)
          {
            const auto widest = dg.interface().largest_opening(dg.communicator());
            if (widest.first == dealii::numbers::invalid_unsigned_int)
              control = constraint.control = Control::displacement;
            else
              {
                constraint.point         = widest.first;
                constraint.start_opening = widest.second;
                constraint.increment     = increment_opening;
                system.jump_functional(constraint.point,
                                       constraint.opening_gradient,
                                       constraint.opening_load_weights);
              }
            if (control == Control::displacement)
              constraint.increment = direction * std::min(increment_displacement, std::abs(remaining));
          }
        else
          {
            conjugate_pair(stage,
                           loads_committed[k],
                           conjugates_committed[k],
                           constraint.start_P,
                           constraint.start_Q);
            constraint.increment = increment_dissipation / thickness;
          }

        unsigned int iterations = 0;
        bool         converged  = newton_step(stage, constraint, iterations);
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
          converged = false;
        if (converged && control == Control::displacement && !energy_consistent(stage))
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
            cutbacks                   = 0;
            const double force_before  = figures.force;
            const double dissipated    = figures.dissipation_cohesive;
            double       P0 = 0., Q0 = 0., P1 = 0., Q1 = 0.;
            conjugate_pair(stage, loads_committed[k], conjugates_committed[k], P0, Q0);
            conjugate_pair(stage, loads[k], system.conjugate(k), P1, Q1);
            step_release = 0.5 * (Q0 * (P1 - P0) - P0 * (Q1 - Q0)) * thickness;
            record_step(stage, iterations);

            double &increment = increment_of(control);
            const double largest =
              control == Control::dissipation ?
                stepping.maximum_dissipation_increment * work_scale() :
                stepping.maximum_increment;
            const double smallest =
              control == Control::dissipation ? 1e-12 * fracture_energy_scale :
                                                stepping.minimum_increment;
            if (iterations <= stepping.target_iterations / 2 + 1)
              increment = std::min(1.5 * increment, largest);
            else if (iterations > stepping.target_iterations)
              increment = std::max(0.6 * increment, smallest);

            // Automatic switching: to the dissipation constraint once the faces dissipate,
            // back to displacement control when, well past the peak, the response
            // hardens again without dissipating (reloading, contact).
            if (may_dissipate && control != Control::dissipation &&
                figures.dissipation_cohesive > dissipated && step_release > 0.)
              {
                control               = Control::dissipation;
                increment_dissipation = std::clamp(step_release,
                                                   1e-6 * fracture_energy_scale,
                                                   stepping.initial_dissipation_increment *
                                                     work_scale());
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
        // control near a limit point the dissipation constraint can take over.
        restore();
        if (may_dissipate && control == Control::displacement && step_release > 0.)
          {
            control               = Control::dissipation;
            increment_dissipation = std::clamp(step_release,
                                               1e-6 * fracture_energy_scale,
                                               stepping.initial_dissipation_increment *
                                                 work_scale());
            pcout << "    switching to dissipation control at a limit point, increment "
                  << scientific(increment_dissipation, 3) << " J" << std::endl;
            continue;
          }
        double &increment = increment_of(control);
        increment *= 0.5;
        ++cutbacks;
        pcout << "    Newton did not converge (|R| = " << scientific(last_residual, 2)
              << "): cutting the increment to " << scientific(increment, 3) << std::endl;
        if (control == Control::dissipation && cutbacks >= 4)
          {
            // Near the end of the softening the constraint degenerates (no energy left).
            control = Control::displacement;
            pcout << "    falling back to displacement control" << std::endl;
          }
        const double smallest = control == Control::dissipation ? 1e-12 * fracture_energy_scale :
                                                                  stepping.minimum_increment;
        if (cutbacks > stepping.maximum_cutbacks || increment_of(control) < smallest)
          {
            stop_message = "Newton did not converge at step " + std::to_string(n_steps + 1) +
                           " (stage '" + stage.name + "', load factor " +
                           scientific(loads_committed[k]) + ", residual " +
                           scientific(last_residual, 2) + ") after " + std::to_string(cutbacks) +
                           " cutbacks of the increment";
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
  QuasiStaticSolver<dim, System>::energy_consistent(const LoadStage &stage) const
  {
    const double thickness = dim == 2 ? dg.description().thickness : 1.;
    double       work      = 0.;
    for (unsigned int k = 0; k < loads.size(); ++k)
      {
        const double change = loads[k] - loads_committed[k];
        if (dg.is_displacement_load(k))
          work += 0.5 * (conjugates_committed[k] + system.conjugate(k)) * change;
        else
          work += 0.5 * (loads_committed[k] + loads[k]) *
                  (system.conjugate(k) - conjugates_committed[k]);
      }
    work *= thickness;
    const InterfaceTotals totals = dg.interface().totals(dg.communicator());
    const double          stored_after =
      (system.elastic_energy() + totals.stored_energy + totals.dissipation_cohesive +
       totals.dissipation_friction) *
      thickness;
    const double stored_before = figures.energy_elastic + figures.energy_interface +
                                 figures.dissipation_cohesive + figures.dissipation_friction;
    const double change = stored_after - stored_before;
    (void)stage;
    return std::abs(work - change) <=
           stepping.energy_tolerance * std::max(std::abs(work), std::abs(change)) +
             1e-6 * fracture_energy_scale;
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
    return dg.is_displacement_load(stage.load) ? system.conjugate(stage.load) * thickness :
                                                 loads[stage.load];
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
  const std::vector<double> &
  QuasiStaticSolver<dim, System>::load_factors() const
  {
    return loads_committed;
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
