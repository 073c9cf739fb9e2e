#include <ljcz/laws/cohesive_law.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>

namespace ljcz::CohesiveLaws
{
namespace
{
template <int dim> struct RegisteredLaw
{
  std::string     name;
  std::string     subsection;
  std::string     description;
  DeclareFunction declare_parameters;
  Factory<dim>    factory;
};

// Function-local statics: the registry exists before the first
// registration, whatever the order of static initialisation.
template <int dim>
std::vector<RegisteredLaw<dim>> &
registry()
{
  static std::vector<RegisteredLaw<dim>> laws;
  return laws;
}

template <int dim>
const std::vector<RegisteredLaw<dim>> &
sorted_registry()
{
  auto &laws = registry<dim>();
  std::sort(laws.begin(), laws.end(), [](const auto &a, const auto &b) { return a.name < b.name; });
  return laws;
}
} // namespace

template <int dim>
void
register_cohesive_law(const std::string    &name,
                      const std::string    &subsection,
                      const std::string    &description,
                      const DeclareFunction declare_parameters,
                      const Factory<dim>    factory)
{
  for (const auto &law : registry<dim>())
    {
      AssertThrow(law.name != name,
                  dealii::ExcMessage("cohesive law '" + name + "' is registered twice"));
      AssertThrow(law.subsection != subsection,
                  dealii::ExcMessage("cohesive laws '" + law.name + "' and '" + name +
                                     "' share the subsection '" + subsection + "'"));
    }
  registry<dim>().push_back({name, subsection, description, declare_parameters, factory});
}

std::string
registered_names()
{
  std::string names;
  for (const auto &law : sorted_registry<2>())
    names += (names.empty() ? "" : "|") + law.name;
  return names;
}

std::string
law_subsection(const std::string &name)
{
  for (const auto &law : registry<2>())
    if (law.name == name)
      return law.subsection;
  AssertThrow(false,
              dealii::ExcMessage("Cohesive law/Model = " + name + ": expected one of " +
                                 registered_names()));
  return "";
}

void
declare_parameters(dealii::ParameterHandler &prm)
{
  std::string documentation =
      "The traction-separation law of the cohesive faces, evaluated at every face quadrature "
      "point. Registered laws:";
  for (const auto &law : sorted_registry<2>())
    documentation += " '" + law.name + "': " + law.description;

  prm.enter_subsection("Cohesive law");
  prm.declare_entry(
      "Model", "lennard-jones", dealii::Patterns::Selection(registered_names()), documentation);
  for (const auto &law : sorted_registry<2>())
    {
      prm.enter_subsection(law.subsection);
      law.declare_parameters(prm);
      prm.leave_subsection();
    }
  prm.leave_subsection();
}

template <int dim>
std::unique_ptr<CohesiveLaw<dim>>
create_cohesive_law(dealii::ParameterHandler &prm)
{
  prm.enter_subsection("Cohesive law");
  const std::string name = prm.get("Model");
  for (const auto &law : registry<dim>())
    if (law.name == name)
      {
        prm.enter_subsection(law.subsection);
        auto created = law.factory(prm, "Cohesive law/" + law.subsection);
        prm.leave_subsection();
        prm.leave_subsection();
        return created;
      }
  prm.leave_subsection();
  AssertThrow(false,
              dealii::ExcMessage("Cohesive law/Model = " + name + ": expected one of " +
                                 registered_names()));
  return nullptr;
}

template void
register_cohesive_law<2>(
    const std::string &, const std::string &, const std::string &, DeclareFunction, Factory<2>);
template void
register_cohesive_law<3>(
    const std::string &, const std::string &, const std::string &, DeclareFunction, Factory<3>);
template std::unique_ptr<CohesiveLaw<2>>
create_cohesive_law<2>(dealii::ParameterHandler &);
template std::unique_ptr<CohesiveLaw<3>>
create_cohesive_law<3>(dealii::ParameterHandler &);
} // namespace ljcz::CohesiveLaws
