/**
 * The cohesive-law registry: both 'lennard-jones' and 'bilinear' are registered, and
 * creating each by name from a ParameterHandler gives that law with the tensile strength
 * set in the prm text (a non-default value); an unregistered name is rejected.
 */

#include <ljcz/laws/bilinear.h>
#include <ljcz/laws/lennard_jones.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include "test_tools.h"

#include <algorithm>
#include <string>

using namespace ljcz;
using namespace ljcz::CohesiveLaws;

namespace
{
template <int dim>
std::unique_ptr<CohesiveLaw<dim>>
create(const std::string &text)
{
  dealii::ParameterHandler prm;
  CohesiveLaws::declare_parameters(prm);
  prm.parse_input_from_string(text);
  return create_cohesive_law<dim>(prm);
}

template <int dim>
void
run_dimension()
{
  // The default model is lennard-jones with sigma_t = 1e6 (outputs.md).
  const auto by_default = create<dim>("");
  CHECK(dynamic_cast<const LennardJones<dim> *>(by_default.get()) != nullptr);
  CHECK_REL(by_default->tensile_strength(), 1e6, 1e-12); // K g* = sigma_t up to round-off

  const auto lj = create<dim>("subsection Cohesive law\n"
                              "  set Model = lennard-jones\n"
                              "  subsection Lennard-Jones\n"
                              "    set Tensile strength = 3.5e6\n"
                              "  end\n"
                              "end\n");
  CHECK(dynamic_cast<const LennardJones<dim> *>(lj.get()) != nullptr);
  CHECK_REL(lj->tensile_strength(), 3.5e6, 1e-12); // calibrated peak K g*: round-off only

  const auto bl = create<dim>("subsection Cohesive law\n"
                              "  set Model = bilinear\n"
                              "  subsection Bilinear\n"
                              "    set Tensile strength = 2.25e6\n"
                              "  end\n"
                              "end\n");
  CHECK(dynamic_cast<const Bilinear<dim> *>(bl.get()) != nullptr);
  CHECK_REL(bl->tensile_strength(), 2.25e6, 0.); // stored input, exact

  // Setting one law's subsection does not leak into the other.
  CHECK_REL(create<dim>("subsection Cohesive law\n"
                        "  set Model = bilinear\n"
                        "  subsection Lennard-Jones\n"
                        "    set Tensile strength = 7e6\n"
                        "  end\n"
                        "end\n")
                ->tensile_strength(),
            1e6,
            0.); // bilinear default, exact

  bool rejected = false;
  try
    {
      create<dim>("subsection Cohesive law\n  set Model = linear\nend\n");
    }
  catch (const std::exception &)
    {
      rejected = true;
    }
  CHECK(rejected);
}

void
body()
{
  const std::vector<std::string> names =
      dealii::Utilities::split_string_list(registered_names(), '|');
  std::printf("registered laws: %s\n", registered_names().c_str());
  CHECK(std::count(names.begin(), names.end(), "lennard-jones") == 1);
  CHECK(std::count(names.begin(), names.end(), "bilinear") == 1);
  run_dimension<2>();
  run_dimension<3>();
}
} // namespace

LJCZ_TEST_MAIN(body)
