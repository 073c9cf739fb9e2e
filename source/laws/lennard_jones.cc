#include <ljcz/base/parameter_checks.h>
#include <ljcz/laws/lennard_jones.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>

namespace ljcz::CohesiveLaws
{
namespace
{
using namespace LennardJonesPotential;

/// The declared default of "Mode II fracture energy" (as text: ParameterHandler keeps it so).
const std::string mode_II_default = "1000";

/// Root of a function that changes sign once on [lo, hi], to machine precision.
double
bisect(const std::function<double(double)> &function, double lo, double hi)
{
  const bool lo_positive = function(lo) > 0.;
  for (unsigned int i = 0; i < 200 && hi - lo > 0.; ++i)
    {
      const double middle = 0.5 * (lo + hi);
      if (middle == lo || middle == hi)
        break;
      ((function(middle) > 0.) == lo_positive ? lo : hi) = middle;
    }
  return 0.5 * (lo + hi);
}

/**
 * The paper's literal chain: Eq. 25 applied to the five-term force Eq. 24
 * (at x_s = r_s - r_e, the layers opening by (j+1) x) gives eps0 N/(S_t r0)
 * = sigma_t / S5; Eq. 44 multiplies it by the printed lumping 4.1304 / 4;
 * Eq. 18 with multiplicities 10..6 gives beta r0 = G_I S5 / (sigma_t |W17|),
 * and l = 10 beta r0; Eq. 45 (read with rho) uses 19.7218 / 24 and the
 * contact ratio lambda of Eq. 34 with eta = 1.2566. Only the printed
 * constants 4.1304, 19.7218 and 1.2566 enter; S5, W17, Ws17 are computed.
 */
struct PaperChain
{
  double S5, W17, Ws17;

  PaperChain()
  {
    const double x_s = r_s - r_e;
    S5 = W17 = Ws17 = 0.;
    for (unsigned int j = 0; j < 5; ++j)
      {
        S5 += (w(j * r_e + b + (j + 1) * x_s) - w(j * r_e + a + (j + 1) * x_s)) / D;
        W17 += (10. - j) * (Omega(j * r_e + b) - Omega(j * r_e + a)) / D;
        Ws17 += (10. - j) * w((j + 1) * r_e);
      }
  }
};

/// K, l and K_s per unit (sigma_t, G_I / sigma_t, sigma_t G_II / G_I).
struct Scales
{
  double K, l, K_s;
};

Scales
calibration_scales(const Calibration calibration)
{
  const LennardJonesShape &shape = LennardJonesShape::get();
  if (calibration == Calibration::exact)
    {
      const double l = shape.g_star / (W(shape.x_cut) - W(0.));
      return {1. / shape.g_star, l, 1. / (l * (1. + w(r_d)))};
    }
  const PaperChain chain;
  const double     lambda = 1.2566 * std::abs(chain.W17) / std::abs(chain.Ws17);
  return {(4.1304 / 4.) / chain.S5,
          10. * chain.S5 / std::abs(chain.W17),
          (19.7218 / 24.) * lambda / chain.S5};
}
} // namespace

const LennardJonesShape &
LennardJonesShape::get()
{
  static const LennardJonesShape shape = [] {
    LennardJonesShape s;
    s.x_star = bisect([](const double x) { return dg(x); }, 0., 1.);
    s.g_star = g(s.x_star);
    s.x_cut  = r_d - r_e;
    s.y_peak = bisect([](const double y) { return shear(y).dh; }, 0.1, 3.);
    s.h_max  = shear(s.y_peak).h;
    s.y_cut  = std::sqrt(r_d * r_d - r_e * r_e);
    // Secant unloading must not return more energy than went in: the rule
    // starts where Psi - x T / 2 turns non-negative past the peak.
    const auto normal_excess = [](const double x) { return W(x) - W(0.) - 0.5 * x * g(x); };
    const auto shear_excess  = [](const double y) {
      const ShearValues v = shear(y);
      return v.potential - 0.5 * y * v.h;
    };
    s.x_secant =
        normal_excess(s.x_star) >= 0. ? s.x_star : bisect(normal_excess, s.x_star, s.x_cut);
    s.y_secant = shear_excess(s.y_peak) >= 0. ? s.y_peak : bisect(shear_excess, s.y_peak, s.y_cut);
    // h / y rises from 0 and falls past the peak: its maximum is where h' = h / y.
    s.y_largest_secant = bisect(
        [](const double y) {
          const ShearValues v = shear(y);
          return v.dh - v.h_over_y;
        },
        0.1,
        s.y_peak);
    s.largest_secant = shear(s.y_largest_secant).h_over_y;
    return s;
  }();
  return shape;
}

ShearStart
ShearStart::for_fraction(const double fraction)
{
  const LennardJonesShape &shape = LennardJonesShape::get();
  ShearStart               start;
  start.y_secant = shape.y_secant;
  if (fraction <= 0.)
    return start;
  // Below the largest secant the line k y lies above h up to their first crossing; at the
  // largest secant it touches h there (the curve continues with the line's slope).
  start.k           = fraction * shape.largest_secant;
  start.y_join      = fraction < 1.
                          ? bisect([k = start.k](const double y) { return shear(y).h_over_y - k; },
                              0.,
                              shape.y_largest_secant)
                          : shape.y_largest_secant;
  start.energy      = 0.5 * start.k * start.y_join * start.y_join - shear(start.y_join).potential;
  const auto excess = [energy = start.energy](const double y) {
    const ShearValues v = shear(y);
    return v.potential + energy - 0.5 * y * v.h;
  };
  start.y_secant =
      excess(shape.y_peak) >= 0. ? shape.y_peak : bisect(excess, shape.y_peak, shape.y_cut);
  return start;
}

namespace
{
/// The factor on K_s that keeps the shear area G_II with the linear start.
double
shear_area_factor(const ShearStart &start)
{
  const double area = 1. + w(r_d);
  return area / (area + start.energy);
}
} // namespace

LennardJonesEnvelope
LennardJonesEnvelope::calibrate(const double      tensile_strength,
                                const double      mode_I_energy,
                                const double      mode_II_energy,
                                const double      compression_factor,
                                const Calibration calibration,
                                const double      shear_stiffness_fraction)
{
  const LennardJonesShape &shape  = LennardJonesShape::get();
  const Scales             scales = calibration_scales(calibration);
  const ShearStart         start  = ShearStart::for_fraction(shear_stiffness_fraction);

  LennardJonesEnvelope e;
  e.K   = scales.K * tensile_strength;
  e.l   = scales.l * mode_I_energy / tensile_strength;
  e.K_s = scales.K_s * shear_area_factor(start) * tensile_strength * mode_II_energy / mode_I_energy;
  e.k_s0              = e.K_s * start.k / e.l;
  e.shear_join        = start.y_join * e.l;
  e.shear_join_energy = e.K_s * e.l * start.energy;
  e.W0                = W(0.);
  e.k0                = e.K * dg(0.) / e.l;

  e.peak_opening   = shape.x_star * e.l;
  e.peak_slip      = shape.y_peak * e.l;
  e.cutoff_opening = shape.x_cut * e.l;
  e.cutoff_slip    = shape.y_cut * e.l;
  e.secant_opening = shape.x_secant * e.l;
  e.secant_slip    = start.y_secant * e.l;
  e.strength       = e.K * shape.g_star;
  e.tau_max        = e.K_s * shape.h_max;

  // The slope g' grows without bound towards the pole at x = -a: the cap is
  // where it reaches compression_factor times its rest value.
  const double target = compression_factor * dg(0.);
  const double x_cap =
      compression_factor > 1.
          ? bisect([target](const double x) { return dg(x) - target; }, -a * (1. - 1e-12), 0.)
          : 0.;
  e.dn_cap = x_cap * e.l;
  e.at_cap = e.tension(e.dn_cap);
  e.k_cap  = e.at_cap.stiffness;
  return e;
}

double
LennardJonesEnvelope::shear_energy_for_strength(const double      tau_max,
                                                const double      tensile_strength,
                                                const double      mode_I_energy,
                                                const Calibration calibration,
                                                const double      shear_stiffness_fraction)
{
  return tau_max * mode_I_energy /
         (calibration_scales(calibration).K_s *
          shear_area_factor(ShearStart::for_fraction(shear_stiffness_fraction)) *
          LennardJonesShape::get().h_max * tensile_strength);
}

template <int dim>
void
LennardJones<dim>::declare_parameters(dealii::ParameterHandler &prm)
{
  using dealii::Patterns::Double;
  prm.declare_entry("Tensile strength",
                    "1e6",
                    Double(0.),
                    "Tensile strength sigma_t: the peak of the normal traction with the exact "
                    "calibration [Pa]; range > 0.");
  prm.declare_entry(
      "Mode I fracture energy",
      "100",
      Double(0.),
      "G_I: the area under the normal traction up to the cut-off [J/m^2]; range > 0.");
  prm.declare_entry("Mode II fracture energy",
                    mode_II_default,
                    Double(0.),
                    "G_II: the area under the shear traction up to the cut-off [J/m^2]; range > 0. "
                    "Give either this or 'Shear strength', never both (with a Shear "
                    "strength, this entry at its default is taken as not given).",
                    true);
  prm.declare_entry(
      "Shear strength",
      "0",
      Double(0.),
      "Peak shear traction tau_max, an alternative to 'Mode II fracture energy' "
      "[Pa]; range >= 0, 0 = not given. The LJ shear law has no independent "
      "strength: G_II = tau_max G_I / (0.4753088 sigma_t) with the exact calibration.",
      true);
  prm.declare_entry("Calibration",
                    "exact",
                    dealii::Patterns::Selection("exact|paper"),
                    "How K, l and K_s follow from sigma_t, G_I, G_II: 'exact' (peak = sigma_t, "
                    "areas = G_I and G_II) or 'paper' (the paper's literal chain of Eqs. 17-45, "
                    "peak 1.0132 sigma_t, normal area 0.99969 G_I).");
  prm.declare_entry(
      "Shear stiffness at rest",
      "0",
      Double(0., 1.),
      "The LJ shear traction has no stiffness at zero slip (T_s ~ s^3): a mesh whose every "
      "face is cohesive then has rigid sliding modes that nothing resists. A value > 0 starts "
      "the shear curve with a straight line of this fraction of its largest secant slope "
      "(0.03176 (G_II / G_I) k0 at 1, where the line touches the curve) up to where it meets "
      "the LJ curve; K_s is lowered so that the area stays G_II (the shear strength drops by "
      "6.2 % at 1, 1.2 % at 0.5) [-]; range [0, 1], 0 = the paper's law.");
  LennardJones<dim>::declare_shear_in_tension(prm);
}

template <int dim>
void
LennardJones<dim>::parse_parameters(dealii::ParameterHandler &prm,
                                    const std::string        &path,
                                    const ContactParameters  &contact)
{
  // Which of the two shear inputs the file set: only entries declared as
  // mandatory are tracked, and ParameterHandler reports the unset ones by
  // their mangled path (non-alphanumerics as _xx hex codes, subsections joined by '.').
  // A G_II at its default value counts as not given: a checkpoint's parameters.prm
  // writes every entry, and `ljcz --resume <directory>` reads it back.
  const auto was_set = [&prm, &path](const std::string &entry) {
    std::string mangled;
    for (const char c : path + "/" + entry)
      if (c == '/')
        mangled += '.';
      else if (std::isalnum(static_cast<unsigned char>(c)))
        mangled += c;
      else
        {
          char code[4];
          std::snprintf(code, sizeof(code), "_%02x", static_cast<unsigned char>(c));
          mangled += code;
        }
    return prm.get_entries_wrongly_not_set().count(mangled) == 0;
  };

  const double      tensile_strength  = prm.get_double("Tensile strength");
  const double      mode_I_energy     = prm.get_double("Mode I fracture energy");
  double            mode_II_energy    = prm.get_double("Mode II fracture energy");
  const double      tau_max           = prm.get_double("Shear strength");
  const double      stiffness_at_rest = prm.get_double("Shear stiffness at rest");
  const Calibration chosen =
      prm.get("Calibration") == "paper" ? Calibration::paper : Calibration::exact;

  check_entry(tensile_strength > 0., path + "/Tensile strength", tensile_strength, "> 0 (Pa)");
  check_entry(mode_I_energy > 0., path + "/Mode I fracture energy", mode_I_energy, "> 0 (J/m^2)");
  check_entry(!(tau_max > 0. && was_set("Mode II fracture energy") &&
                prm.get("Mode II fracture energy") != mode_II_default),
              path + "/Shear strength",
              tau_max,
              "0 when 'Mode II fracture energy' is given (give one of the two, not both)");
  if (tau_max > 0.)
    mode_II_energy = LennardJonesEnvelope::shear_energy_for_strength(
        tau_max, tensile_strength, mode_I_energy, chosen, stiffness_at_rest);
  check_entry(
      mode_II_energy > 0., path + "/Mode II fracture energy", mode_II_energy, "> 0 (J/m^2)");

  initialize(tensile_strength,
             mode_I_energy,
             mode_II_energy,
             chosen,
             LennardJones<dim>::parse_shear_in_tension(prm),
             stiffness_at_rest,
             contact);
  if (tau_max > 0.)
    this->inputs.shear_strength = tau_max;
}

template <int dim>
void
LennardJones<dim>::initialize(const double             tensile_strength,
                              const double             mode_I_energy,
                              const double             mode_II_energy,
                              const Calibration        calibration,
                              const ContactParameters &contact)
{
  initialize(tensile_strength,
             mode_I_energy,
             mode_II_energy,
             calibration,
             ShearInTension::independent,
             0.,
             contact);
}

template <int dim>
void
LennardJones<dim>::initialize(const double             tensile_strength,
                              const double             mode_I_energy,
                              const double             mode_II_energy,
                              const Calibration        calibration,
                              const ShearInTension     shear_in_tension,
                              const double             shear_stiffness_at_rest,
                              const ContactParameters &contact)
{
  this->envelope = LennardJonesEnvelope::calibrate(tensile_strength,
                                                   mode_I_energy,
                                                   mode_II_energy,
                                                   contact.compression_factor,
                                                   calibration,
                                                   shear_stiffness_at_rest);
  this->set_shear_in_tension(shear_in_tension, contact.friction_angle);
  const LennardJonesEnvelope &e        = this->envelope;
  this->inputs.tensile_strength        = tensile_strength;
  this->inputs.mode_I_fracture_energy  = mode_I_energy;
  this->inputs.shear_strength          = e.tau_max;
  this->inputs.mode_II_fracture_energy = mode_II_energy;

  LawFigures &curve              = this->law_figures;
  curve.peak_traction            = e.strength;
  curve.initial_normal_stiffness = e.k0;
  curve.peak_opening             = e.peak_opening;
  curve.cutoff_opening           = e.cutoff_opening;
  curve.peak_shear_traction      = e.tau_max;
  curve.peak_slip                = e.peak_slip;
  curve.cutoff_slip              = e.cutoff_slip;
}

template <int dim>
std::vector<std::pair<std::string, double>>
LennardJones<dim>::constants() const
{
  const LennardJonesEnvelope                 &e   = this->envelope;
  std::vector<std::pair<std::string, double>> all = {
      {"K", e.K},
      {"l", e.l},
      {"K_s", e.K_s},
      {"peak_opening", e.peak_opening},
      {"k0", e.k0},
      {"cutoff_opening", e.cutoff_opening},
      {"tau_max", e.tau_max},
      {"shear_peak_slip", e.peak_slip},
      {"cutoff_slip", e.cutoff_slip},
      {"secant_unloading_slip", e.secant_slip},
      {"peak_traction", e.strength},
      {"mode_II_fracture_energy", this->inputs.mode_II_fracture_energy},
      {"compression_cap_opening", e.dn_cap},
      {"compression_cap_traction", e.at_cap.traction}};
  if (e.k_s0 > 0.)
    {
      all.emplace_back("shear_stiffness_at_rest", e.k_s0);
      all.emplace_back("shear_join_slip", e.shear_join);
    }
  return all;
}

template class LennardJones<2>;
template class LennardJones<3>;

LJCZ_REGISTER_COHESIVE_LAW(LennardJones,
                           "lennard-jones",
                           "Lennard-Jones",
                           "the Lennard-Jones law of Lin et al. (2021), calibrated by tensile "
                           "strength and Mode I and II fracture energies (subsection "
                           "Lennard-Jones).")
} // namespace ljcz::CohesiveLaws
