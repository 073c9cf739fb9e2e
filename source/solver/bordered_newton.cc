#include <ljcz/solver/bordered_newton.h>

#include <deal.II/base/mpi.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace ljcz
{
template <int dim, class VectorType>
BorderedNewton<dim, VectorType>::BorderedNewton(System                     &system,
                                                const NewtonParameters     &parameters,
                                                dealii::TimerOutput        &timers,
                                                dealii::ConditionalOStream &out)
    : system(system), parameters(parameters), timers(timers), out(out)
{
}

template <int dim, class VectorType>
NewtonResult
BorderedNewton<dim, VectorType>::solve(
    VectorType                                                 &x,
    std::vector<double>                                        &loads,
    const std::vector<const PathConstraint<dim, VectorType> *> &borders,
    const unsigned int                                          max_iterations,
    const bool                                                  watch_branches,
    const bool                                                  update_once)
{
  const unsigned int n_b = borders.size();
  {
    dealii::TimerOutput::Scope scope(timers, "assembly");
    system.evaluate(x, loads, !tangent_current);
  }
  tangent_current = false;

  VectorType start_x, rhs, a, dx;
  system.initialize_vector(start_x);
  system.initialize_vector(rhs);
  system.initialize_vector(a);
  system.initialize_vector(dx);
  std::vector<VectorType> dx_load(n_b);
  for (auto &vector : dx_load)
    system.initialize_vector(vector);
  std::vector<double> g(n_b);
  const auto          constraint_values = [&]() {
    for (unsigned int i = 0; i < n_b; ++i)
      g[i] = borders[i]->value(system, x, loads);
  };
  const auto merit = [&](const double residual, const double scale) {
    double value = (residual / scale) * (residual / scale);
    for (unsigned int i = 0; i < n_b; ++i)
      value += (g[i] / borders[i]->scale()) * (g[i] / borders[i]->scale());
    return value;
  };

  // Per iteration: did any point switch between dissipating and not since the last one?
  CohesiveInterface<dim> &interface = system.model().interface();
  const MPI_Comm          comm      = system.model().communicator();
  std::vector<bool>       dissipating, dissipating_before, switched;
  std::vector<double>     over_tolerance;

  // The active set (doc/solver.md, "Held branches"): from iteration hold_from on, every point
  // keeps the sides of its kinks that its jump selected then, and a solution is accepted only
  // on the sides its jumps select; where those are not the sides held, the points take them
  // and Newton goes on from there (a round, with an iteration budget of its own).
  const unsigned int hold_from = parameters.hold_branches_from;
  struct SelectOnReturn
  {
    CohesiveInterface<dim> &interface;
    ~SelectOnReturn()
    {
      interface.set_branch_rule(CohesiveInterface<dim>::BranchRule::selects);
    }
  } select_on_return{interface};
  unsigned int rounds = 0, round_start = 0;

  NewtonResult result;
  for (unsigned int it = 0;; ++it)
    {
      if (hold_from > 0 && it == hold_from)
        interface.hold_selected_branches();
      if (watch_branches)
        {
          interface.dissipating_points(dissipating);
          unsigned int switches = 0;
          for (unsigned int p = 0; it > 0 && p < dissipating.size(); ++p)
            switches += dissipating[p] != dissipating_before[p] ? 1 : 0;
          switched.push_back(dealii::Utilities::MPI::sum(switches, comm) > 0);
          dissipating_before.swap(dissipating);
        }

      result.residual    = system.residual().l2_norm();
      const double scale = std::max(system.force_scale(), 1e-3 * largest_scale);
      constraint_values();
      bool constraints_met = true;
      for (unsigned int i = 0; i < n_b; ++i)
        constraints_met &=
            std::isfinite(g[i]) && std::abs(g[i]) <= borders[i]->tolerance(system, x, loads);
      if (parameters.verbose)
        {
          std::ostringstream line;
          line << std::scientific << std::setprecision(4) << "      iteration " << it
               << "  |R| = " << result.residual << "  |R|/scale = " << result.residual / scale;
          for (unsigned int i = 0; i < n_b; ++i)
            line << "  |g" << i << "| = " << std::abs(g[i]) / borders[i]->scale();
          out << line.str() << std::endl;
        }
      if (!std::isfinite(result.residual))
        return result;
      const double tolerance =
          std::max(parameters.residual_tolerance * scale, system.roundoff_floor());
      over_tolerance.push_back(result.residual / tolerance);
      if (constraints_met && (it > 0 || !update_once) && result.residual <= tolerance)
        {
          // Held points whose jumps select other sides: the state on the sides selected is
          // the solution if it meets the tolerance too, or the branch tolerance (points at a
          // kink, whose sides every round swaps; the held state is not kept: friction held
          // sliding inside its cone would dissipate a negative energy). Else Newton goes on
          // from the sides selected, held there.
          if (hold_from > 0 && it >= hold_from)
            if (const unsigned int off = interface.points_off_their_branches(comm); off > 0)
              {
                // With the tangent: accepted, the next step starts from it; switched, the
                // next iteration solves with it. Held on the sides it records, the state is
                // the same.
                interface.set_branch_rule(CohesiveInterface<dim>::BranchRule::records);
                {
                  dealii::TimerOutput::Scope scope(timers, "assembly");
                  system.evaluate(x, loads, true);
                }
                interface.hold_selected_branches();
                const double selected_residual = system.residual().l2_norm();
                constraint_values();
                bool selected_met = true;
                for (unsigned int i = 0; i < n_b; ++i)
                  selected_met &= std::isfinite(g[i]) &&
                                  std::abs(g[i]) <= borders[i]->tolerance(system, x, loads);
                const bool solves = selected_met && selected_residual <= tolerance;
                const bool close =
                    selected_met && selected_residual <= parameters.branch_tolerance * scale;
                result.residual = selected_residual;
                if (close && !solves)
                  out << "      accepted within the branch tolerance, " << off
                      << " points having changed sides: |R| = " << std::scientific
                      << std::setprecision(2) << selected_residual / scale << " of the force scale"
                      << std::defaultfloat << std::endl;
                if (!solves && !close)
                  {
                    if (parameters.verbose)
                      out << "      " << off
                          << " points off their held sides (|R| = " << std::scientific
                          << std::setprecision(2) << selected_residual / scale
                          << " of the force scale on the sides selected): held there"
                          << std::defaultfloat << std::endl;
                    if (rounds == parameters.branch_rounds)
                      {
                        result.branches_cycled = true;
                        return result;
                      }
                    ++rounds;
                    round_start = it;
                    continue;
                  }
              }
          result.converged  = true;
          result.iterations = it;
          tangent_current   = true;
          largest_scale     = std::max(largest_scale, system.force_scale());
          return result;
        }
      // |R| against its tolerance (converged at <= 1). An iteration that has stalled
      // gives up before its budget: over its last four iterations it reduced that ratio
      // by less than 10 % an iteration, and at that rate it would still be above the
      // tolerance at max_iterations. (The SCB band's secant retries: 48 iterations
      // each, the ratio falling 1-5 % per three of them, none converged; a quadratic
      // convergence after a slow start is faster than 10 % an iteration.)
      constexpr unsigned int window  = 4;
      const unsigned int     last    = round_start + max_iterations;
      bool                   stalled = false;
      if (it >= round_start + 2 * window && it < last && over_tolerance[it] > 1.)
        {
          const double rate =
              std::pow(over_tolerance[it] / over_tolerance[it - window], 1. / window);
          stalled = rate > 0.9 && over_tolerance[it] * std::pow(rate, last - it) > 1.;
        }
      if (it == last || stalled)
        {
          // Points still switch in at least two of the last four iterations.
          result.branches_cycled =
              std::count(switched.end() - std::min<std::size_t>(4, switched.size()),
                         switched.end(),
                         true) >= 2;
          return result;
        }

      // K dx = -R and K dx_i = -dR/dlambda_i for every unknown load factor, then their
      // increments from the linearised constraints g_i + a_i . dx + sum_j b_ij dlambda_j = 0.
      rhs = system.residual();
      rhs *= -1.;
      {
        dealii::TimerOutput::Scope scope(timers, "linear solve");
        bool                       solved = system.solve(rhs, dx);
        for (unsigned int i = 0; solved && i < n_b; ++i)
          {
            rhs = system.load_derivative(borders[i]->bordered_load());
            rhs *= -1.;
            solved = system.solve(rhs, dx_load[i]);
          }
        if (!solved)
          {
            result.linear_failure = system.linear_failure();
            return result;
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
              borders[i]->linearize(system, a, b);
              right[i] = -(g[i] + a * dx);
              for (unsigned int j = 0; j < n_b; ++j)
                M(i, j) = a * dx_load[j] + b[borders[j]->bordered_load()];
            }
          if (n_b == 1)
            {
              if (!(std::abs(M(0, 0)) > 0.))
                return result;
              solution[0] = right[0] / M(0, 0);
            }
          else
            {
              if (!(std::abs(M.determinant()) > 0.))
                return result;
              M.gauss_jordan();
              M.vmult(solution, right);
            }
          for (unsigned int i = 0; i < n_b; ++i)
            {
              d_lambda[i] = solution[i];
              dx.add(d_lambda[i], dx_load[i]);
            }
        }

      // Backtracking on the merit of residual and constraints. The trial state is x
      // itself: the constraints read the state last evaluated. From rest (no force
      // yet, scale 0) the merit is undefined and the full step is taken.
      const double        start = merit(result.residual, scale);
      std::vector<double> start_loads(n_b);
      for (unsigned int i = 0; i < n_b; ++i)
        start_loads[i] = loads[borders[i]->bordered_load()];
      start_x      = x;
      double alpha = 1.;
      if (hold_from > 0 && it + 1 == hold_from)
        interface.set_branch_rule(CohesiveInterface<dim>::BranchRule::records);
      // A trial the search rejects needs no tangent: only the accepted one is factorised
      // (the residual does not depend on whether the tangent is built).
      for (unsigned int search = 0;; ++search)
        {
          x = start_x;
          x.add(alpha, dx);
          for (unsigned int i = 0; i < n_b; ++i)
            loads[borders[i]->bordered_load()] = start_loads[i] + alpha * d_lambda[i];
          const bool last = search == parameters.line_search_steps;
          {
            dealii::TimerOutput::Scope scope(timers, "assembly");
            system.evaluate(x, loads, !std::isfinite(start) || last);
          }
          constraint_values();
          if (!std::isfinite(start) || last)
            break;
          if (merit(system.residual().l2_norm(), scale) < start)
            {
              dealii::TimerOutput::Scope scope(timers, "assembly");
              system.evaluate(x, loads, true);
              break;
            }
          alpha *= 0.5;
        }
    }
}

template class BorderedNewton<2, dealii::Vector<double>>;
template class BorderedNewton<3, dealii::Vector<double>>;
template class BorderedNewton<2, dealii::TrilinosWrappers::MPI::Vector>;
template class BorderedNewton<3, dealii::TrilinosWrappers::MPI::Vector>;
} // namespace ljcz
