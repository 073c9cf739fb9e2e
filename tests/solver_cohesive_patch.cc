// Cohesive patch under uniform opening: a bar with one cohesive interface,
// nu = 0 and rollers, so stress and opening are uniform. Along the whole
// path to separation, every converged step must satisfy the bar equations
// exactly: traction = force / area = T(delta) of the law driven alone
// (material point; the reference for the solver, the law itself being
// checked against the specification by the law tests), with delta =
// elongation - force L / (E A); at the end G_I x area dissipated. Both
// linear solver strategies, which must also agree with each other.
// Tolerance: the Newton tolerance 1e-8 of the force scale (plus the law
// evaluated at an opening known to the same relative accuracy), so 1e-7 of
// sigma_t.

#include "dg_fixture.h"
#include "test_tools.h"

#include <ljcz/solver/condensed_system.h>
#include <ljcz/solver/quasi_static_solver.h>
#include <ljcz/solver/sparse_system.h>

#include <deal.II/base/timer.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace ljcz;

namespace
{
struct Row
{
  double displacement, force, crack_ratio, dissipation;
};

std::vector<Row>
read_history(const std::string &file)
{
  std::ifstream    in(file);
  std::string      line;
  std::vector<Row> rows;
  std::getline(in, line);
  while (std::getline(in, line))
    {
      std::vector<double> v;
      std::stringstream   s(line);
      std::string         cell;
      while (std::getline(s, cell, ','))
        v.push_back(std::stod(cell));
      if (!CHECK_MSG(v.size() >= 10, file + ": a row of " + std::to_string(v.size()) + " columns"))
        throw std::runtime_error("cannot read " + file);
      rows.push_back({v[3], v[4], v[5], v[9]});
    }
  return rows;
}

template <class System>
std::vector<Row>
run(const std::string &name)
{
  test::BlockOptions options;
  options.width    = 0.1;
  options.height   = 0.2;
  options.cells_x  = 3;
  options.cells_y  = 4;
  const auto law   = test::default_law();
  auto       model = test::make_block(options, law);
  System     system(*model);

  const std::string directory = "solver_cohesive_patch_" + name;
  std::filesystem::create_directories(directory);
  NewtonParameters        newton;
  PathFollowingParameters stepping;
  stepping.initial_increment = 2e-6;
  stepping.maximum_increment = 2e-5;
  dealii::Timer                                     clock;
  QuasiStaticSolver<2, typename System::VectorType> solver(
      system, newton, stepping, directory, OutputSchedule(0), FieldEncoding(), clock);
  LoadStage tension;
  tension.name   = "tension";
  tension.target = 2e-3;
  CHECK(solver.run_stage(tension));

  // Uniform opening: every point opens by the same amount.
  const auto &jumps = model->interface().point_jumps();
  double      low = jumps[0][0], high = jumps[0][0];
  for (const auto &j : jumps)
    {
      low  = std::min(low, j[0]);
      high = std::max(high, j[0]);
    }
  CHECK_LE(high - low, 1e-8 * high);
  return read_history(directory + "/history.csv");
}
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  try
    {
      const std::vector<Row> sparse    = run<SparseSystem<2>>("sparse");
      const std::vector<Row> condensed = run<CondensedSystem<2>>("condensed");
      // The step-by-step comparison below needs the same steps.
      if (!CHECK_MSG(!sparse.empty() && sparse.size() == condensed.size(),
                     std::to_string(sparse.size()) + " sparse and " +
                         std::to_string(condensed.size()) + " condensed rows"))
        return test::finish();

      const auto   law  = test::default_law();
      const double area = 0.1, length = 0.2, E = 10e9, sigma_t = 1e6;
      double       worst = 0., worst_between = 0.;
      for (unsigned int i = 1; i < sparse.size(); ++i)
        {
          const Row                  &row   = sparse[i];
          const double                delta = row.displacement - row.force * length / (E * area);
          CohesiveLaws::PointState<2> fresh, trial;
          CohesiveLaws::Response<2>   response;
          dealii::Tensor<1, 2>        jump;
          jump[0] = delta;
          law->evaluate(jump, fresh, trial, response);
          const double expected = trial.broken ? 0. : response.traction[0];
          if (row.crack_ratio == 0.)
            worst = std::max(worst, std::abs(row.force / area - expected));
          worst_between = std::max(worst_between, std::abs(row.force - condensed[i].force));
        }
      std::printf(
          "%zu steps: max |F/A - T(delta)| = %.3e Pa; max |F_sparse - F_condensed| = %.3e N\n",
          sparse.size() - 1,
          worst,
          worst_between);
      CHECK_LE(worst, 1e-7 * sigma_t);
      CHECK_LE(worst_between, 1e-7 * sigma_t * area);
      CHECK_REL(sparse.back().crack_ratio, 1., 0.);
      CHECK_REL(sparse.back().dissipation, 100. * area, 1e-9);
    }
  catch (const std::exception &e)
    {
      std::printf("exception: %s\n", e.what());
      return 1;
    }
  return test::finish();
}
