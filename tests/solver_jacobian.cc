// The assembled tangent against central finite differences of the assembled
// residual, on a small mesh whose cohesive faces are in softening and mixed
// mode (openings between 1.2 and 0.8 x the peak and cut-off, random slips),
// and in compression past the cap with friction sticking and slipping.
// Each state is asserted at every point before the comparison (check_state).
// The reference is the finite-difference quotient of the code's own residual,
// so the test checks that the tangent is the residual's derivative on each
// branch. Compared on the cohesive part (tangent minus the constant bulk
// matrix), relative to its Frobenius norm: 1e-6. Step h = 1e-5 of the law's
// length l: truncation (h/l)^2 ~ 1e-10, round-off eps |f| / (h k) ~ 1e-9.
// Likewise the linearisation of the interface's dissipation (energy steps' constraint
// under 'Energy measure = dissipation') against central differences of the dissipation.

#include "dg_fixture.h"
#include "test_tools.h"

#include <ljcz/solver/sparse_system.h>

#include <random>

using namespace ljcz;

namespace
{
/**
 * The state each comparison claims, at every point of the evaluated state (the
 * trial histories start from a virgin one): intact, and opening in softening or
 * closed past the cap; with friction, every point `friction` ("sticks": no
 * frictional dissipation; "slides": some). A Jacobian compared in another state
 * than claimed would leave the claimed branch untested.
 */
void
check_state(const DGModel<2>                    &model,
            const CohesiveLaws::LennardJones<2> &law,
            const bool                           compression,
            const std::string                   &friction)
{
  const auto  &curves    = law.curves();
  const auto  &jumps     = model.interface().point_jumps();
  const auto  &histories = model.interface().trial_states();
  unsigned int wrong     = 0;
  for (unsigned int p = 0; p < jumps.size(); ++p)
    {
      const double dn         = jumps[p][0];
      bool         as_claimed = !histories[p].broken &&
                        (compression ? dn < curves.dn_cap
                                     : dn > curves.peak_opening && dn < curves.cutoff_opening);
      if (friction == "slides")
        as_claimed &= histories[p].dissipation_friction > 0.;
      else if (friction == "sticks")
        as_claimed &= histories[p].dissipation_friction == 0.;
      wrong += as_claimed ? 0 : 1;
    }
  std::printf("%zu points, %u not %s%s\n",
              jumps.size(),
              wrong,
              compression ? "closed past the cap" : "opening in softening",
              friction.empty() ? "" : (" and " + friction + " in friction").c_str());
  CHECK(jumps.size() > 0 && wrong == 0);
}

/// slide: coherent slip of the upper half, in units of the shear peak slip.
void
check_jacobian(const double friction_angle, const bool compression, const double slide)
{
  test::BlockOptions options;
  options.width                = 0.1;
  options.height               = 0.2;
  options.cells_x              = 2;
  options.cells_y              = 2;
  options.clamped              = true;
  const auto             law   = test::default_law(friction_angle);
  auto                   model = test::make_block(options, law);
  LinearSolverParameters klu;
  klu.direct_solver = "Amesos_Klu";
  SparseSystem<2> system(*model, klu);

  // A state with the upper half lifted by an opening in softening (or pushed
  // into compression), plus random displacements of every free dof.
  const auto                            &curves = law->law().curves();
  std::mt19937                           random(7);
  std::uniform_real_distribution<double> unit(-1., 1.);
  SparseSystem<2>::VectorType            x;
  system.initialize_vector(x);
  const auto                                  &dofs = model->dof_handler();
  const auto                                  &fe   = model->finite_element();
  std::vector<dealii::types::global_dof_index> cell_dofs(fe.n_dofs_per_cell());
  std::vector<bool>                            prescribed(dofs.n_dofs(), false);
  for (const auto &dof : model->constrained_dofs())
    prescribed[dof.index] = true;
  const double lift = compression ? 2. * curves.dn_cap
                                  : 0.5 * (1.2 * curves.peak_opening + 0.8 * curves.cutoff_opening);
  for (const auto &cell : dofs.active_cell_iterators())
    {
      cell->get_dof_indices(cell_dofs);
      for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
        if (!prescribed[cell_dofs[i]])
          {
            const unsigned int component = fe.system_to_component_index(i).first;
            const bool         upper     = cell->center()[1] > 0.1;
            double             value     = 0.15 * lift * unit(random);
            if (component == 1 && upper)
              value += lift;
            if (component == 0)
              value +=
                  0.3 * curves.peak_slip * unit(random) + (upper ? slide * curves.peak_slip : 0.);
            x[cell_dofs[i]] = value;
          }
    }
  x.compress(dealii::VectorOperation::insert);
  const std::vector<double> loads = {compression ? 2. * curves.dn_cap : lift};

  system.evaluate(x, loads, true);
  check_state(*model,
              law->law(),
              compression,
              friction_angle > 0. ? (slide > 0. ? "slides" : "sticks") : "");
  const auto &tangent = system.tangent_matrix();
  const auto &bulk    = model->bulk_matrix();

  const double                h = 1e-5 * curves.l;
  SparseSystem<2>::VectorType shifted, r_plus, column;
  system.initialize_vector(column);
  double error2 = 0., norm2 = 0.;
  for (unsigned int j = 0; j < dofs.n_dofs(); ++j)
    {
      if (prescribed[j])
        continue;
      shifted = x;
      shifted[j] += h;
      system.evaluate(shifted, loads, false);
      r_plus  = system.residual();
      shifted = x;
      shifted[j] -= h;
      system.evaluate(shifted, loads, false);
      column = r_plus;
      column -= system.residual();
      column /= 2. * h;
      for (unsigned int i = 0; i < dofs.n_dofs(); ++i)
        {
          if (prescribed[i])
            continue;
          const double analytic = tangent.el(i, j) - bulk.el(i, j);
          const double numeric  = column[i] - bulk.el(i, j);
          error2 += (analytic - numeric) * (analytic - numeric);
          norm2 += analytic * analytic;
        }
    }
  const double relative = std::sqrt(error2 / norm2);
  std::printf("friction %.0f deg, %s, slide %.0f: ||K_coh - FD||_F / ||K_coh||_F = %.3e\n",
              friction_angle,
              compression ? "compression" : "softening",
              slide,
              relative);
  CHECK_LE(relative, 1e-6);

  // The linearisation of the interface's dissipation (the constraint of energy steps
  // under 'Energy measure = dissipation') against central differences of the
  // dissipation itself, over the free dofs and the load factor. Its own forward
  // differences step 1e-6 of the peak opening or slip: truncation about that times the
  // jump's scale over the curve's (1e-6 x peak / (cut-off - peak)), round-off eps over
  // 1e-6; so 1e-5 of the gradient's norm.
  system.evaluate(x, loads, true);
  SparseSystem<2>::VectorType a;
  std::vector<double>         b;
  system.dissipation_functional(a, b);
  const MPI_Comm comm       = model->communicator();
  const auto     dissipated = [&](const SparseSystem<2>::VectorType &state,
                              const std::vector<double>         &at) {
    system.evaluate(state, at, false);
    return model->interface().dissipation_since_commit(comm);
  };
  double d_error2 = 0., d_norm2 = 0.;
  for (unsigned int j = 0; j < dofs.n_dofs(); ++j)
    {
      if (prescribed[j])
        continue;
      shifted = x;
      shifted[j] += h;
      const double plus = dissipated(shifted, loads);
      shifted           = x;
      shifted[j] -= h;
      const double numeric = (plus - dissipated(shifted, loads)) / (2. * h);
      d_error2 += (a[j] - numeric) * (a[j] - numeric);
      d_norm2 += a[j] * a[j];
    }
  std::vector<double> up = loads, down = loads;
  up[0] += h;
  down[0] -= h;
  const double by_load = (dissipated(x, up) - dissipated(x, down)) / (2. * h);
  d_error2 += (b[0] - by_load) * (b[0] - by_load);
  d_norm2 += b[0] * b[0];
  // Sticking points dissipate nothing, and neither does a perturbation of their jump.
  const double total = dissipated(x, loads);
  if (friction_angle > 0. && slide == 0.)
    {
      std::printf("  dissipation %.3e J/m, |a, b| = %.3e, |FD| = %.3e\n",
                  total,
                  std::sqrt(d_norm2),
                  std::sqrt(d_error2));
      CHECK(total == 0. && d_norm2 == 0. && d_error2 == 0.);
      return;
    }
  std::printf("  dissipation %.3e J/m: |a, b - FD| / |a, b| = %.3e\n",
              total,
              std::sqrt(d_error2 / d_norm2));
  CHECK(total > 0. && d_norm2 > 0.);
  CHECK_LE(std::sqrt(d_error2 / d_norm2), 1e-5);
}
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  try
    {
      check_jacobian(0., false, 0.);
      // The points close to |T_n| = 1.2e8 to 2.5e8 Pa, so the stick limit
      // mu |T_n| / k_t (k_t = k0) is 7 to 9 peak slips at 30 degrees, beyond
      // the cut-off (7.35 peak slips), and 1.4 to 2.8 at 10 degrees. Small
      // slips at 30 degrees: every point sticks; 4 +- 0.6 peak slips at 10
      // degrees: every point slides, intact.
      check_jacobian(30., true, 0.);
      check_jacobian(10., true, 4.);
    }
  catch (const std::exception &e)
    {
      std::printf("exception: %s\n", e.what());
      return 1;
    }
  return test::finish();
}
