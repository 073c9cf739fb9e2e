/**
 * `Shear strength in tension = mohr-coulomb` against `independent`, for the Lennard-Jones
 * (exact calibration) and bilinear laws, created through the prm route, in 2D:
 *  1. identities: with zero slip the two options give the same traction, normal row of the
 *     tangent, energy, dissipation and breakage, step by step (1e-12 of the scales; they run
 *     the same arithmetic; the shear stiffness at zero slip is the scaled one, g k0, by
 *     design); with slip at zero or compressive opening also the same tangent (at zero opening
 *     but for its opening column: dn = 0 is a kink, where the law gives the slope of the
 *     opening side, which the Mohr-Coulomb option lowers); pure
 *     Mode II at zero opening dissipates the input G_II (1e-6: the LJ factor 0.4753088 that
 *     turns the input shear strength into G_II here has 7 digits);
 *  2. the peak shear traction of a point held at a normal traction T_n in (0, sigma_t] is the
 *     inputs' Mohr-Coulomb line tau_max - tan(phi) T_n, for phi = 25, 39 and 45 degrees (T_n
 *     set by bisection on the law's normal traction; the peak by golden section, 1e-9);
 *  3. energy: a loop that opens, slips, moves the opening within its history and returns
 *     gives back what it took (path work by the trapezoidal rule, 2e-4 of the work taken in:
 *     its error with 4000 steps per leg); every path, from the virgin state to breakage along
 *     a straight line in the (opening, slip) plane at mode angles 0 to 90 degrees, does the
 *     work the law reports as dissipated: |W - D| within the first-order error of the law's
 *     incremental rule, which halves when the step is halved (measured at 2000 and 4000 steps);
 *  4. with the Mohr-Coulomb option the mixed-mode dissipation lies between the pure Mode-I
 *     and Mode-II values, and never exceeds the independent option's (which, with both curves
 *     softening in full, exceeds G_II in mixed mode: printed, not asserted).
 * The consistent tangent of the Mohr-Coulomb option against finite differences (pre-peak,
 * softening, unloading, compression, broken, friction; 2D and 3D) is law_conformance's: its
 * 'friction 30' variant runs with the default `Shear strength in tension = mohr-coulomb`.
 */

#include <ljcz/laws/cohesive_law.h>

#include <deal.II/base/parameter_handler.h>

#include "numerics.h"
#include "test_tools.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace ljcz;
using namespace ljcz::CohesiveLaws;
using dealii::Tensor;

namespace
{
constexpr int dim = 2;

struct Setup
{
  std::string model, subsection, entries;
  double      sigma_t, tau_max, G_I, G_II;
};

// The direct shear rock (tau_max 2.95 MPa: the LJ law derives G_II from it) and the
// bilinear law with comparable inputs.
const std::vector<Setup> setups = {{"lennard-jones",
                                    "Lennard-Jones",
                                    "    set Tensile strength = 2.6e6\n"
                                    "    set Mode I fracture energy = 50\n"
                                    "    set Shear strength = 2.95e6\n",
                                    2.6e6,
                                    2.95e6,
                                    50.,
                                    2.95e6 * 50. / (0.4753088 * 2.6e6)},
                                   {"bilinear",
                                    "Bilinear",
                                    "    set Tensile strength = 2.6e6\n"
                                    "    set Mode I fracture energy = 50\n"
                                    "    set Shear strength = 2.95e6\n"
                                    "    set Mode II fracture energy = 120\n"
                                    "    set Initial stiffness = 2e12\n",
                                    2.6e6,
                                    2.95e6,
                                    50.,
                                    120.}};

std::unique_ptr<CohesiveLaw<dim>>
create(const Setup &setup, const std::string &option, const double friction_angle)
{
  dealii::ParameterHandler prm;
  CohesiveLaws::declare_parameters(prm);
  prm.parse_input_from_string("subsection Cohesive law\n  set Model = " + setup.model +
                              "\n  subsection " + setup.subsection + "\n" + setup.entries +
                              "    set Friction angle = " + std::to_string(friction_angle) +
                              "\n    set Shear strength in tension = " + option + "\n  end\nend\n");
  return create_cohesive_law<dim>(prm);
}

Tensor<1, dim>
jump(const double dn, const double s)
{
  Tensor<1, dim> j;
  j[0] = dn;
  j[1] = s;
  return j;
}

/// A path of jumps, each committed in turn; the responses and states along it.
struct Walk
{
  std::vector<Tensor<1, dim>>  jumps;
  std::vector<Response<dim>>   responses;
  std::vector<PointState<dim>> states;

  double
  work() const
  {
    double w = 0.;
    for (unsigned int k = 1; k < jumps.size(); ++k)
      w += 0.5 * (responses[k - 1].traction + responses[k].traction) * (jumps[k] - jumps[k - 1]);
    return w;
  }
};

Walk
walk(const CohesiveLaw<dim>            &law,
     const std::vector<Tensor<1, dim>> &path,
     const PointState<dim>             &start = PointState<dim>())
{
  Walk            w;
  PointState<dim> state = start;
  for (const Tensor<1, dim> &j : path)
    {
      PointState<dim> trial;
      Response<dim>   r;
      law.evaluate(j, state, trial, r);
      state = trial;
      w.jumps.push_back(j);
      w.responses.push_back(r);
      w.states.push_back(state);
    }
  return w;
}

/// `n` steps along the straight line from a to b (b included, a not).
void
append_line(std::vector<Tensor<1, dim>> &path,
            const Tensor<1, dim>        &a,
            const Tensor<1, dim>        &b,
            const unsigned int           n)
{
  for (unsigned int k = 1; k <= n; ++k)
    path.push_back(a + (double(k) / n) * (b - a));
}

void
check_identities(const Setup &setup)
{
  const auto  independent = create(setup, "independent", 39.);
  const auto  coupled     = create(setup, "mohr-coulomb", 39.);
  const auto &F           = independent->figures();

  const auto compare = [&](const std::string                 &name,
                           const std::vector<Tensor<1, dim>> &path,
                           const bool                         slip_rows) {
    const Walk   a = walk(*independent, path), b = walk(*coupled, path);
    const double t_scale = std::max(setup.sigma_t, setup.tau_max),
                 k_scale = F.initial_normal_stiffness, e_scale = std::max(setup.G_I, setup.G_II);
    double worst         = 0.;
    bool   same_breakage = true;
    for (unsigned int k = 0; k < path.size(); ++k)
      {
        const Response<dim> &ra = a.responses[k], &rb = b.responses[k];
        worst = std::max(
            {worst,
             (ra.traction - rb.traction).norm() / t_scale,
             (ra.tangent[0] - rb.tangent[0]).norm() / k_scale,
             slip_rows ? std::abs(ra.tangent[1][1] - rb.tangent[1][1]) / k_scale : 0.,
             slip_rows && path[k][0] < 0. ? std::abs(ra.tangent[1][0] - rb.tangent[1][0]) / k_scale
                                          : 0.,
             std::abs(ra.stored_energy - rb.stored_energy) / e_scale,
             std::abs(a.states[k].dissipation_cohesive - b.states[k].dissipation_cohesive) /
                 e_scale});
        same_breakage = same_breakage && a.states[k].broken == b.states[k].broken;
      }
    std::printf("  %s, %s: largest difference %.3e\n", setup.model.c_str(), name.c_str(), worst);
    CHECK_MSG(worst <= 1e-12, setup.model + ", " + name);
    CHECK_MSG(same_breakage, setup.model + ", " + name + ": breakage");
    return b;
  };

  std::vector<Tensor<1, dim>> mode_I;
  append_line(mode_I, jump(0., 0.), jump(1.5 * F.cutoff_opening, 0.), 600);
  append_line(mode_I, jump(1.5 * F.cutoff_opening, 0.), jump(-F.peak_opening, 0.), 100);
  std::vector<Tensor<1, dim>> opened_and_closed;
  append_line(opened_and_closed, jump(0., 0.), jump(0.5 * F.peak_opening, 0.), 50);
  append_line(opened_and_closed, jump(0.5 * F.peak_opening, 0.), jump(3. * F.peak_opening, 0.), 50);
  append_line(opened_and_closed, jump(3. * F.peak_opening, 0.), jump(0., 0.), 50);
  compare("pure Mode I (zero slip), to breakage and back into contact", mode_I, false);
  compare("opened past the peak and closed, zero slip", opened_and_closed, false);

  for (const double dn : {0., -0.5 * F.peak_opening})
    {
      std::vector<Tensor<1, dim>> mode_II;
      append_line(mode_II, jump(0., 0.), jump(dn, 0.), 10);
      append_line(mode_II, jump(dn, 0.), jump(dn, 0.5 * F.cutoff_slip), 300);
      append_line(mode_II, jump(dn, 0.5 * F.cutoff_slip), jump(dn, 0.2 * F.cutoff_slip), 50);
      append_line(mode_II, jump(dn, 0.2 * F.cutoff_slip), jump(dn, 1.5 * F.cutoff_slip), 600);
      const Walk w = compare(dn == 0. ? "pure Mode II at zero opening, with unloading"
                                      : "Mode II in compression, with unloading",
                             mode_II,
                             true);
      if (dn == 0.)
        {
          CHECK(w.states.back().broken);
          // The law's account of the breakage and the input.
          CHECK_REL(w.states.back().dissipation_cohesive, setup.G_II, 1e-6);
        }
    }
}

void
check_peaks(const Setup &setup)
{
  for (const double phi : {25., 39., 45.})
    {
      const auto   law = create(setup, "mohr-coulomb", phi);
      const auto  &F   = law->figures();
      const double mu  = std::tan(phi * M_PI / 180.);
      for (const double fraction : {0.25, 0.5, 0.75, 1.})
        {
          const double T_n = fraction * setup.sigma_t;
          // The opening on the rising branch where the virgin normal traction is T_n.
          const double dn =
              fraction == 1.
                  ? F.peak_opening
                  : test::bisect(
                        [&](const double d) {
                          return test::evaluate_fresh<dim>(*law, jump(d, 0.)).traction[0] - T_n;
                        },
                        0.,
                        F.peak_opening);
          const PointState<dim> opened = walk(*law, {jump(dn, 0.)}).states.back();
          const auto            shear  = [&](const double s) {
            return walk(*law, {jump(dn, s)}, opened).responses.back().traction[1];
          };
          const double peak = test::sampled_max(shear, 0., F.cutoff_slip, 2000);
          const double line = setup.tau_max - mu * T_n;
          std::printf("  %s, phi %2.0f: T_n %.3g MPa, peak shear %.6g MPa, line %.6g MPa\n",
                      setup.model.c_str(),
                      phi,
                      T_n / 1e6,
                      peak / 1e6,
                      line / 1e6);
          // The bisected T_n is exact to round-off; golden section resolves the peak to ~eps.
          CHECK_REL(peak, line, 1e-9);
          // The normal traction is the bond's own: slip does not change it.
          CHECK_REL(
              walk(*law, {jump(dn, F.peak_slip)}, opened).responses.back().traction[0], T_n, 1e-9);
        }
    }
}

/// The largest dissipation of the mode-angle sweep, per option, for the comparison in 4.
struct Sweep
{
  std::vector<double> dissipation;
};

Sweep
check_energy(const Setup &setup, const std::string &option)
{
  const auto  law = create(setup, option, 39.);
  const auto &F   = law->figures();

  // A loop within the history: open to a, slip to the peak slip's half, move the opening
  // between 0.2 a and a (kappa_n stays a), return; the work of the loop is zero.
  {
    const double                a = 0.8 * F.peak_opening, b = 0.5 * F.peak_slip;
    std::vector<Tensor<1, dim>> loop = {jump(0., 0.)};
    append_line(loop, jump(0., 0.), jump(a, 0.), 4000);
    append_line(loop, jump(a, 0.), jump(a, b), 4000);
    append_line(loop, jump(a, b), jump(0.2 * a, b), 4000);
    append_line(loop, jump(0.2 * a, b), jump(a, b), 4000);
    append_line(loop, jump(a, b), jump(a, 0.), 4000);
    append_line(loop, jump(a, 0.), jump(0., 0.), 4000);
    const Walk w        = walk(*law, loop);
    double     taken_in = 0.;
    for (unsigned int k = 1; k < loop.size(); ++k)
      taken_in += std::abs(0.5 * (w.responses[k - 1].traction + w.responses[k].traction) *
                           (loop[k] - loop[k - 1]));
    std::printf("  %s, %s: loop work %.3e of %.3e J/m^2 moved, dissipation %.3e\n",
                setup.model.c_str(),
                option.c_str(),
                w.work(),
                taken_in,
                w.states.back().dissipation_cohesive);
    CHECK_LE(std::abs(w.work()), 2e-4 * taken_in);
    CHECK_ABS(w.states.back().dissipation_cohesive, 0., 0.);
  }

  Sweep sweep;
  for (double angle = 0.; angle <= 90.; angle += 10.)
    {
      const double c = std::cos(angle * M_PI / 180.), s = std::sin(angle * M_PI / 180.);
      // Far enough along the line to break in any mix (the cut-off ellipse).
      const Tensor<1, dim> end      = 1.2 * jump(c * F.cutoff_opening, s * F.cutoff_slip);
      double               error[2] = {0., 0.}, dissipation = 0., work = 0.;
      for (const unsigned int n : {2000u, 4000u})
        {
          std::vector<Tensor<1, dim>> path = {jump(0., 0.)};
          append_line(path, jump(0., 0.), end, n);
          const Walk w = walk(*law, path);
          CHECK(w.states.back().broken);
          work        = w.work();
          dissipation = w.states.back().dissipation_cohesive;
          error[n == 4000u] =
              std::abs(work - dissipation - w.responses.back().stored_energy) / dissipation;
        }
      std::printf("  %s, %s, mode angle %2.0f: work %.6g, dissipation %.6g J/m^2, "
                  "relative difference %.2e (2000 steps) %.2e (4000 steps)\n",
                  setup.model.c_str(),
                  option.c_str(),
                  angle,
                  work,
                  dissipation,
                  error[0],
                  error[1]);
      // First order: halving the step halves the difference (0.6 leaves room for the
      // second-order terms), down to the round-off floor of the summed work.
      CHECK_LE(error[1], std::max(0.6 * error[0], 1e-9));
      CHECK_LE(error[1], 2e-3);
      sweep.dissipation.push_back(dissipation);
    }
  const double D_I = sweep.dissipation.front(), D_II = sweep.dissipation.back();
  if (option == "mohr-coulomb")
    for (const double d : sweep.dissipation)
      CHECK_MSG(std::min(D_I, D_II) * (1. - 1e-9) <= d && d <= std::max(D_I, D_II) * (1. + 1e-9),
                setup.model + ": mixed-mode dissipation between the pure modes");
  return sweep;
}

void
body()
{
  for (const Setup &setup : setups)
    {
      check_identities(setup);
      check_peaks(setup);
      const Sweep independent = check_energy(setup, "independent");
      const Sweep coupled     = check_energy(setup, "mohr-coulomb");
      for (unsigned int k = 0; k < coupled.dissipation.size(); ++k)
        CHECK_LE(coupled.dissipation[k], independent.dissipation[k] * (1. + 1e-9));
    }
}
} // namespace

LJCZ_TEST_MAIN(body)
