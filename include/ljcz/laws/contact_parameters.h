#ifndef ljcz_laws_contact_parameters_h
#define ljcz_laws_contact_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace ljcz::CohesiveLaws
{
/// The compression and friction entries every registered law shares.
struct ContactParameters
{
  double friction_angle     = 0.;
  double compression_factor = 30.;
  double stick_factor       = 1.;
  /// Coulomb's bound from the normal pressure of the last converged step, not the current one.
  bool pressure_of_last_step = false;

  static void
  declare_parameters(dealii::ParameterHandler &prm, const std::string &default_compression_factor);

  /// Parse and check; `path` is the subsection path used in error messages.
  void
  parse_parameters(dealii::ParameterHandler &prm, const std::string &path);
};
} // namespace ljcz::CohesiveLaws

#endif
