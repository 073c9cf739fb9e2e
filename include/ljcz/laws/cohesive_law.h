#ifndef ljcz_laws_cohesive_law_h
#define ljcz_laws_cohesive_law_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

/**
 * Cohesive traction laws ("user materials") evaluated at one face quadrature
 * point. Laws register themselves by name, like ASPECT's material models; a
 * prm file picks one with `set Model = ...` in `subsection Cohesive law`.
 */
namespace ljcz::CohesiveLaws
{
using dealii::Tensor;

/**
 * History of one face quadrature point. The assembly hands the committed
 * history to the law, which writes a trial history; the trial becomes the
 * committed one only when the load step converges.
 *
 * All vectors are in the local interface frame: component 0 is the normal
 * opening (positive = separation), components 1..dim-1 the slips.
 */
template <int dim> struct History
{
  /// Largest opening reached, kappa_n.
  double max_opening = 0.;
  /// Largest slip magnitude reached, kappa_s.
  double max_slip = 0.;
  /// Permanent: a broken point carries only contact and friction.
  bool broken = false;
  /// Plastic (frictional) slip; component 0 is always zero.
  Tensor<1, dim> friction_slip;
  /// Cohesive energy dissipated per unit area so far (J/m^2).
  double dissipation_cohesive = 0.;
  /// Frictional energy dissipated per unit area so far (J/m^2).
  double dissipation_friction = 0.;
};

/// What one evaluation returns besides the trial history.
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
};

template <int dim> class CohesiveLaw
{
public:
  virtual ~CohesiveLaw() = default;

  /**
   * Evaluate at the local jump, starting from the committed history `old`.
   * Writes the trial history (with updated dissipation) and the response.
   */
  virtual void
  evaluate(const Tensor<1, dim> &jump,
           const History<dim>   &old,
           History<dim>         &trial,
           Response<dim>        &response) const = 0;

  /// Peak normal traction, Pa.
  virtual double
  tensile_strength() const = 0;

  /// Initial normal stiffness k0, Pa/m (scales penalties and first steps).
  virtual double
  initial_normal_stiffness() const = 0;

  /// Opening at the peak normal traction, m.
  virtual double
  peak_opening() const = 0;

  /// Slip at the peak shear traction (without friction), m.
  virtual double
  peak_slip() const = 0;

  /// Opening at which a point breaks in pure Mode I, m.
  virtual double
  cutoff_opening() const = 0;

  /// Mode I fracture energy, J/m^2.
  virtual double
  mode_I_fracture_energy() const = 0;

  /// Mode II fracture energy, J/m^2.
  virtual double
  mode_II_fracture_energy() const = 0;

  /// Peak shear traction without friction, Pa.
  virtual double
  shear_strength() const = 0;

  /// tan(friction angle); 0 means the law never computes friction.
  virtual double
  friction_coefficient() const = 0;

  /// Calibrated constants, by name, for summary.json.
  virtual std::vector<std::pair<std::string, double>>
  constants() const = 0;
};

/// Signature of a law's own parameter declaration (it enters its own subsection).
using DeclareFunction = void (*)(dealii::ParameterHandler &);

template <int dim>
using Factory = std::unique_ptr<CohesiveLaw<dim>> (*)(dealii::ParameterHandler &);

template <int dim>
void
register_cohesive_law(const std::string &name,
                      const std::string &description,
                      DeclareFunction    declare_parameters,
                      Factory<dim>       factory);

/// Declare `subsection Cohesive law` with the Model selection and every registered law's entries.
void
declare_parameters(dealii::ParameterHandler &prm);

/// Create the law selected by `Cohesive law/Model`, with its parameters parsed and checked.
template <int dim>
std::unique_ptr<CohesiveLaw<dim>>
create_cohesive_law(dealii::ParameterHandler &prm);

/// Registered names, in the form Patterns::Selection expects ("a|b").
std::string
registered_names();

namespace internal
{
template <class Law> struct Registrar
{
  Registrar(const char *name, const char *description)
  {
    register_cohesive_law<Law::dimension>(
        name,
        description,
        &Law::declare_parameters,
        [](dealii::ParameterHandler &prm) -> std::unique_ptr<CohesiveLaw<Law::dimension>> {
          auto law = std::make_unique<Law>();
          law->parse_parameters(prm);
          return law;
        });
  }
};
} // namespace internal
} // namespace ljcz::CohesiveLaws

/**
 * Register a law class template (instantiated for dim = 2 and 3) under a name.
 * The class needs `static constexpr int dimension`, `static void
 * declare_parameters(ParameterHandler &)` and `void parse_parameters(ParameterHandler &)`;
 * both are called inside `subsection Cohesive law`.
 */
#define LJCZ_REGISTER_COHESIVE_LAW(classname, name, description)                                   \
  namespace                                                                                        \
  {                                                                                                \
  const ::ljcz::CohesiveLaws::internal::Registrar<classname<2>>                                    \
      ljcz_registrar_##classname##_2(name, description);                                           \
  const ::ljcz::CohesiveLaws::internal::Registrar<classname<3>>                                    \
      ljcz_registrar_##classname##_3(name, description);                                           \
  }

#endif
