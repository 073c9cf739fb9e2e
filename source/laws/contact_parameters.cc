#include <ljcz/base/parameter_checks.h>
#include <ljcz/laws/contact_parameters.h>

namespace ljcz::CohesiveLaws
{
void
ContactParameters::declare_parameters(dealii::ParameterHandler &prm,
                                      const std::string        &default_compression_factor)
{
  using dealii::Patterns::Double;
  prm.declare_entry("Friction angle",
                    "0",
                    Double(0., 90.),
                    "Coulomb friction angle phi of the faces in contact [degree]; range [0, 90). "
                    "Friction acts in parallel with cohesion while the normal traction is "
                    "compressive and alone on broken points; 0 switches friction off.");
  prm.declare_entry("Compression stiffness factor",
                    default_compression_factor,
                    Double(1.),
                    "f_cap: in compression the normal stiffness is capped at f_cap times the "
                    "initial stiffness k0 and continues linearly [-]; range >= 1.");
  prm.declare_entry("Stick stiffness factor",
                    "1",
                    Double(0.),
                    "f_t: the elastic stick stiffness of friction is f_t times k0 [-]; range > 0. "
                    "Only used with a friction angle > 0.");
  prm.declare_entry(
      "Friction pressure",
      "current",
      dealii::Patterns::Selection("current|last step"),
      "The normal pressure p in Coulomb's bound tan(phi) p. 'current': the pressure of the "
      "state being solved for (Coulomb's law exactly; sliding couples the shear traction to "
      "the normal jump, and the tangent is not symmetric). 'last step': the pressure of the "
      "last converged step, so that within a step friction is Tresca's, with a bound that "
      "lags one step behind the pressure (a point that closes has no friction in that step). "
      "Past the peak of the UCS cylinder, with 'current' one point softening in contact "
      "switched between stick and slip at every Newton iteration; 'last step' went further "
      "down the softening at one shear strength and less far at another (doc/ucs.md). Only "
      "used with a friction angle > 0.");
}

void
ContactParameters::parse_parameters(dealii::ParameterHandler &prm, const std::string &path)
{
  friction_angle        = prm.get_double("Friction angle");
  compression_factor    = prm.get_double("Compression stiffness factor");
  stick_factor          = prm.get_double("Stick stiffness factor");
  pressure_of_last_step = prm.get("Friction pressure") == "last step";
  check_entry(friction_angle < 90.,
              path + "/Friction angle",
              friction_angle,
              "a value in [0, 90) (degree)");
  check_entry(stick_factor > 0., path + "/Stick stiffness factor", stick_factor, "> 0");
}
} // namespace ljcz::CohesiveLaws
