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
  bool
  QuasiStaticSolver<dim, System>::newton_step(const LoadStage &stage,
                                              const double     step,
                                              unsigned int    &iterations)
  {
    loads = loads_committed;
    loads[stage.load] += step;
    x = x_committed;
    {
      dealii::TimerOutput::Scope scope(timers, "assembly and factorisation");
      system.evaluate(x, loads, !tangent_current);
    }
    tangent_current = false;

    VectorType trial, rhs;
    system.initialize_vector(trial);
    system.initialize_vector(rhs);
    for (unsigned int it = 0;; ++it)
      {
        last_residual      = residual_norm();
        const double scale = std::max(system.force_scale(), 1e-3 * largest_scale);
        if (newton.verbose)
          pcout << "      iteration " << it << "  |R| = " << scientific(last_residual)
                << "  |R|/scale = " << scientific(last_residual / scale) << std::endl;
        if (!std::isfinite(last_residual))
          return false;
        if (last_residual <= std::max(newton.residual_tolerance * scale, system.roundoff_floor()))
          {
            iterations      = it;
            tangent_current = true;
            largest_scale   = std::max(largest_scale, system.force_scale());
            return true;
          }
        if (it == newton.max_iterations)
          return false;

        rhs = system.residual();
        rhs *= -1.;
        {
          dealii::TimerOutput::Scope scope(timers, "linear solve");
          system.solve(rhs, dx);
        }

        // Backtracking line search on |R|.
        double alpha = 1.;
        for (unsigned int search = 0;; ++search)
          {
            trial = x;
            trial.add(alpha, dx);
            {
              dealii::TimerOutput::Scope scope(timers, "assembly and factorisation");
              system.evaluate(trial, loads, true);
            }
            if (residual_norm() < last_residual || search == newton.line_search_steps)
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
    previous_force               = figures.force;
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
  bool
  QuasiStaticSolver<dim, System>::run_stage(const LoadStage &stage)
  {
    const double direction = stage.target >= loads_committed[stage.load] ? 1. : -1.;
    if (increment == 0.)
      increment = stepping.initial_increment;
    unsigned int cutbacks = 0;
    pcout << "Stage '" << stage.name << "'" << std::endl;

    while (true)
      {
        if (stage.until_separation && figures.crack_ratio >= 1. - 1e-12)
          {
            stop_message = "complete separation (crack ratio 1)";
            return true;
          }
        const double remaining = std::abs(stage.target - loads_committed[stage.load]);
        if (remaining <= 1e-12 * std::max(1., std::abs(stage.target)))
          {
            stop_message = "stage '" + stage.name + "' reached its target load";
            return true;
          }
        if (n_steps >= stepping.maximum_steps)
          {
            stop_message = "stopped at the step limit (Path following/Maximum steps = " +
                           std::to_string(stepping.maximum_steps) + ")";
            return false;
          }

        const double step       = direction * std::min(increment, remaining);
        unsigned int iterations = 0;
        const bool   converged  = newton_step(stage, step, iterations);
        const bool   rising     = std::abs(figures.force) > std::abs(previous_force);
        if (converged && rising && std::abs(trial_force(stage)) < std::abs(figures.force) &&
            std::abs(step) > stepping.peak_resolution * std::abs(loads_committed[stage.load]))
          {
            // This step passed a maximum of the force: redo it finer.
            restore();
            increment = 0.5 * std::abs(step);
            continue;
          }
        if (converged)
          {
            cutbacks = 0;
            record_step(stage, iterations);
            if (iterations <= stepping.target_iterations / 2 + 1)
              increment = std::min(1.5 * increment, stepping.maximum_increment);
            else if (iterations > stepping.target_iterations)
              increment = std::max(0.6 * increment, stepping.minimum_increment);
            continue;
          }

        // Failed: back to the last converged state, halve the step.
        restore();
        increment *= 0.5;
        ++cutbacks;
        pcout << "    Newton did not converge (|R| = " << scientific(last_residual, 2)
              << "): cutting the increment to " << scientific(increment, 3) << std::endl;
        if (cutbacks > stepping.maximum_cutbacks || increment < stepping.minimum_increment)
          {
            stop_message = "Newton did not converge at step " + std::to_string(n_steps + 1) +
                           " (stage '" + stage.name + "', load factor " +
                           scientific(loads_committed[stage.load]) + ", residual " +
                           scientific(last_residual, 2) + ") after " + std::to_string(cutbacks) +
                           " cutbacks of the increment";
            return false;
          }
      }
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
