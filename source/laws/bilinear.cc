#include <ljcz/base/parameter_checks.h>
#include <ljcz/laws/bilinear.h>

namespace ljcz::CohesiveLaws
{
template <int dim>
void
Bilinear<dim>::declare_parameters(dealii::ParameterHandler &prm)
{
  using dealii::Patterns::Double;
  prm.declare_entry("Tensile strength", "1e6", Double(0.), "Peak normal traction [Pa]; range > 0.");
  prm.declare_entry("Mode I fracture energy",
                    "100",
                    Double(0.),
                    "Area under the normal traction [J/m^2]; range > 0.");
  prm.declare_entry("Shear strength", "1e6", Double(0.), "Peak shear traction [Pa]; range > 0.");
  prm.declare_entry("Mode II fracture energy",
                    "1000",
                    Double(0.),
                    "Area under the shear traction [J/m^2]; range > 0.");
  prm.declare_entry(
      "Initial stiffness",
      "1e12",
      Double(0.),
      "Slope k0 of the rising branch, normal and shear [Pa/m]; range > 0, and large "
      "enough that the strength is reached before the cut-off: k0 > strength^2 / (2 G).");
  Bilinear<dim>::declare_shear_in_tension(prm);
}

template <int dim>
void
Bilinear<dim>::parse_parameters(dealii::ParameterHandler &prm,
                                const std::string        &path,
                                const ContactParameters  &contact)
{
  BilinearCurve &normal = this->envelope.normal, &tangential = this->envelope.tangential;
  normal.strength     = prm.get_double("Tensile strength");
  tangential.strength = prm.get_double("Shear strength");
  const double G_I    = prm.get_double("Mode I fracture energy");
  const double G_II   = prm.get_double("Mode II fracture energy");
  const double k0     = prm.get_double("Initial stiffness");

  check_entry(normal.strength > 0., path + "/Tensile strength", normal.strength, "> 0 (Pa)");
  check_entry(tangential.strength > 0., path + "/Shear strength", tangential.strength, "> 0 (Pa)");
  check_entry(G_I > 0., path + "/Mode I fracture energy", G_I, "> 0 (J/m^2)");
  check_entry(G_II > 0., path + "/Mode II fracture energy", G_II, "> 0 (J/m^2)");
  check_entry(k0 > 0., path + "/Initial stiffness", k0, "> 0 (Pa/m)");

  normal.delta0      = normal.strength / k0;
  normal.delta_c     = 2. * G_I / normal.strength;
  tangential.delta0  = tangential.strength / k0;
  tangential.delta_c = 2. * G_II / tangential.strength;
  check_entry(normal.delta_c > normal.delta0 && tangential.delta_c > tangential.delta0,
              path + "/Initial stiffness",
              k0,
              "> strength^2 / (2 G) for both modes (otherwise the peak lies past the cut-off)");

  BilinearEnvelope &e = this->envelope;
  e.peak_opening      = normal.delta0;
  e.peak_slip         = tangential.delta0;
  e.cutoff_opening    = normal.delta_c;
  e.cutoff_slip       = tangential.delta_c;
  e.secant_opening    = e.peak_opening;
  e.secant_slip       = e.peak_slip;
  this->set_shear_in_tension(Bilinear<dim>::parse_shear_in_tension(prm), contact.friction_angle);

  this->inputs.tensile_strength        = normal.strength;
  this->inputs.mode_I_fracture_energy  = G_I;
  this->inputs.shear_strength          = tangential.strength;
  this->inputs.mode_II_fracture_energy = G_II;

  LawFigures &curve              = this->law_figures;
  curve.peak_traction            = normal.strength;
  curve.initial_normal_stiffness = k0;
  curve.peak_opening             = e.peak_opening;
  curve.cutoff_opening           = e.cutoff_opening;
  curve.peak_shear_traction      = tangential.strength;
  curve.peak_slip                = e.peak_slip;
  curve.cutoff_slip              = e.cutoff_slip;
}

template <int dim>
std::vector<std::pair<std::string, double>>
Bilinear<dim>::constants() const
{
  const BilinearEnvelope &e = this->envelope;
  return {{"peak_opening", e.peak_opening},
          {"k0", this->law_figures.initial_normal_stiffness},
          {"cutoff_opening", e.cutoff_opening},
          {"tau_max", e.tangential.strength},
          {"shear_peak_slip", e.peak_slip},
          {"cutoff_slip", e.cutoff_slip},
          {"peak_traction", e.normal.strength},
          {"mode_II_fracture_energy", this->inputs.mode_II_fracture_energy}};
}

template class Bilinear<2>;
template class Bilinear<3>;

LJCZ_REGISTER_COHESIVE_LAW(Bilinear,
                           "bilinear",
                           "Bilinear",
                           "linear up to the strength, linear softening to the cut-off, with the "
                           "same breakage, unloading, contact and friction rules (subsection "
                           "Bilinear).")
} // namespace ljcz::CohesiveLaws
