/**
 * Energy bookkeeping along load-unload-reload paths (lj-cohesive-law.md sections 6, 8, 9):
 *  - Mode I: 0 -> 3 x peak opening -> 0 -> failure dissipates G_I (reported dissipation, and
 *    independently the path work minus the final stored energy); Mode II likewise G_II;
 *    Lennard-Jones 2D and 3D (oblique slip), bilinear;
 *  - a closed loop before the peak dissipates nothing;
 *  - the reported dissipation is monotone and never negative along every path, and a closed
 *    cycle never returns more work than it took (second law);
 *  - friction: a broken point under constant compression slid back and forth dissipates
 *    mu |T_n| x the plastic slip, and its cohesive dissipation does not change.
 *
 * Path work: each monotone segment is integrated by adaptive Gauss-Kronrod with the history
 * committed at its start (exact along a monotone segment); the history is committed at the
 * segment's end. Monotonicity is checked on a separate walk committing every substep.
 */

#include <ljcz/laws/lennard_jones.h>

#include <deal.II/base/parameter_handler.h>

#include "numerics.h"
#include "test_tools.h"

#include <cstdio>
#include <string>
#include <vector>

using namespace ljcz;
using namespace ljcz::CohesiveLaws;
using dealii::Tensor;

namespace
{
constexpr double angle = 0.6; // oblique slip direction in the 3D tangent plane

template <int dim> struct PathResult
{
  double       work   = 0.;           ///< path work by quadrature, segment-committed histories
  double       stored = 0.;           ///< stored energy at the end
  History<dim> history;               ///< committed at the end (segment route)
  double       walk_dissipation = 0.; ///< final dissipation of the substep walk
  double       largest_decrease = 0.; ///< largest drop of dissipation_cohesive between substeps
  double       smallest         = 0.; ///< smallest dissipation_cohesive met on the walk
  double       smallest_at      = 0.; ///< walk parameter (segment + fraction) where it was met
};

template <int dim>
PathResult<dim>
run_path(const CohesiveLaw<dim>            &law,
         const std::vector<Tensor<1, dim>> &corners,
         const double                       energy_scale,
         const History<dim>                &start = History<dim>())
{
  PathResult<dim> result;
  History<dim>    committed = start, trial;
  Response<dim>   response;
  for (unsigned int k = 0; k + 1 < corners.size(); ++k)
    {
      const Tensor<1, dim> a = corners[k], step = corners[k + 1] - corners[k];
      // Quadrature converged to 1e-13 of the energy scale per segment (kinks, jumps bisected).
      result.work += test::integrate(
                         [&](const double t) {
                           law.evaluate(a + t * step, committed, trial, response);
                           return response.traction * step;
                         },
                         0.,
                         1.,
                         1e-13 * energy_scale)
                         .value;
      law.evaluate(corners[k + 1], committed, trial, response);
      committed = trial;
    }
  law.evaluate(corners.back(), committed, trial, response);
  result.stored  = response.stored_energy;
  result.history = committed;

  // The substep walk: commit after every evaluation, as the material-point driver does.
  const unsigned int substeps = 2000;
  History<dim>       walk     = start;
  double             previous = walk.dissipation_cohesive;
  result.smallest             = previous;
  for (unsigned int k = 0; k + 1 < corners.size(); ++k)
    for (unsigned int i = 1; i <= substeps; ++i)
      {
        const double t = double(i) / substeps;
        law.evaluate(corners[k] + t * (corners[k + 1] - corners[k]), walk, trial, response);
        walk = trial;
        result.largest_decrease =
            std::max(result.largest_decrease, previous - walk.dissipation_cohesive);
        if (walk.dissipation_cohesive < result.smallest)
          {
            result.smallest    = walk.dissipation_cohesive;
            result.smallest_at = k + t;
          }
        previous = walk.dissipation_cohesive;
      }
  result.walk_dissipation = walk.dissipation_cohesive;
  return result;
}

template <int dim>
void
check_monotone(const std::string &what, const PathResult<dim> &r, const double energy)
{
  // Dissipation may only grow: any decrease, and any negative value, is a failure
  // (exactly 0 allowed; round-off of the reported value is ~1e-16 energy).
  const bool never_decreases = CHECK_LE(r.largest_decrease, 1e-14 * energy);
  const bool never_negative  = CHECK_LE(-r.smallest, 1e-14 * energy);
  if (!never_decreases || !never_negative)
    std::printf("    %s: dissipation decreased by %.6g (%.4g %% of the fracture energy); "
                "smallest value %.6g (%.4g %%) at walk parameter %.4f\n",
                what.c_str(),
                r.largest_decrease,
                100. * r.largest_decrease / energy,
                r.smallest,
                100. * r.smallest / energy,
                r.smallest_at);
}

/// 0 -> 3 x peak -> 0 -> 1.5 x cut-off along `direction`: everything must add up to `energy`.
template <int dim>
void
check_unload_reload(const std::string      &what,
                    const CohesiveLaw<dim> &law,
                    const Tensor<1, dim>   &direction,
                    const double            peak,
                    const double            cutoff,
                    const double            energy)
{
  const PathResult<dim> r = run_path<dim>(
      law,
      {0. * direction, 3. * peak * direction, 0. * direction, 1.5 * cutoff * direction},
      energy);
  std::printf("%-30s %dD: dissipation/G - 1 = %9.2e, (work - stored)/G - 1 = %9.2e, broken = %d\n",
              what.c_str(),
              dim,
              r.history.dissipation_cohesive / energy - 1.,
              (r.work - r.stored) / energy - 1.,
              int(r.history.broken));
  CHECK(r.history.broken);
  CHECK_REL(
      r.history.dissipation_cohesive, energy, 1e-6); // required agreement; round-off is ~1e-15
  CHECK_REL(r.work - r.stored, energy, 1e-6);        // quadrature error <= 4e-13 G
  CHECK_REL(r.walk_dissipation, r.history.dissipation_cohesive, 1e-12); // same end state either way
  check_monotone(what, r, energy);
}

/// A closed loop below the peak: reversible, nothing dissipated.
template <int dim>
void
check_closed_loop(const std::string      &what,
                  const CohesiveLaw<dim> &law,
                  const Tensor<1, dim>   &direction,
                  const double            peak,
                  const double            energy)
{
  const PathResult<dim> r = run_path<dim>(law,
                                          {0. * direction,
                                           0.8 * peak * direction,
                                           0. * direction,
                                           0.5 * peak * direction,
                                           0. * direction},
                                          energy);
  std::printf("%-30s %dD: work %.3e J/m^2, dissipation %g, stored at the end %.3e J/m^2\n",
              what.c_str(),
              dim,
              r.work,
              r.history.dissipation_cohesive,
              r.stored);
  CHECK(r.history.dissipation_cohesive == 0.);
  CHECK(r.walk_dissipation == 0.);
  CHECK_LE(std::abs(r.work),
           1e-9 * energy); // forward and back integrals cancel to the quadrature tolerance
  CHECK_LE(std::abs(r.stored), 1e-12 * energy); // back at rest: stored energy ~0 (round-off)
}

/**
 * Second law for one cycle 0 -> factor x peak -> 0: the work put in can never be
 * negative (a negative value means the point returned more energy than it took), and
 * the reported dissipation must equal that work, and be >= 0.
 */
template <int dim>
void
check_cycle_past_peak(const std::string      &what,
                      const CohesiveLaw<dim> &law,
                      const Tensor<1, dim>   &direction,
                      const double            peak,
                      const double            energy)
{
  for (const double factor : {1.01, 1.03, 1.05, 1.2})
    {
      const PathResult<dim> r =
          run_path<dim>(law, {0. * direction, factor * peak * direction, 0. * direction}, energy);
      const double net = r.work - r.stored;
      std::printf("%-30s %dD: cycle to %.2f x peak: net work %.6g J/m^2 (%.4g %% of G), reported "
                  "dissipation %.6g\n",
                  what.c_str(),
                  dim,
                  factor,
                  net,
                  100. * net / energy,
                  r.history.dissipation_cohesive);
      CHECK(net >= -1e-12 * energy); // quadrature tolerance; a real gain is a violation
      CHECK(r.history.dissipation_cohesive >= 0.);
      CHECK_ABS(
          r.history.dissipation_cohesive, net, 1e-9 * energy); // bookkeeping = the work balance
    }
}

template <int dim>
void
run_lennard_jones()
{
  LennardJones<dim> law;
  law.initialize(1e6, 100., 1000., 0., 30., 1., Calibration::exact);
  const LennardJonesEnvelope &e    = law.curves();
  const Tensor<1, dim>        n    = test::make_jump<dim>(1., 0.);
  const Tensor<1, dim>        slip = test::make_jump<dim>(0., 1., angle);
  check_unload_reload<dim>("LJ Mode I", law, n, e.peak_opening, e.cutoff_opening, 100.);
  check_unload_reload<dim>("LJ Mode II", law, slip, e.peak_slip, e.cutoff_slip, 1000.);
  check_unload_reload<dim>(
      "LJ Mode II, negative slip", law, -slip, e.peak_slip, e.cutoff_slip, 1000.);
  check_closed_loop<dim>("LJ Mode I loop", law, n, e.peak_opening, 100.);
  check_closed_loop<dim>("LJ Mode II loop", law, slip, e.peak_slip, 1000.);
  check_cycle_past_peak<dim>("LJ Mode I", law, n, e.peak_opening, 100.);
  check_cycle_past_peak<dim>("LJ Mode II", law, slip, e.peak_slip, 1000.);
}

template <int dim>
void
run_bilinear()
{
  dealii::ParameterHandler prm;
  CohesiveLaws::declare_parameters(prm);
  prm.parse_input_from_string("subsection Cohesive law\n"
                              "  set Model = bilinear\n"
                              "  subsection Bilinear\n"
                              "    set Tensile strength = 1e6\n"
                              "    set Mode I fracture energy = 100\n"
                              "    set Shear strength = 2e6\n"
                              "    set Mode II fracture energy = 1000\n"
                              "    set Initial stiffness = 1e11\n"
                              "  end\n"
                              "end\n");
  const auto           law       = create_cohesive_law<dim>(prm);
  const Tensor<1, dim> n         = test::make_jump<dim>(1., 0.);
  const Tensor<1, dim> slip      = test::make_jump<dim>(0., 1., angle);
  const double         peak_slip = 2e6 / 1e11, cutoff_slip = 2. * 1000. / 2e6;
  check_unload_reload<dim>(
      "bilinear Mode I", *law, n, law->peak_opening(), law->cutoff_opening(), 100.);
  check_unload_reload<dim>("bilinear Mode II", *law, slip, peak_slip, cutoff_slip, 1000.);
  check_closed_loop<dim>("bilinear Mode I loop", *law, n, law->peak_opening(), 100.);
  check_closed_loop<dim>("bilinear Mode II loop", *law, slip, peak_slip, 1000.);
  check_cycle_past_peak<dim>("bilinear Mode I", *law, n, law->peak_opening(), 100.);
  check_cycle_past_peak<dim>("bilinear Mode II", *law, slip, peak_slip, 1000.);
}

/// Friction on a broken point under constant compression, slid back and forth.
template <int dim>
void
run_friction()
{
  LennardJones<dim> law;
  law.initialize(1e6, 100., 1000., 30., 30., 1., Calibration::exact);
  const LennardJonesEnvelope &e  = law.curves();
  const double                mu = std::tan(M_PI / 6.);
  CHECK_REL(law.friction_coefficient(), mu, 1e-15); // tan(30 deg), round-off only

  History<dim>  committed, trial;
  Response<dim> response;
  // Break the point in tension, then close it to dn = -0.05 l (on the LJ compression branch).
  const auto step_to = [&](const Tensor<1, dim> &jump) {
    law.evaluate(jump, committed, trial, response);
    committed = trial;
  };
  for (unsigned int i = 1; i <= 100; ++i)
    step_to(test::make_jump<dim>(0.015 * i * e.cutoff_opening, 0.));
  CHECK(committed.broken);
  const double cohesive = committed.dissipation_cohesive;
  CHECK_REL(cohesive, 100., 1e-6);
  const double dn = -0.05 * e.l;
  step_to(test::make_jump<dim>(dn, 0.));
  const double normal = std::abs(response.traction[0]);
  CHECK(response.traction[0] < 0.);
  const double bound   = mu * normal;
  const double elastic = bound / e.k0; // stick range of the slip (stick stiffness = k0)
  const double S       = 10. * elastic;

  const std::vector<double> corners = {0., S, -S, S, 0.};
  double                    plastic = 0., work = 0., previous = committed.dissipation_friction;
  const double              stored_start = response.stored_energy;
  bool                      monotone     = true;
  for (unsigned int k = 0; k + 1 < corners.size(); ++k)
    for (unsigned int i = 1; i <= 137; ++i)
      {
        const double s0 = corners[k] + (i - 1.) / 137. * (corners[k + 1] - corners[k]);
        const double s1 = corners[k] + double(i) / 137. * (corners[k + 1] - corners[k]);
        const auto a = test::make_jump<dim>(dn, s0, angle), b = test::make_jump<dim>(dn, s1, angle);
        const Tensor<1, dim> d = b - a;
        // Work of the substep with the history of its start (exact: monotone, constant bound).
        work += test::integrate(
                    [&](const double t) {
                      History<dim>  unused;
                      Response<dim> r;
                      law.evaluate(a + t * d, committed, unused, r);
                      return r.traction * d;
                    },
                    0.,
                    1.,
                    1e-15 * bound * elastic)
                    .value;
        const Tensor<1, dim> p_old = committed.friction_slip;
        step_to(b);
        plastic += (committed.friction_slip - p_old).norm();
        monotone = monotone && committed.dissipation_friction >= previous;
        previous = committed.dissipation_friction;
        CHECK_ABS(
            response.traction[0], -normal, 0.); // the normal traction does not depend on the slip
      }
  // Analytic plastic slip: legs S - e, 2S - 2e, 2S - 2e, S - 2e (stick range e on each reversal).
  const double expected_plastic = 6. * S - 7. * elastic;
  std::printf(
      "friction %dD: |T_n| = %.6g Pa, plastic slip %.9g m (analytic %.9g), dissipated %.9g J/m^2\n",
      dim,
      normal,
      plastic,
      expected_plastic,
      committed.dissipation_friction);
  CHECK_REL(plastic, expected_plastic, 1e-9); // return mapping is exact: round-off
  CHECK_REL(
      committed.dissipation_friction, bound * expected_plastic, 1e-9); // mu |T_n| x plastic slip
  CHECK_REL(work - (response.stored_energy - stored_start), committed.dissipation_friction, 1e-9);
  CHECK(monotone);
  CHECK(committed.dissipation_cohesive == cohesive); // friction never touches the cohesive account
}

void
body()
{
  run_lennard_jones<2>();
  run_lennard_jones<3>();
  run_bilinear<2>();
  run_bilinear<3>();
  run_friction<2>();
  run_friction<3>();
}
} // namespace

LJCZ_TEST_MAIN(body)
