#ifndef ljcz_laws_contact_layer_h
#define ljcz_laws_contact_layer_h

#include <ljcz/laws/cohesive_law.h>
#include <ljcz/laws/contact_parameters.h>

#include <cmath>
#include <type_traits>
#include <utility>

namespace ljcz::CohesiveLaws
{
/// Traction, its derivative and the potential of one branch of a curve.
struct Branch
{
  double traction  = 0.;
  double stiffness = 0.;
  double energy    = 0.;
};

/// What a bond law's intact_response() returns besides the response.
struct BondOutcome
{
  /// Cohesive energy dissipated per unit area up to this state, J/m^2; when the bond
  /// breaks, everything it has not returned.
  double dissipation = 0.;
  /// The bond breaks at this jump: its response is discarded, and from now on the point
  /// carries only contact and friction.
  bool breaks = false;
};

/// The side a law takes at a kink of its response (cohesive_law.h, Kink): the one the jump
/// selects. A law asks `choice(kink, loads)`, `loads` being whether the jump selects the
/// side that advances the history, and takes the side it returns.
struct NaturalChoice
{
  static constexpr bool holds = false;

  constexpr bool
  operator()(Branches, const bool loads) const
  {
    return loads;
  }
};

/// The side given in `*held` (the one the jump selects if `held` is null); records in
/// `natural` the sides the jump selects at the kinks met, the others as held.
struct HeldChoice
{
  static constexpr bool holds = true;

  explicit HeldChoice(const Branches *held)
      : held(held), natural(held != nullptr ? *held : Branches(0))
  {
  }

  bool
  operator()(const Branches kink, const bool loads)
  {
    natural = loads ? natural | kink : natural & ~kink;
    return held != nullptr ? (*held & kink) != 0 : loads;
  }

  const Branches *held;
  Branches        natural;
};

/**
 * Base of the bond laws: a law proper, which the contact layer turns into a CohesiveLaw.
 * A bond law `Law<dim>` derives from BondLaw<dim> and has
 *
 *   static void declare_parameters(ParameterHandler &);   its entries (inside its subsection)
 *   void parse_parameters(ParameterHandler &, const std::string &path,
 *                         const ContactParameters &);       parse, check, set inputs and figures
 *   BondOutcome intact_response(const Tensor<1, dim> &jump, const InternalVariables &old,
 *                               InternalVariables &trial, Response<dim> &response) const;
 *   std::vector<std::pair<std::string, double>> constants() const;
 *
 * intact_response() is called for intact points only, with `trial` equal to `old` and a
 * `response` that is zero but for the normal contact in compression (jump[0] < 0: its
 * traction, stiffness and stored energy, which the layer puts there first); it writes the
 * cohesive traction, tangent, stored energy and damage, adding to the contact's (a bond
 * carries no normal traction in compression of its own, as a rule), and its own variables.
 * The layer adds friction. Internal variables must only grow as a point advances (largest
 * openings, damage, dissipated energy): the layer's advances() compares them.
 *
 * Optional: intact_response() as a template with a last argument `Choice &choice`, asking
 * `choice(Kink::..., loads)` at each kink of its response and taking the side it returns
 * (NaturalChoice, HeldChoice above; EnvelopeLaw does). Without it, Newton's active set holds
 * the friction of this law's points only.
 *
 * Optional: `Branch contact(double dn) const` for dn < 0, the bond's own normal response in
 * contact (also after breakage, so that breaking never makes the normal traction jump);
 * without it the layer's contact is linear with stiffness f_cap k0. And a
 * `static constexpr const char *default_compression_factor` other than "1".
 *
 * Register with LJCZ_REGISTER_COHESIVE_LAW (below); see tests/law_conformance.cc for a
 * complete small law.
 */
template <int dim> class BondLaw
{
public:
  static constexpr int dimension = dim;

  /// Default of `Compression stiffness factor` in the law's subsection.
  static constexpr const char *default_compression_factor = "1";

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
  /// Set by parse_parameters(); the friction angle and coefficient are the layer's.
  NominalInputs inputs;
  LawFigures    law_figures;
};

namespace internal
{
template <class Law, class = void> struct HasOwnContact : std::false_type
{
};
template <class Law>
struct HasOwnContact<Law, std::void_t<decltype(std::declval<const Law &>().contact(0.))>>
    : std::true_type
{
};

template <class Law, class = void> struct TellsKinks : std::false_type
{
};
template <class Law>
struct TellsKinks<Law,
                  std::void_t<decltype(std::declval<const Law &>().intact_response(
                      std::declval<const Tensor<1, Law::dimension> &>(),
                      std::declval<const InternalVariables &>(),
                      std::declval<InternalVariables &>(),
                      std::declval<Response<Law::dimension> &>(),
                      std::declval<HeldChoice &>()))>> : std::true_type
{
};
} // namespace internal

/**
 * A bond law under the services that do not depend on it (doc/lj-cohesive-law.md sections
 * 5, 7-9): breakage bookkeeping (a broken point stays broken, with its cohesive dissipation
 * frozen and damage 1), contact in compression, and Coulomb friction with a regularised
 * stick, in parallel with cohesion in contact and alone on broken points. Coulomb's bound
 * takes the current normal pressure or that of the committed state (`Friction pressure`).
 */
template <class Law> class ContactLayer final : public CohesiveLaw<Law::dimension>
{
public:
  static constexpr int dim = Law::dimension;

  /// The law's entries and the contact entries, inside the law's subsection.
  static void
  declare_parameters(dealii::ParameterHandler &prm)
  {
    Law::declare_parameters(prm);
    ContactParameters::declare_parameters(prm, Law::default_compression_factor);
  }

  /// Parse inside the law's subsection; `path` names it in error messages.
  void
  parse_parameters(dealii::ParameterHandler &prm, const std::string &path)
  {
    ContactParameters contact;
    contact.parse_parameters(prm, path);
    bond.parse_parameters(prm, path, contact);
    set_up(contact);
  }

  /// Set up directly (tests, benchmarks): the law's `initialize(arguments..., contact)`,
  /// then the layer. The prm route checks the inputs first.
  template <class... Arguments>
  void
  initialize(const ContactParameters &contact, const Arguments &...arguments)
  {
    bond.initialize(arguments..., contact);
    set_up(contact);
  }

  // Flattened: the bond's response, its curves and the contact law are compiled into each
  // one, as a hand-written law would be, rather than called at every evaluation (through
  // the shared library's PLT: the compiler does not inline them on its own).
  [[gnu::flatten]] void
  evaluate(const Tensor<1, dim>  &jump,
           const PointState<dim> &old,
           PointState<dim>       &trial,
           Response<dim>         &response) const override
  {
    NaturalChoice natural;
    respond(jump, old, trial, response, natural);
  }

  [[gnu::flatten]] Branches
  evaluate_on_branches(const Tensor<1, dim>  &jump,
                       const PointState<dim> &old,
                       const Branches        *held,
                       PointState<dim>       &trial,
                       Response<dim>         &response) const override
  {
    HeldChoice choice(held);
    respond(jump, old, trial, response, choice);
    return choice.natural;
  }

  bool
  advances(const PointState<dim> &committed, const PointState<dim> &trial) const override
  {
    if (trial.broken != committed.broken ||
        trial.dissipation_friction > committed.dissipation_friction)
      return true;
    for (unsigned int k = 0; k < n_internal_variables; ++k)
      if (trial.internal[k] > committed.internal[k])
        return true;
    return false;
  }

  std::vector<std::pair<std::string, double>>
  constants() const override
  {
    auto all = bond.constants();
    all.emplace_back("friction_coefficient", friction);
    return all;
  }

  /// The bond law.
  const Law &
  law() const
  {
    return bond;
  }

private:
  void
  set_up(const ContactParameters &contact);

  template <class Choice>
  void
  respond(const Tensor<1, dim>  &jump,
          const PointState<dim> &old,
          PointState<dim>       &trial,
          Response<dim>         &response,
          Choice                &choice) const;

  /// Coulomb friction with the regularised stick, added to the bond's and contact's response;
  /// `lagged`: the bound from the committed state's pressure (Friction pressure = last step).
  template <bool lagged, class Choice>
  void
  add_friction(const Tensor<1, dim>  &jump,
               const PointState<dim> &old,
               PointState<dim>       &trial,
               Response<dim>         &response,
               Choice                &choice) const;

  Branch
  contact(const double dn) const
  {
    if constexpr (internal::HasOwnContact<Law>::value)
      return bond.contact(dn);
    else
      return {contact_stiffness * dn, contact_stiffness, 0.5 * contact_stiffness * dn * dn};
  }

  Law    bond;
  double friction              = 0.;
  double stick_stiffness       = 0.;
  double contact_stiffness     = 0.;
  bool   pressure_of_last_step = false;
};

template <class Law>
void
ContactLayer<Law>::set_up(const ContactParameters &contact)
{
  const double k0       = bond.figures().initial_normal_stiffness;
  friction              = std::tan(contact.friction_angle * M_PI / 180.);
  stick_stiffness       = contact.stick_factor * k0;
  contact_stiffness     = contact.compression_factor * k0;
  pressure_of_last_step = contact.pressure_of_last_step;

  this->inputs                           = bond.nominal_inputs();
  this->inputs.friction_angle            = contact.friction_angle;
  this->law_figures                      = bond.figures();
  this->law_figures.friction_coefficient = friction;
}

template <class Law>
template <class Choice>
inline void
ContactLayer<Law>::respond(const Tensor<1, dim>  &jump,
                           const PointState<dim> &old,
                           PointState<dim>       &trial,
                           Response<dim>         &response,
                           Choice                &choice) const
{
  trial    = old;
  response = Response<dim>();
  // The contact branch first, straight into the response (the bond adds to it): friction
  // waits for it, it does not wait for the bond, and it is not kept aside across the bond
  // (the law throughput benchmark: 1-4 %, every case).
  const double dn          = jump[0];
  const auto   put_contact = [&] {
    const Branch closed    = contact(dn);
    response.traction[0]   = closed.traction;
    response.tangent[0][0] = closed.stiffness;
    response.stored_energy = closed.energy;
  };
  if (dn < 0.)
    put_contact();

  if (!old.broken)
    {
      BondOutcome outcome;
      if constexpr (internal::TellsKinks<Law>::value)
        outcome = bond.intact_response(jump, old.internal, trial.internal, response, choice);
      else
        outcome = bond.intact_response(jump, old.internal, trial.internal, response);
      trial.dissipation_cohesive = outcome.dissipation;
      if (outcome.breaks)
        {
          trial.broken             = true;
          response.traction        = Tensor<1, dim>();
          response.tangent         = Tensor<2, dim>();
          response.stored_energy   = 0.;
          response.damage          = 1.;
          response.opening_softens = false;
          if (dn < 0.)
            put_contact();
        }
    }
  else
    response.damage = 1.;

  // One copy of the friction code per pressure rule, so that the default one carries no
  // test of it (the law throughput benchmark: 2-4 % in the compression+friction cases).
  if (friction > 0.)
    {
      if (pressure_of_last_step)
        add_friction<true>(jump, old, trial, response, choice);
      else
        add_friction<false>(jump, old, trial, response, choice);
    }
}

template <class Law>
template <bool lagged, class Choice>
void
ContactLayer<Law>::add_friction(const Tensor<1, dim>  &jump,
                                const PointState<dim> &old,
                                PointState<dim>       &trial,
                                Response<dim>         &response,
                                Choice                &choice) const
{
  Tensor<1, dim> slip   = jump;
  slip[0]               = 0.;
  const double pressure = std::max(-response.traction[0], 0.);
  const double bound    = friction * (lagged ? old.contact_pressure : pressure);
  if constexpr (lagged)
    trial.contact_pressure = pressure;
  Tensor<1, dim> trial_stress = stick_stiffness * (slip - old.friction_slip);
  trial_stress[0]             = 0.;
  const double norm           = dim == 2 ? std::abs(trial_stress[dim - 1]) : trial_stress.norm();
  if (bound > 0. && !choice(Kink::sliding, !(norm <= bound)))
    {
      response.traction += trial_stress;
      for (unsigned int i = 1; i < dim; ++i)
        response.tangent[i][i] += stick_stiffness;
      response.stored_energy += 0.5 * norm * norm / stick_stiffness;
    }
  else if (Choice::holds && bound > 0. && norm < 0.5 * bound)
    {
      // Held sliding deep inside the cone: bound t / |t| would turn over where the trial
      // stress t passes zero, a jump Newton holding it cannot cross (the direct shear box
      // held from its first iteration never converged); continued by bound t / (bound / 2)
      // below |t| = bound / 2, it passes zero. Never kept: the jump selects sticking here.
      response.traction += 2. * trial_stress;
      for (unsigned int i = 1; i < dim; ++i)
        response.tangent[i][i] += 2. * stick_stiffness;
      response.stored_energy += 2. * norm * norm / stick_stiffness;
    }
  else if (bound > 0.)
    {
      // In 2D the direction is a sign and the projection bound k / |t| (I - d d) vanishes:
      // no division.
      Tensor<1, dim> direction;
      if constexpr (dim == 2)
        direction[1] = std::copysign(1., trial_stress[1]);
      else
        direction = trial_stress / norm;
      // d bound / d jump = -friction d T_n / d jump, before friction adds to the tangent
      // (0 with the last step's pressure).
      const Tensor<1, dim> normal_row = response.tangent[0];
      response.traction += bound * direction;
      if constexpr (!lagged)
        for (unsigned int i = 1; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            response.tangent[i][j] -= friction * normal_row[j] * direction[i];
      if constexpr (dim > 2)
        {
          const double ratio = bound * stick_stiffness / norm;
          for (unsigned int i = 1; i < dim; ++i)
            for (unsigned int j = 1; j < dim; ++j)
              response.tangent[i][j] += ratio * ((i == j ? 1. : 0.) - direction[i] * direction[j]);
        }
      trial.friction_slip = slip - (bound / stick_stiffness) * direction;
      trial.dissipation_friction += bound * (norm - bound) / stick_stiffness;
      response.stored_energy += 0.5 * bound * bound / stick_stiffness;
    }
  else
    trial.friction_slip = slip;
  trial.friction_slip[0] = 0.;
}

namespace internal
{
template <class Law> struct Registrar
{
  Registrar(const char *name, const char *subsection, const char *description)
  {
    using Layered = ContactLayer<Law>;
    register_cohesive_law<Law::dimension>(name,
                                          subsection,
                                          description,
                                          &Layered::declare_parameters,
                                          [](dealii::ParameterHandler &prm, const std::string &path)
                                              -> std::unique_ptr<CohesiveLaw<Law::dimension>> {
                                            auto law = std::make_unique<Layered>();
                                            law->parse_parameters(prm, path);
                                            return law;
                                          });
  }
};
} // namespace internal
} // namespace ljcz::CohesiveLaws

/**
 * Register a bond law class template (instantiated for dim = 2 and 3) under a name, with its
 * entries in `subsection Cohesive law/<subsection>`; the registry puts it under the contact
 * layer. Works from any translation unit linked into the program (a user's own file too):
 * registration happens during static initialisation.
 */
#define LJCZ_REGISTER_COHESIVE_LAW(classname, name, subsection, description)                       \
  namespace                                                                                        \
  {                                                                                                \
  const ::ljcz::CohesiveLaws::internal::Registrar<classname<2>>                                    \
      ljcz_registrar_##classname##_2(name, subsection, description);                               \
  const ::ljcz::CohesiveLaws::internal::Registrar<classname<3>>                                    \
      ljcz_registrar_##classname##_3(name, subsection, description);                               \
  }

#endif
