/**
 * No NaN or Inf, anywhere: openings and slips from -1e3 to 1e3 times the cut-offs
 * (log-spaced magnitudes of both signs, plus 0, plus a few denormal-range values), in all
 * combinations, without and with friction, from fresh, softened, friction-loaded and broken
 * histories, and along committed sweeps; 2D and 3D (slip on an axis and oblique); both laws.
 * Every traction, tangent entry, energy, damage and trial-history entry must be finite.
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
unsigned int evaluations = 0, non_finite = 0;

std::vector<double>
magnitudes(const double scale)
{
  std::vector<double> values = {0., 5e-324, 1e-300, 1e-200};
  for (int k = -24; k <= 6; ++k) // 1e-12 .. 1e3 times the scale, half decades
    {
      const double v = scale * std::pow(10., 0.5 * k);
      values.push_back(v);
    }
  const unsigned int n = values.size();
  for (unsigned int i = 1; i < n; ++i)
    values.push_back(-values[i]);
  return values;
}

template <int dim>
bool
finite(const Response<dim> &r, const History<dim> &h)
{
  bool ok = std::isfinite(r.stored_energy) && std::isfinite(r.damage) &&
            std::isfinite(h.max_opening) && std::isfinite(h.max_slip) &&
            std::isfinite(h.dissipation_cohesive) && std::isfinite(h.dissipation_friction);
  for (unsigned int i = 0; i < dim; ++i)
    {
      ok = ok && std::isfinite(r.traction[i]) && std::isfinite(h.friction_slip[i]);
      for (unsigned int j = 0; j < dim; ++j)
        ok = ok && std::isfinite(r.tangent[i][j]);
    }
  return ok;
}

template <int dim>
void
check_one(const std::string      &what,
          const CohesiveLaw<dim> &law,
          const Tensor<1, dim>   &jump,
          const History<dim>     &old,
          History<dim>           &trial)
{
  Response<dim> response;
  law.evaluate(jump, old, trial, response);
  ++evaluations;
  if (!finite(response, trial))
    {
      ++non_finite;
      CHECK_MSG(
          false,
          what + test::format(
                     ": non-finite output at jump (%g, %g, %g)", jump[0], jump[1], jump[dim - 1]));
    }
}

template <int dim>
void
check_law(const std::string &name, const CohesiveLaw<dim> &law, const double cutoff_slip)
{
  const std::vector<double> openings = magnitudes(law.cutoff_opening());
  const std::vector<double> slips    = magnitudes(cutoff_slip);

  std::vector<std::pair<std::string, History<dim>>> histories;
  histories.emplace_back("fresh", History<dim>());
  History<dim> softened;
  softened.max_opening = 0.5 * law.cutoff_opening();
  softened.max_slip    = 0.5 * cutoff_slip;
  histories.emplace_back("softened", softened);
  History<dim> sliding     = softened;
  sliding.friction_slip[1] = 0.1 * cutoff_slip;
  histories.emplace_back("friction-loaded", sliding);
  History<dim> broken;
  broken.broken      = true;
  broken.max_opening = law.cutoff_opening();
  histories.emplace_back("broken", broken);
  History<dim> broken_sliding           = broken;
  broken_sliding.friction_slip[dim - 1] = -0.3 * cutoff_slip;
  histories.emplace_back("broken, friction-loaded", broken_sliding);

  const std::vector<double> angles =
      dim == 2 ? std::vector<double>{0.} : std::vector<double>{0., 0.6};
  for (const auto &[history_name, old] : histories)
    for (const double angle : angles)
      for (const double dn : openings)
        {
          History<dim> walk = old; // committed sweep along the slips at this opening
          for (const double s : slips)
            {
              History<dim> trial;
              const auto   jump = test::make_jump<dim>(dn, s, angle);
              check_one<dim>(name + ", " + history_name, law, jump, old, trial);
              check_one<dim>(
                  name + ", " + history_name + ", committed sweep", law, jump, walk, trial);
              walk = trial;
            }
        }
}

template <int dim>
std::unique_ptr<CohesiveLaw<dim>>
bilinear(const double friction_angle)
{
  dealii::ParameterHandler prm;
  CohesiveLaws::declare_parameters(prm);
  prm.parse_input_from_string("subsection Cohesive law\n"
                              "  set Model = bilinear\n"
                              "  subsection Bilinear\n"
                              "    set Friction angle = " +
                              std::to_string(friction_angle) +
                              "\n"
                              "  end\n"
                              "end\n");
  return create_cohesive_law<dim>(prm);
}

template <int dim>
void
run_dimension()
{
  for (const double angle : {0., 30.})
    {
      const std::string suffix = std::to_string(dim) + "D, friction " + std::to_string(int(angle));
      LennardJones<dim> lj;
      lj.initialize(1e6, 100., 1000., angle, 30., 1., Calibration::exact);
      check_law<dim>("LJ " + suffix, lj, lj.curves().cutoff_slip);
      const auto bl = bilinear<dim>(angle);
      check_law<dim>("bilinear " + suffix, *bl, 2. * 1000. / 1e6);
    }
}

void
body()
{
  run_dimension<2>();
  run_dimension<3>();
  std::printf("%u evaluations, %u with a non-finite output\n", evaluations, non_finite);
  CHECK(non_finite == 0);
}
} // namespace

LJCZ_TEST_MAIN(body)
