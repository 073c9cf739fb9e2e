/**
 * What every registered cohesive law must do, run over registered_names(): a new law is
 * tested by registering it. The small exponential law of exponential_test_law.h is
 * registered by this file, as a user's own file would register one, and is covered like
 * the shipped laws.
 *
 * Each law is created through the prm route with its default parameters, with a friction
 * angle of 30 degrees, and with that angle and the friction pressure of the last step, in 2D
 * and 3D (slips in oblique directions):
 *  1. registry round trip: declare -> print -> parse -> create gives the same constants,
 *     nominal inputs and figures; the friction angle set in the law's subsection arrives,
 *     one set in another law's subsection does not; an unregistered name is rejected;
 *  2. the consistent tangent against central finite differences at random states in every
 *     regime, reached by committed jumps: pre-peak, softening, unloading, compression, broken
 *     (open and in contact), friction stick and slip;
 *  3. no NaN or Inf for openings and slips from 1e-12 to 1e3 times the cut-offs, of both
 *     signs, from virgin, softened, friction-loaded and broken states;
 *  4. advances() tells loading beyond the history, breakage and sliding from unloading;
 *  5. energy: closed loops before the peaks (opening, slip, and opening then slip) return
 *     what they stored and dissipate nothing; loaded past the peak, unloaded and broken in
 *     pure Mode I (pure Mode II) a point dissipates the law's G_I (G_II), by its own account
 *     and by the path work minus what is stored at the end; the dissipation never decreases;
 *  6. friction slides at tan(phi) times the pressure of the evaluated state, or of the
 *     committed one under `Friction pressure = last step`;
 *  7. held sides (Newton's active set): evaluate_on_branches() without sides held, and
 *     with the sides it reports held, is evaluate() bit for bit and reports the same sides;
 *     held on the other side of every kink, the response is smooth there and its tangent
 *     passes check 2 (the other kinks: one-sided), so that Newton holding sides converges
 *     quadratically.
 */

#include <ljcz/laws/contact_layer.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include "exponential_test_law.h"
#include "law_probes.h"
#include "numerics.h"
#include "test_tools.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

using namespace ljcz;
using namespace ljcz::CohesiveLaws;
using dealii::Tensor;

LJCZ_REGISTER_COHESIVE_LAW(ExponentialLaw,
                           "exponential-test",
                           "Exponential test law",
                           "an exponential law registered by tests/law_conformance.cc.")

namespace
{
// ---------------------------------------------------------------------------------------
// Creating laws through the prm route.

std::string
law_text(const std::string &name, const std::string &entries)
{
  return "subsection Cohesive law\n  set Model = " + name + "\n  subsection " +
         law_subsection(name) + "\n" + entries + "  end\nend\n";
}

template <int dim>
std::unique_ptr<CohesiveLaw<dim>>
create(const std::string &text)
{
  dealii::ParameterHandler prm;
  CohesiveLaws::declare_parameters(prm);
  prm.parse_input_from_string(text);
  return create_cohesive_law<dim>(prm);
}

struct Variant
{
  std::string name, entries;
  double      friction_angle;
  bool        pressure_of_last_step;
};
const std::vector<Variant> variants = {
    {"default", "", 0., false},
    {"friction 30", "    set Friction angle = 30\n", 30., false},
    {"friction 30, last step's pressure",
     "    set Friction angle = 30\n    set Friction pressure = last step\n",
     30.,
     true}};

/// Portable uniform numbers from a fixed-seed mt19937_64.
struct Random
{
  std::mt19937_64 engine{20240917};
  double
  operator()(const double lo, const double hi)
  {
    const double u = double(engine() >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * u;
  }
};

template <int dim>
Tensor<1, dim>
tangent_direction(Random &random)
{
  Tensor<1, dim> u;
  if (dim == 2)
    u[1] = random(0., 1.) < 0.5 ? -1. : 1.;
  else
    {
      const double t = random(0., 2. * M_PI);
      u[1]           = std::cos(t);
      u[dim - 1]     = std::sin(t);
    }
  return u;
}

template <int dim>
Tensor<1, dim>
jump_of(const double dn, const Tensor<1, dim> &slip)
{
  Tensor<1, dim> jump = slip;
  jump[0]             = dn;
  return jump;
}

using test::evaluate;

/// The state after committing each jump of `path` in turn.
template <int dim>
PointState<dim>
committed_after(const CohesiveLaw<dim>            &law,
                const std::vector<Tensor<1, dim>> &path,
                PointState<dim>                    state = PointState<dim>())
{
  for (const Tensor<1, dim> &jump : path)
    {
      PointState<dim> trial;
      Response<dim>   response;
      law.evaluate(jump, state, trial, response);
      state = trial;
    }
  return state;
}

// ---------------------------------------------------------------------------------------
// 1. Registry round trip.

template <int dim>
bool
same_law(const CohesiveLaw<dim> &a, const CohesiveLaw<dim> &b)
{
  const auto           ca = a.constants(), cb = b.constants();
  bool                 same = ca == cb;
  const NominalInputs &ia = a.nominal_inputs(), &ib = b.nominal_inputs();
  same = same && ia.tensile_strength == ib.tensile_strength &&
         ia.mode_I_fracture_energy == ib.mode_I_fracture_energy &&
         ia.shear_strength == ib.shear_strength &&
         ia.mode_II_fracture_energy == ib.mode_II_fracture_energy &&
         ia.friction_angle == ib.friction_angle;
  const LawFigures &fa = a.figures(), &fb = b.figures();
  return same && fa.peak_traction == fb.peak_traction &&
         fa.initial_normal_stiffness == fb.initial_normal_stiffness &&
         fa.peak_opening == fb.peak_opening && fa.cutoff_opening == fb.cutoff_opening &&
         fa.peak_shear_traction == fb.peak_shear_traction && fa.peak_slip == fb.peak_slip &&
         fa.cutoff_slip == fb.cutoff_slip && fa.friction_coefficient == fb.friction_coefficient;
}

template <int dim>
void
check_registry(const std::vector<std::string> &names)
{
  for (const std::string &name : names)
    for (const Variant &variant : variants)
      {
        const std::string text = law_text(name, variant.entries);
        const auto        law  = create<dim>(text);

        // Declare -> print -> parse -> create: the printed file stands for the law.
        dealii::ParameterHandler prm;
        CohesiveLaws::declare_parameters(prm);
        prm.parse_input_from_string(text);
        std::ostringstream printed;
        prm.print_parameters(printed, dealii::ParameterHandler::PRM);
        const auto again = create<dim>(printed.str());
        CHECK_MSG(same_law<dim>(*law, *again), name + ", " + variant.name + ": round trip");

        const NominalInputs &in = law->nominal_inputs();
        const LawFigures    &f  = law->figures();
        CHECK_MSG(in.tensile_strength > 0. && in.mode_I_fracture_energy > 0. &&
                      in.shear_strength > 0. && in.mode_II_fracture_energy > 0.,
                  name + ": nominal inputs > 0");
        CHECK_MSG(f.peak_traction > 0. && f.initial_normal_stiffness > 0. &&
                      f.peak_shear_traction > 0.,
                  name + ": figures > 0");
        CHECK_MSG(0. < f.peak_opening && f.peak_opening < f.cutoff_opening && 0. < f.peak_slip &&
                      f.peak_slip < f.cutoff_slip,
                  name + ": peaks before the cut-offs");
        CHECK_REL(in.friction_angle, variant.friction_angle, 0.);
        CHECK_REL(f.friction_coefficient,
                  std::tan(variant.friction_angle * M_PI / 180.),
                  1e-15); // tan to round-off
        bool lists_friction = false;
        for (const auto &[key, value] : law->constants())
          {
            CHECK_MSG(std::isfinite(value), name + ": constant " + key + " finite");
            lists_friction |= key == "friction_coefficient" && value == f.friction_coefficient;
          }
        CHECK_MSG(lists_friction, name + ": constants() lists the friction coefficient");

        // An entry of another law's subsection does not reach this law.
        for (const std::string &other : names)
          if (other != name)
            {
              const auto unaffected = create<dim>("subsection Cohesive law\n  set Model = " + name +
                                                  "\n  subsection " + law_subsection(other) +
                                                  "\n    set Friction angle = 10\n  end\nend\n");
              CHECK_MSG(unaffected->nominal_inputs().friction_angle == 0.,
                        name + ": friction angle of '" + other + "' does not leak");
            }
      }

  // The default model is the LJ law (doc/outputs.md).
  CHECK(same_law<dim>(*create<dim>(""), *create<dim>(law_text("lennard-jones", ""))));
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

// ---------------------------------------------------------------------------------------
// 2. Tangent against finite differences.

template <int dim> struct Probe
{
  std::string     regime;
  PointState<dim> old;
  Tensor<1, dim>  jump;
};

/// Random states in every regime of a law, reached by committing jumps scaled by its figures.
template <int dim>
std::vector<Probe<dim>>
make_probes(const CohesiveLaw<dim> &law, Random &random, const unsigned int per_regime)
{
  const LawFigures       &F = law.figures();
  std::vector<Probe<dim>> probes;
  const auto              add =
      [&](const std::string &regime, const PointState<dim> &old, const Tensor<1, dim> &jump) {
        probes.push_back({regime, old, jump});
      };
  // A jump past the peak of one or both components, well inside the cut-offs.
  const auto softened = [&]() {
    const double   which = random(0., 3.);
    const double   dn    = which < 2. ? random(1.2 * F.peak_opening, 0.35 * F.cutoff_opening) : 0.;
    const double   s     = which > 1. ? random(1.2 * F.peak_slip, 0.35 * F.cutoff_slip) : 0.;
    Tensor<1, dim> slip  = s * tangent_direction<dim>(random);
    return jump_of<dim>(dn, slip);
  };
  const PointState<dim> virgin;
  const PointState<dim> broken =
      committed_after<dim>(law, {jump_of<dim>(2. * F.cutoff_opening, Tensor<1, dim>())});
  CHECK(broken.broken);

  for (unsigned int i = 0; i < per_regime; ++i)
    {
      const double mode = random(0., 3.); // pure opening, mixed, pure slip
      const double dn   = mode < 2. ? random(0.02, 0.9) * F.peak_opening : 0.;
      const double s    = mode > 1. ? random(0.02, 0.9) * F.peak_slip : 0.;
      add("pre-peak", virgin, jump_of<dim>(dn, s * tangent_direction<dim>(random)));
      // Opened and slipped before the peaks, then partly closed: below a history that the
      // Mohr-Coulomb strength factor still follows.
      const Tensor<1, dim> below =
          jump_of<dim>(random(0.3, 0.9) * F.peak_opening,
                       random(0.1, 0.9) * F.peak_slip * tangent_direction<dim>(random));
      add("pre-peak unloading", committed_after<dim>(law, {below}), random(0.1, 0.9) * below);

      const Tensor<1, dim>  kappa = softened();
      const PointState<dim> past  = committed_after<dim>(law, {kappa});
      add("softening", past, (1. + random(0.02, 0.3)) * kappa);
      add("unloading", past, random(0.1, 0.9) * kappa);

      const PointState<dim> start = random(0., 1.) < 0.5 ? virgin : past;
      add("compression",
          start,
          jump_of<dim>(-random(0.02, 3.) * F.peak_opening,
                       random(0., 0.9) * F.peak_slip * tangent_direction<dim>(random)));
      add("broken, open",
          broken,
          jump_of<dim>(random(0.02, 2.) * F.cutoff_opening,
                       random(0., 1.) * F.cutoff_slip * tangent_direction<dim>(random)));
      add("broken, contact",
          broken,
          jump_of<dim>(-random(0.02, 3.) * F.peak_opening,
                       random(0., 1.) * F.cutoff_slip * tangent_direction<dim>(random)));

      if (F.friction_coefficient > 0.)
        for (const bool stick : {true, false})
          {
            // Closed and slid (the commit puts the friction stress on its limit surface or
            // within), then moved by a fraction or a multiple of the elastic stick range.
            const PointState<dim> &base = random(0., 1.) < 0.5 ? virgin : broken;
            const Tensor<1, dim>   closed =
                jump_of<dim>(-random(0.1, 2.) * F.peak_opening,
                             random(0.1, 0.9) * F.peak_slip * tangent_direction<dim>(random));
            const PointState<dim> slid = committed_after<dim>(law, {closed}, base);
            const double          bound =
                F.friction_coefficient * std::abs(evaluate<dim>(law, closed, slid).traction[0]);
            // The stick range of the slip: default stick stiffness k0.
            const double   range = bound / F.initial_normal_stiffness;
            Tensor<1, dim> load  = closed - slid.friction_slip;
            load[0]              = 0.;
            // Stick: back towards the centre of the stick range, by 0.1 to 1.9 of its
            // radius, or from the centre by 0.1 to 0.9 of it (under the last step's pressure
            // the commit from a virgin state has no pressure to slide against, and leaves
            // no friction stress); slip: 2.5 to 5 radii in any direction.
            const Tensor<1, dim> move =
                !stick            ? random(2.5, 5.) * range * tangent_direction<dim>(random)
                : load.norm() > 0 ? -random(0.1, 1.9) * range * load / load.norm()
                                  : random(0.1, 0.9) * range * tangent_direction<dim>(random);
            add(stick ? "friction stick" : "friction slip", slid, closed + move);
          }
    }
  return probes;
}

struct TangentErrors
{
  std::map<std::string, double>       worst, worst_energy;
  std::map<std::string, unsigned int> checked, one_sided;
};

/**
 * The tangent against differences of the traction, column by column, with h = 1e-6 of the
 * jump (at least of the smaller peak length). Where the traction is smooth, central
 * differences Richardson-extrapolated ((4 D(h/2) - D(h)) / 3 removes the h^2 term, which
 * matters where the tangent itself is small: the LJ shear start, T_s ~ s^3, deep softening)
 * leave truncation ~ (h/L)^4 and round-off ~ eps |T| / (h |K|) ~ 1e-10 relative; 1e-6 is far
 * above both. At or within 2h of a kink (history, contact, breakage, the stick-slip limit)
 * central differences change with the step; there the law's tangent must be one of the two
 * one-sided slopes (second-order one-sided differences, truncation (h/L)^2 ~ 1e-12: the side
 * away from the kink is clean). Where the state dissipates nothing, the traction must also be
 * the gradient of the stored energy (smooth columns). With `other_sides`, the law is held on
 * the other side of every kink the probe meets (check 7).
 */
template <int dim>
void
check_tangent(const std::string      &name,
              const CohesiveLaw<dim> &law,
              Random                 &random,
              TangentErrors          &errors,
              const bool              other_sides = false)
{
  const LawFigures &F  = law.figures();
  const double      k0 = F.initial_normal_stiffness;
  for (const Probe<dim> &probe : make_probes<dim>(law, random, 30))
    {
      CHECK_FINITE(probe.jump.norm());
      const std::string key = name + " " + std::to_string(dim) + "D: " + probe.regime +
                              (other_sides ? ", other sides held" : "");
      PointState<dim> trial;
      Response<dim>   r;
      const Branches  held = law.evaluate_on_branches(probe.jump, probe.old, nullptr, trial, r) ^
                            (Kink::opening | Kink::slip | Kink::sliding);
      const auto respond =
          [&](const Tensor<1, dim> &jump, PointState<dim> &state, Response<dim> &response) {
            if (other_sides)
              law.evaluate_on_branches(jump, probe.old, &held, state, response);
            else
              law.evaluate(jump, probe.old, state, response);
          };
      respond(probe.jump, trial, r);
      const bool reversible = !other_sides &&
                              trial.dissipation_cohesive == probe.old.dissipation_cohesive &&
                              trial.dissipation_friction == probe.old.dissipation_friction &&
                              trial.broken == probe.old.broken;
      const double h = 1e-6 * std::max(std::min(F.peak_opening, F.peak_slip), probe.jump.norm());
      const double scale        = std::max(r.tangent.norm(), 1e-8 * k0);
      const double energy_scale = std::max(r.traction.norm(), 1e-8 * F.peak_traction);
      // Traction and stored energy at jump + t e_j.
      const auto at = [&](const unsigned int j, const double t) {
        Tensor<1, dim> jump = probe.jump;
        jump[j] += t;
        PointState<dim> unused;
        Response<dim>   moved;
        respond(jump, unused, moved);
        Tensor<1, dim + 1> values;
        for (unsigned int i = 0; i < dim; ++i)
          values[i] = moved.traction[i];
        values[dim] = moved.stored_energy;
        return values;
      };
      const auto largest = [](const Tensor<1, dim + 1> &a, const Tensor<1, dim + 1> &b) {
        double difference = 0.;
        for (unsigned int i = 0; i < dim; ++i)
          difference = std::max(difference, std::abs(a[i] - b[i]));
        return difference;
      };
      bool   one_sided = false;
      double error = 0., energy_error = 0.;
      for (unsigned int j = 0; j < dim; ++j)
        {
          const Tensor<1, dim + 1> centre = at(j, 0.), p1 = at(j, h), p2 = at(j, 2. * h),
                                   m1 = at(j, -h), m2 = at(j, -2. * h), ph = at(j, 0.5 * h),
                                   mh       = at(j, -0.5 * h);
          const Tensor<1, dim + 1> forward  = (4. * p1 - 3. * centre - p2) / (2. * h),
                                   backward = (3. * centre - 4. * m1 + m2) / (2. * h),
                                   central = (p1 - m1) / (2. * h), half = (ph - mh) / h;
          Tensor<1, dim + 1> column;
          for (unsigned int i = 0; i < dim; ++i)
            column[i] = r.tangent[i][j];
          if (largest(central, half) > 1e-7 * scale || largest(forward, backward) > 1e-6 * scale)
            {
              error = std::max(
                  error, std::min(largest(column, forward), largest(column, backward)) / scale);
              one_sided = true;
              continue;
            }
          const Tensor<1, dim + 1> extrapolated = (4. * half - central) / 3.;
          error = std::max(error, largest(column, extrapolated) / scale);
          energy_error =
              std::max(energy_error, std::abs(extrapolated[dim] - r.traction[j]) / energy_scale);
        }
      ++errors.checked[key];
      errors.one_sided[key] += one_sided ? 1 : 0;
      errors.worst[key] = std::max(errors.worst[key], error);
      if (!CHECK_LE(error, 1e-6))
        std::printf("    %s: jump (%g, %g, %g)\n",
                    key.c_str(),
                    probe.jump[0],
                    probe.jump[1],
                    probe.jump[dim - 1]);
      if (reversible)
        {
          errors.worst_energy[key] = std::max(errors.worst_energy[key], energy_error);
          if (!CHECK_LE(energy_error, 1e-6))
            std::printf("    %s: d(stored)/d(jump) != traction at jump (%g, %g, %g)\n",
                        key.c_str(),
                        probe.jump[0],
                        probe.jump[1],
                        probe.jump[dim - 1]);
        }
    }
}

/// Check 7, first part: no side held, or the sides reported held, is evaluate() bit for bit.
template <int dim>
void
check_sides_reported(const std::string &name, const CohesiveLaw<dim> &law, Random &random)
{
  const auto same = [](const PointState<dim> &a,
                       const Response<dim>   &ra,
                       const PointState<dim> &b,
                       const Response<dim>   &rb) {
    bool equal = a.internal == b.internal && a.broken == b.broken &&
                 a.dissipation_cohesive == b.dissipation_cohesive &&
                 a.dissipation_friction == b.dissipation_friction &&
                 a.contact_pressure == b.contact_pressure && a.friction_slip == b.friction_slip &&
                 ra.traction == rb.traction && ra.stored_energy == rb.stored_energy &&
                 ra.damage == rb.damage && ra.opening_softens == rb.opening_softens;
    for (unsigned int i = 0; i < dim; ++i)
      equal = equal && ra.tangent[i] == rb.tangent[i];
    return equal;
  };
  unsigned int differing = 0, probes = 0;
  for (const Probe<dim> &probe : make_probes<dim>(law, random, 10))
    {
      PointState<dim> natural, free, held;
      Response<dim>   r_natural, r_free, r_held;
      law.evaluate(probe.jump, probe.old, natural, r_natural);
      const Branches sides = law.evaluate_on_branches(probe.jump, probe.old, nullptr, free, r_free);
      const Branches again = law.evaluate_on_branches(probe.jump, probe.old, &sides, held, r_held);
      ++probes;
      if (!same(natural, r_natural, free, r_free) || !same(natural, r_natural, held, r_held) ||
          again != sides)
        {
          ++differing;
          std::printf("    %s %dD, %s: held sides differ from evaluate()\n",
                      name.c_str(),
                      dim,
                      probe.regime.c_str());
        }
    }
  CHECK_MSG(differing == 0, "held sides as reported give evaluate()'s response");
  CHECK(probes > 0);
}

// ---------------------------------------------------------------------------------------
// 3. No NaN or Inf.

std::vector<double>
magnitudes(const double scale)
{
  std::vector<double> values = {0., 5e-324, 1e-300, 1e-200};
  for (int k = -24; k <= 6; ++k) // 1e-12 .. 1e3 times the scale, half decades
    values.push_back(scale * std::pow(10., 0.5 * k));
  const unsigned int n = values.size();
  for (unsigned int i = 1; i < n; ++i)
    values.push_back(-values[i]);
  return values;
}

template <int dim>
bool
finite(const Response<dim> &r, const PointState<dim> &state)
{
  bool ok = std::isfinite(r.stored_energy) && std::isfinite(r.damage) &&
            std::isfinite(state.dissipation_cohesive) && std::isfinite(state.dissipation_friction);
  for (const double v : state.internal)
    ok = ok && std::isfinite(v);
  for (unsigned int i = 0; i < dim; ++i)
    {
      ok = ok && std::isfinite(r.traction[i]) && std::isfinite(state.friction_slip[i]);
      for (unsigned int j = 0; j < dim; ++j)
        ok = ok && std::isfinite(r.tangent[i][j]);
    }
  return ok;
}

template <int dim>
unsigned int
check_finite(const std::string &name, const CohesiveLaw<dim> &law)
{
  const LawFigures         &F        = law.figures();
  const std::vector<double> openings = magnitudes(F.cutoff_opening);
  const std::vector<double> slips    = magnitudes(F.cutoff_slip);
  const Tensor<1, dim>      along    = test::make_jump<dim>(0., 1., 0.6);

  const PointState<dim> softened = committed_after<dim>(
      law, {0.5 * F.cutoff_opening * test::make_jump<dim>(1., 0.) + 0.5 * F.cutoff_slip * along});
  const PointState<dim> sliding = committed_after<dim>(
      law, {jump_of<dim>(-F.peak_opening, 0.1 * F.cutoff_slip * along)}, softened);
  const PointState<dim> broken =
      committed_after<dim>(law, {jump_of<dim>(2. * F.cutoff_opening, Tensor<1, dim>())});
  const PointState<dim> broken_sliding = committed_after<dim>(
      law, {jump_of<dim>(-F.peak_opening, -0.3 * F.cutoff_slip * along)}, broken);
  const std::vector<std::pair<std::string, PointState<dim>>> starts = {
      {"virgin", PointState<dim>()},
      {"softened", softened},
      {"friction-loaded", sliding},
      {"broken", broken},
      {"broken, friction-loaded", broken_sliding}};

  unsigned int              evaluations = 0, non_finite = 0;
  const std::vector<double> angles =
      dim == 2 ? std::vector<double>{0.} : std::vector<double>{0., 0.6};
  for (const auto &[start_name, old] : starts)
    for (const double angle : angles)
      for (const double dn : openings)
        {
          PointState<dim> walk = old; // committed sweep along the slips at this opening
          for (const double s : slips)
            {
              const Tensor<1, dim> jump = test::make_jump<dim>(dn, s, angle);
              for (const bool sweep : {false, true})
                {
                  PointState<dim> trial;
                  Response<dim>   response;
                  law.evaluate(jump, sweep ? walk : old, trial, response);
                  ++evaluations;
                  if (!finite<dim>(response, trial) && ++non_finite <= 5)
                    CHECK_MSG(false,
                              name + ", " + start_name +
                                  test::format(": non-finite output at jump (%g, %g, %g)",
                                               jump[0],
                                               jump[1],
                                               jump[dim - 1]));
                  if (sweep)
                    walk = trial;
                }
            }
        }
  CHECK_MSG(non_finite == 0, name + test::format(": %u non-finite outputs", non_finite));
  return evaluations;
}

// ---------------------------------------------------------------------------------------
// 4. Energy.

/// The largest decrease of the reported dissipation between substeps of a walk along
/// `corners` (1000 per segment): it never decreases.
template <int dim>
double
largest_dissipation_decrease(const CohesiveLaw<dim>            &law,
                             const std::vector<Tensor<1, dim>> &corners)
{
  PointState<dim> walk, trial;
  Response<dim>   response;
  double          largest = 0.;
  for (unsigned int k = 0; k + 1 < corners.size(); ++k)
    for (unsigned int i = 1; i <= 1000; ++i)
      {
        law.evaluate(
            corners[k] + (i / 1000.) * (corners[k + 1] - corners[k]), walk, trial, response);
        largest = std::max(largest, walk.dissipation_cohesive - trial.dissipation_cohesive);
        walk    = trial;
      }
  return largest;
}

template <int dim>
void
check_energy(const std::string &name, const CohesiveLaw<dim> &law)
{
  const LawFigures    &F   = law.figures();
  const NominalInputs &in  = law.nominal_inputs();
  const Tensor<1, dim> n   = test::make_jump<dim>(1., 0.);
  const Tensor<1, dim> t   = test::make_jump<dim>(0., 1., 0.6);
  const double         G_I = in.mode_I_fracture_energy, G_II = in.mode_II_fracture_energy;
  const Tensor<1, dim> zero;

  // Closed loops before the peaks, in tension (friction idle): opening, slip, and opening
  // then slip (the opening is reached before the slip, so nothing irreversible happens).
  const double a = F.peak_opening, b = F.peak_slip;
  for (const auto &[what, loop] : std::vector<std::pair<std::string, std::vector<Tensor<1, dim>>>>{
           {"opening", {zero, 0.8 * a * n, zero, 0.5 * a * n, zero}},
           {"slip", {zero, 0.8 * b * t, zero, -0.5 * b * t, zero}},
           {"opening, then slip",
            {zero, 0.6 * a * n, 0.6 * a * n + 0.7 * b * t, 0.7 * b * t, zero}}})
    {
      const test::PathResult<dim> r = test::run_path<dim>(law, loop, G_I);
      std::printf("%-40s %dD loop (%s): work %.3e, dissipation %g, stored at the end %.3e J/m^2\n",
                  name.c_str(),
                  dim,
                  what.c_str(),
                  r.work,
                  r.state.dissipation_cohesive,
                  r.stored);
      CHECK_MSG(r.state.dissipation_cohesive == 0.,
                name + ": loop (" + what + ") dissipates nothing");
      // Forward and back integrals cancel to the quadrature tolerance; back at rest nothing is
      // stored.
      CHECK_LE(std::abs(r.work), 1e-9 * G_I);
      CHECK_LE(std::abs(r.stored), 1e-12 * G_I);
    }

  // Past the peak, back to rest, then to failure: everything adds up to the fracture energy.
  for (const auto &[what, direction, peak, cutoff, G] :
       std::vector<std::tuple<std::string, Tensor<1, dim>, double, double, double>>{
           {"Mode I", n, F.peak_opening, F.cutoff_opening, G_I},
           {"Mode II", t, F.peak_slip, F.cutoff_slip, G_II}})
    {
      const std::vector<Tensor<1, dim>> path = {
          zero, 3. * peak * direction, zero, 1.5 * cutoff * direction};
      const test::PathResult<dim> r = test::run_path<dim>(law, path, G);
      std::printf("%-40s %dD %s: dissipation/G - 1 = %9.2e, (work - stored)/G - 1 = %9.2e\n",
                  name.c_str(),
                  dim,
                  what.c_str(),
                  r.state.dissipation_cohesive / G - 1.,
                  (r.work - r.stored) / G - 1.);
      CHECK_MSG(r.state.broken, name + ": " + what + " breaks");
      CHECK_REL(r.state.dissipation_cohesive, G, 1e-6);
      CHECK_REL(r.work - r.stored, G, 1e-6); // quadrature error <= 4e-13 G
      // Round-off of the reported value ~1e-16 G.
      CHECK_LE(largest_dissipation_decrease(law, path), 1e-14 * G);
    }
}

/// Coulomb's bound: tan(phi) times the normal pressure of the state evaluated, or with
/// `Friction pressure = last step` of the committed one. A broken point (friction alone in
/// shear) is closed and committed, then pressed twice as far and slid far past any stick
/// range (1e3 times the slip that the bound of the deeper state takes at stiffness k0;
/// the default stick stiffness is k0): it slides at the bound, to round-off. The pressures
/// are those of the law's own normal response, which friction does not change.
template <int dim>
void
check_friction_pressure(const std::string      &name,
                        const CohesiveLaw<dim> &law,
                        const bool              pressure_of_last_step)
{
  const LawFigures &F = law.figures();
  if (!(F.friction_coefficient > 0.))
    return;
  const Tensor<1, dim>  t      = test::make_jump<dim>(0., 1.);
  const Tensor<1, dim>  closed = jump_of<dim>(-F.peak_opening, 0.1 * F.peak_slip * t);
  const PointState<dim> broken =
      committed_after<dim>(law, {jump_of<dim>(2. * F.cutoff_opening, Tensor<1, dim>())});
  const PointState<dim> committed   = committed_after<dim>(law, {closed}, broken);
  const double          p_committed = -evaluate<dim>(law, closed, broken).traction[0];
  const Tensor<1, dim>  deeper      = jump_of<dim>(-2. * F.peak_opening, 0.1 * F.peak_slip * t);
  const double          p_now       = -evaluate<dim>(law, deeper, committed).traction[0];
  CHECK_MSG(p_committed > 0. && p_now > 1.5 * p_committed, name + ": the pressures differ");
  const Tensor<1, dim> slid =
      deeper + 1e3 * F.friction_coefficient * p_now / F.initial_normal_stiffness * t;
  Tensor<1, dim> shear  = evaluate<dim>(law, slid, committed).traction;
  shear[0]              = 0.;
  const double expected = F.friction_coefficient * (pressure_of_last_step ? p_committed : p_now);
  CHECK_REL(shear.norm(), expected, 1e-12);
  std::printf("%s: sliding at %.6e Pa, bound %.6e Pa (pressure of the %s)\n",
              name.c_str(),
              shear.norm(),
              expected,
              pressure_of_last_step ? "committed state" : "state evaluated");
}

/// advances(): beyond the history, breakage and sliding are advances; elastic unloading is not.
template <int dim>
void
check_advances(const std::string      &name,
               const CohesiveLaw<dim> &law,
               const bool              pressure_of_last_step)
{
  const LawFigures     &F = law.figures();
  const Tensor<1, dim>  n = test::make_jump<dim>(1., 0.);
  const Tensor<1, dim>  t = test::make_jump<dim>(0., 1., 0.6);
  const PointState<dim> past =
      committed_after<dim>(law, {2. * F.peak_opening * n + 2. * F.peak_slip * t});
  const auto advances = [&](const Tensor<1, dim> &jump, const PointState<dim> &old) {
    PointState<dim> trial;
    Response<dim>   response;
    law.evaluate(jump, old, trial, response);
    return law.advances(old, trial);
  };
  CHECK_MSG(advances(0.5 * F.peak_opening * n, PointState<dim>()),
            name + ": virgin loading advances");
  CHECK_MSG(advances(3. * F.peak_opening * n + 2. * F.peak_slip * t, past),
            name + ": opening advances");
  CHECK_MSG(advances(2. * F.peak_opening * n + 3. * F.peak_slip * t, past),
            name + ": slip advances");
  CHECK_MSG(!advances(F.peak_opening * n + F.peak_slip * t, past), name + ": unloading does not");
  CHECK_MSG(!advances(2. * F.peak_opening * n + 2. * F.peak_slip * t, past),
            name + ": standing still does not");
  CHECK_MSG(advances(2. * F.cutoff_opening * n, past), name + ": breaking advances");
  const PointState<dim> broken = committed_after<dim>(law, {2. * F.cutoff_opening * n});
  CHECK_MSG(!advances(F.cutoff_opening * n + F.peak_slip * t, broken),
            name + ": broken and open does not");
  if (F.friction_coefficient > 0.)
    {
      const PointState<dim> closed = committed_after<dim>(law, {-F.peak_opening * n}, broken);
      CHECK_MSG(advances(-F.peak_opening * n + F.peak_slip * t, closed),
                name + ": broken, closed and sliding in friction advances");
      // Closing and sliding in one step: the committed (open) state has no pressure, so
      // with the last step's pressure there is no friction yet.
      CHECK_MSG(advances(-F.peak_opening * n + F.peak_slip * t, broken) != pressure_of_last_step,
                name + ": broken, closing and sliding in one step advances with the current "
                       "pressure only");
    }
}

template <int dim>
void
run_dimension(const std::vector<std::string> &names)
{
  check_registry<dim>(names);
  Random        random;
  TangentErrors errors;
  unsigned int  evaluations = 0;
  for (const std::string &name : names)
    for (const Variant &variant : variants)
      {
        const std::string label = name + ", " + variant.name;
        const auto        law   = create<dim>(law_text(name, variant.entries));
        check_tangent<dim>(label, *law, random, errors);
        check_tangent<dim>(label, *law, random, errors, true);
        check_sides_reported<dim>(label, *law, random);
        evaluations += check_finite<dim>(label, *law);
        check_energy<dim>(label, *law);
        check_advances<dim>(label, *law, variant.pressure_of_last_step);
        check_friction_pressure<dim>(label, *law, variant.pressure_of_last_step);
      }
  std::printf("%-52s %8s %9s %12s %12s\n",
              "tangent",
              "checked",
              "one-sided",
              "worst error",
              "energy grad.");
  unsigned int checked = 0;
  for (const auto &[key, count] : errors.checked)
    {
      const auto energy = errors.worst_energy.find(key);
      std::printf(
          "%-52s %8u %9u %12.3e %12s\n",
          key.c_str(),
          count,
          errors.one_sided[key],
          errors.worst[key],
          energy == errors.worst_energy.end() ? "-" : test::format("%.3e", energy->second).c_str());
      checked += count;
    }
  CHECK(checked >= 200 * 3 * 2);
  std::printf("%dD: %u states checked\n", dim, checked);
  std::printf("%dD: %u evaluations checked for NaN/Inf\n", dim, evaluations);
}

void
body()
{
  const std::vector<std::string> names =
      dealii::Utilities::split_string_list(registered_names(), '|');
  std::printf("registered laws: %s\n", registered_names().c_str());
  for (const char *expected : {"lennard-jones", "bilinear", "exponential-test"})
    CHECK_MSG(std::count(names.begin(), names.end(), expected) == 1,
              std::string(expected) + " registered once");
  run_dimension<2>(names);
  run_dimension<3>(names);
}
} // namespace

LJCZ_TEST_MAIN(body)
