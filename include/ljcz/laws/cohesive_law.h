#ifndef ljcz_laws_cohesive_law_h
#define ljcz_laws_cohesive_law_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

/**
 * Cohesive traction laws ("user materials") evaluated at one face quadrature point.
 *
 * The assembly sees a CohesiveLaw: the local jump and the point's committed state in,
 * traction, tangent, energies and the trial state out. The split follows MOOSE's
 * (jump -> local traction -> global traction -> kernel): CohesiveInterface turns dofs into
 * the local jump and tractions back into residuals; below it, every law is a bond law (its
 * intact traction, tangent, energy and its own state) under the contact layer
 * (contact_layer.h), which adds what does not depend on the bond: contact in compression,
 * Coulomb friction, and the bookkeeping of broken points.
 *
 * Laws register themselves by name, like ASPECT's material models; a prm file picks one
 * with `set Model = ...` in `subsection Cohesive law`.
 */
namespace ljcz::CohesiveLaws
{
using dealii::Tensor;

/// How many internal variables a law may keep at each point.
inline constexpr unsigned int n_internal_variables = 3;

/// A law's own state at one point, interpreted by the law alone; all zero at a virgin point.
using InternalVariables = std::array<double, n_internal_variables>;

/**
 * State of one face quadrature point. The assembly hands the committed state to the law,
 * which writes a trial state; the trial becomes the committed one only when the load step
 * converges.
 *
 * All vectors are in the local interface frame: component 0 is the normal opening
 * (positive = separation), components 1..dim-1 the slips.
 */
template <int dim> struct PointState
{
  /// The bond law's variables (the LJ law's largest opening and slip, ...).
  InternalVariables internal = {};

  // The rest is kept by the contact layer, alike for every law.
  /// Permanent: a broken point carries only contact and friction.
  bool broken = false;
  /// Cohesive energy dissipated per unit area so far, breakage included (J/m^2).
  double dissipation_cohesive = 0.;
  /// Frictional energy dissipated per unit area so far (J/m^2).
  double dissipation_friction = 0.;
  /// The normal pressure max(-T_n, 0) of this state (Pa), kept where friction acts under
  /// `Friction pressure = last step` (0 otherwise): the next step's friction bound.
  double contact_pressure = 0.;
  /// Plastic (frictional) slip; component 0 is always zero.
  Tensor<1, dim> friction_slip;
};

/**
 * The kinks of a point's response, where its traction is continuous but its tangent is not,
 * one bit each: set when the point takes the side that advances its history (opening or
 * slipping past the committed maximum, sliding in friction). Newton's active set holds them
 * fixed (doc/solver.md, "Held branches"); a bit is meaningful only where the evaluation met
 * that kink.
 */
namespace Kink
{
enum : unsigned char
{
  /// An intact point opening past its largest opening (the loading side of secant unloading,
  /// and of the Mohr-Coulomb strength factor).
  opening = 1,
  /// An intact point slipping past its largest slip (the loading side of secant unloading).
  slip = 2,
  /// Coulomb friction slides (rather than sticks).
  sliding = 4
};
} // namespace Kink

/// A set of Kink bits.
using Branches = unsigned char;

/// What one evaluation returns besides the trial state.
template <int dim> struct Response
{
  /// Traction on the upper face in the local frame (positive normal = tension), Pa.
  Tensor<1, dim> traction;
  /// Consistent tangent d traction / d jump, Pa/m (not symmetric while slipping).
  Tensor<2, dim> tangent;
  /// Recoverable energy per unit area at this state, J/m^2.
  double stored_energy = 0.;
  /// 0 up to the peak, 1 at the cut-off (progress through softening), for output.
  double damage = 0.;
  /// The point opens along the softening branch of its normal curve, beyond its history
  /// (its normal tangent is negative there): what the assembly's secant option replaces.
  bool opening_softens = false;
};

/**
 * The strengths and energies a law was set up with, as the input gave them (or, where a law
 * derives one from the others, as derived: the LJ law's shear strength from G_II). Scenes
 * hold their results against these and never read a law's subsection.
 */
struct NominalInputs
{
  /// sigma_t, Pa.
  double tensile_strength = 0.;
  /// G_I, J/m^2.
  double mode_I_fracture_energy = 0.;
  /// tau_max: peak shear traction without friction and without normal traction, Pa.
  double shear_strength = 0.;
  /// G_II, J/m^2.
  double mode_II_fracture_energy = 0.;
  /// Coulomb friction angle, degree.
  double friction_angle = 0.;
};

/// Figures of the calibrated curves: what solvers scale with and tests probe.
struct LawFigures
{
  /// Largest normal traction of the virgin curve, Pa (sigma_t, or 1.0132 sigma_t with the
  /// LJ law's 'paper' calibration).
  double peak_traction = 0.;
  /// Initial normal stiffness k0, Pa/m (scales penalties and first steps).
  double initial_normal_stiffness = 0.;
  /// Opening at the peak normal traction, m.
  double peak_opening = 0.;
  /// Opening at which a point breaks in pure Mode I, m.
  double cutoff_opening = 0.;
  /// Largest shear traction of the virgin curve without friction, Pa.
  double peak_shear_traction = 0.;
  /// Slip at the peak shear traction, m.
  double peak_slip = 0.;
  /// Slip at which a point breaks in pure Mode II, m.
  double cutoff_slip = 0.;
  /// tan(friction angle); 0 means the law never computes friction.
  double friction_coefficient = 0.;
};

template <int dim> class CohesiveLaw
{
public:
  virtual ~CohesiveLaw() = default;

  /**
   * Evaluate at the local jump, starting from the committed state `old`.
   * Writes the trial state (with updated dissipation) and the response.
   */
  virtual void
  evaluate(const Tensor<1, dim>  &jump,
           const PointState<dim> &old,
           PointState<dim>       &trial,
           Response<dim>         &response) const = 0;

  /**
   * evaluate() with the side of each kink given: at every kink the point meets it takes the
   * side in `*held` instead of the one the jump selects, or, when `held` is null, the one the
   * jump selects. Returns the sides the jump selects (what evaluate() takes) at the kinks met,
   * the held ones elsewhere (0 without `held`): where that is `*held`, the result is
   * evaluate()'s, bit for bit. A law that does not tell its own kinks holds friction only.
   */
  virtual Branches
  evaluate_on_branches(const Tensor<1, dim>  &jump,
                       const PointState<dim> &old,
                       const Branches        *held,
                       PointState<dim>       &trial,
                       Response<dim>         &response) const = 0;

  /// Does `trial` go beyond `committed`: an intact point opened or slipped past its
  /// history, a point broke or slid in friction? False for elastic unloading.
  virtual bool
  advances(const PointState<dim> &committed, const PointState<dim> &trial) const = 0;

  /// Calibrated constants, by name, for summary.json.
  virtual std::vector<std::pair<std::string, double>>
  constants() const = 0;

  const NominalInputs &
  nominal_inputs() const
  {
    return inputs;
  }

  const LawFigures &
  figures() const
  {
    return law_figures;
  }

protected:
  NominalInputs inputs;
  LawFigures    law_figures;
};

/// A law's parameter declaration, called inside its subsection.
using DeclareFunction = void (*)(dealii::ParameterHandler &);

/// A law's creation from parsed parameters, called inside its subsection; `path` names the
/// subsection in error messages.
template <int dim>
using Factory = std::unique_ptr<CohesiveLaw<dim>> (*)(dealii::ParameterHandler &,
                                                      const std::string &path);

template <int dim>
void
register_cohesive_law(const std::string &name,
                      const std::string &subsection,
                      const std::string &description,
                      DeclareFunction    declare_parameters,
                      Factory<dim>       factory);

/// Declare `subsection Cohesive law` with the Model selection and every registered law's
/// subsection.
void
declare_parameters(dealii::ParameterHandler &prm);

/// Create the law selected by `Cohesive law/Model`, with its parameters parsed and checked.
template <int dim>
std::unique_ptr<CohesiveLaw<dim>>
create_cohesive_law(dealii::ParameterHandler &prm);

/// Registered names, in the form Patterns::Selection expects ("a|b").
std::string
registered_names();

/// The subsection of `Cohesive law` that holds the entries of the law registered as `name`.
std::string
law_subsection(const std::string &name);
} // namespace ljcz::CohesiveLaws

#endif
