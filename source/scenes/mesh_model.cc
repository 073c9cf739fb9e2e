#include <ljcz/base/parameter_checks.h>
#include <ljcz/scenes/mesh_model.h>

#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>

namespace ljcz::Scenes
{
namespace
{
/// A face by its vertices' coordinates, sorted: the same on the serial mesh and on every
/// partition of the distributed one (coordinates are copied exactly, numbers are not).
template <int dim> using FaceKey = std::vector<dealii::Point<dim>>;

template <int dim>
bool
point_less(const dealii::Point<dim> &a, const dealii::Point<dim> &b)
{
  for (unsigned int d = 0; d < dim; ++d)
    if (a[d] != b[d])
      return a[d] < b[d];
  return false;
}

template <int dim> struct KeyLess
{
  bool
  operator()(const FaceKey<dim> &a, const FaceKey<dim> &b) const
  {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), point_less<dim>);
  }
};

template <int dim, class FaceIterator>
FaceKey<dim>
key_of(const FaceIterator &face)
{
  FaceKey<dim> key;
  for (const unsigned int v : face->vertex_indices())
    key.push_back(face->vertex(v));
  std::sort(key.begin(), key.end(), point_less<dim>);
  return key;
}

/// One item of Mesh/Cohesive interfaces, ready to be asked about a face.
template <int dim> struct InterfaceRule
{
  MeshInputs::Interface::Kind          kind;
  unsigned int                         law;
  std::set<FaceKey<dim>, KeyLess<dim>> faces;
  std::vector<bool>                    in_region; // per material id
};

std::string
prefixed(const std::string &prefix, const dealii::ExceptionBase &error)
{
  std::ostringstream text;
  error.print_info(text);
  std::string message = text.str();
  message.erase(0, message.find_first_not_of(" \n"));
  return prefix + "/" + message;
}
} // namespace

template <int dim>
MeshModel<dim>::MeshModel(const MeshInputs         &inputs,
                          const Meshes::GmshFile   &file,
                          dealii::ParameterHandler &prm)
    : inputs(inputs)
{
  groups          = Meshes::build_triangulation(file, triangulation, "Mesh/File", inputs.file);
  model.thickness = inputs.thickness;
  set_materials(prm);
  set_interfaces(prm);
  set_boundary_conditions();
  set_stages();
}

template <int dim>
const typename Meshes::PhysicalGroups<dim>::Group &
MeshModel<dim>::group(const std::string &name,
                      const std::string &entry,
                      const std::string &value) const
{
  const auto *found = groups.find(name);
  check_entry(found != nullptr,
              entry,
              value,
              "a physical name of " + inputs.file + " ('" + name + "' is not; it has " +
                  groups.describe() + ")");
  return *found;
}

template <int dim>
void
MeshModel<dim>::set_materials(dealii::ParameterHandler &prm)
{
  const std::vector<std::string>          slots = MeshInputs::material_slots();
  std::map<unsigned int, ElasticMaterial> of_slot;
  std::vector<unsigned int>               slot_of_material(groups.regions_of_material.size(), 0);
  for (const auto &item : inputs.materials)
    {
      const auto &region = group(item.region, "Mesh/Region materials", item.text);
      check_entry(region.dimension == dim,
                  "Mesh/Region materials",
                  item.text,
                  "a physical region ('" + item.region + "' is " +
                      groups.kind_with_article(region) + ")");
      if (of_slot.find(item.slot) == of_slot.end())
        {
          prm.enter_subsection(slots[item.slot - 1]);
          try
            {
              of_slot[item.slot].parse_parameters(prm);
            }
          catch (const dealii::ExceptionBase &error)
            {
              throw dealii::ExcMessage(prefixed(slots[item.slot - 1], error));
            }
          prm.leave_subsection();
        }
      const unsigned int region_index = &region - groups.groups.data();
      for (unsigned int m = 0; m < slot_of_material.size(); ++m)
        if (groups.material_in_region(m, region_index))
          {
            check_entry(slot_of_material[m] == 0 || slot_of_material[m] == item.slot,
                        "Mesh/Region materials",
                        item.text,
                        "one material per cell (cells of '" + item.region +
                            "' also belong to a region of another material)");
            slot_of_material[m] = item.slot;
          }
    }
  for (unsigned int m = 0; m < slot_of_material.size(); ++m)
    if (slot_of_material[m] > 0)
      model.materials[m] = of_slot[slot_of_material[m]];
}

template <int dim>
void
MeshModel<dim>::set_interfaces(dealii::ParameterHandler &prm)
{
  const std::string                    entry = "Mesh/Cohesive interfaces";
  const std::vector<std::string>       slots = MeshInputs::law_slots();
  std::map<unsigned int, unsigned int> law_of_slot; // slot -> index in law_of's numbering
  auto                                 rules = std::make_shared<std::vector<InterfaceRule<dim>>>();
  for (const MeshInputs::Interface &item : inputs.interfaces)
    {
      InterfaceRule<dim> rule;
      rule.kind = item.kind;
      if (item.law > 0 && law_of_slot.find(item.law) == law_of_slot.end())
        {
          prm.enter_subsection(slots[item.law - 1]);
          try
            {
              model.other_laws.push_back(CohesiveLaws::create_cohesive_law<dim>(prm));
            }
          catch (const dealii::ExceptionBase &error)
            {
              throw dealii::ExcMessage(prefixed(slots[item.law - 1], error));
            }
          prm.leave_subsection();
          law_of_slot[item.law] = model.other_laws.size();
        }
      rule.law = item.law > 0 ? law_of_slot[item.law] : 0;

      if (item.kind == MeshInputs::Interface::Kind::named)
        {
          const auto &faces = group(item.name, entry, item.text);
          check_entry(faces.dimension == dim - 1 && faces.n_boundary_faces == 0,
                      entry,
                      item.text,
                      "interior physical " + std::string(dim == 2 ? "lines" : "surfaces") + " ('" +
                          item.name + "' is " + groups.kind_with_article(faces) + ")");
          for (const auto &face : faces.faces)
            rule.faces.insert(key_of<dim>(face));
        }
      else if (item.kind == MeshInputs::Interface::Kind::all_in_region)
        {
          const auto &region = group(item.name, entry, item.text);
          check_entry(region.dimension == dim,
                      entry,
                      item.text,
                      "'all in <region>' with a physical region ('" + item.name + "' is " +
                          groups.kind_with_article(region) + ")");
          const unsigned int region_index = &region - groups.groups.data();
          for (unsigned int m = 0; m < groups.regions_of_material.size(); ++m)
            rule.in_region.push_back(groups.material_in_region(m, region_index));
        }
      rules->push_back(std::move(rule));
    }

  // The first rule a face matches decides (its law); none: a bonded face.
  const auto matching = [rules](const auto        &cell,
                                const unsigned int f) -> const InterfaceRule<dim> * {
    if (rules->empty())
      return nullptr;
    FaceKey<dim> key;
    for (const InterfaceRule<dim> &rule : *rules)
      switch (rule.kind)
        {
        case MeshInputs::Interface::Kind::all:
          return &rule;
        case MeshInputs::Interface::Kind::all_in_region:
          {
            const auto in = [&rule](const dealii::types::material_id id) {
              return id < rule.in_region.size() && rule.in_region[id];
            };
            if (in(cell->material_id()) && in(cell->neighbor(f)->material_id()))
              return &rule;
            break;
          }
        case MeshInputs::Interface::Kind::named:
          if (key.empty())
            key = key_of<dim>(cell->face(f));
          if (rule.faces.count(key) > 0)
            return &rule;
          break;
        }
    return nullptr;
  };
  model.is_cohesive = [matching](const auto &cell, const unsigned int f) {
    return matching(cell, f) != nullptr;
  };
  model.law_of = [matching](const auto &cell, const unsigned int f) {
    const InterfaceRule<dim> *rule = matching(cell, f);
    return rule != nullptr ? rule->law : 0u;
  };
}

template <int dim>
unsigned int
MeshModel<dim>::load_index(const std::string &name,
                           const bool         displacement,
                           const std::string &entry)
{
  auto      &names = model.load_names;
  const auto found = std::find(names.begin(), names.end(), name);
  if (found != names.end())
    {
      const unsigned int k = found - names.begin();
      check_entry(displacement_loads[k] == displacement,
                  entry,
                  name,
                  "a load that scales either displacements or tractions, not both");
      return k;
    }
  names.push_back(name);
  displacement_loads.push_back(displacement);
  model.n_loads = names.size();
  return names.size() - 1;
}

template <int dim>
void
MeshModel<dim>::set_boundary_conditions()
{
  // The stages' loads first, in their order: the first is the run's (history.csv
  // `displacement` and `force`), as in the built-in scenes.
  for (const MeshInputs::Stage &stage : inputs.stages)
    {
      bool named = false, traction = false;
      for (const MeshInputs::Boundary &boundary : inputs.boundaries)
        if ((boundary.load.empty() ? boundary.name : boundary.load) == stage.load)
          {
            named    = true;
            traction = boundary.type == "traction";
          }
      std::string loads;
      for (const MeshInputs::Boundary &boundary : inputs.boundaries)
        loads +=
            (loads.empty() ? "" : ", ") + (boundary.load.empty() ? boundary.name : boundary.load);
      check_entry(named,
                  stage.entry + "/Load",
                  stage.load,
                  "the Load of a boundary condition (they have: " +
                      (loads.empty() ? std::string("none") : loads) + ")");
      load_index(stage.load, !traction, stage.entry + "/Load");
    }

  const std::string axes = "xyz";
  for (unsigned int b = 0; b < inputs.boundaries.size(); ++b)
    {
      const MeshInputs::Boundary &boundary = inputs.boundaries[b];
      const std::string           entry    = boundary.entry;
      const auto                 &where    = group(boundary.name, entry + "/Name", boundary.name);
      const bool                  point    = where.dimension == 0;
      const std::string           face     = dim == 2 ? "line" : "surface";
      check_entry((where.dimension == dim - 1 && where.n_boundary_faces == where.faces.size()) ||
                      (point && boundary.type == "displacement"),
                  entry + "/Name",
                  boundary.name,
                  "a boundary " + face + (boundary.type == "displacement" ? " or a point" : "") +
                      " of this " + std::to_string(dim) + "D mesh ('" + boundary.name + "' is " +
                      groups.kind_with_article(where) + ")");

      // Value: one number per coordinate (all zero may be written short).
      const bool all_zero = std::all_of(
          boundary.value.begin(), boundary.value.end(), [](double v) { return v == 0.; });
      check_entry(boundary.value.size() == dim || all_zero,
                  entry + "/Value",
                  boundary.value_text,
                  std::to_string(dim) + " numbers (a " + std::to_string(dim) + "D mesh)");
      dealii::Tensor<1, dim> value;
      for (unsigned int d = 0; d < dim && d < boundary.value.size(); ++d)
        value[d] = boundary.value[d];

      std::array<bool, dim> components{};
      if (boundary.type == "displacement")
        {
          for (unsigned int d = dim; d < 3; ++d)
            check_entry(!boundary.components[d],
                        entry + "/Components",
                        boundary.components_text,
                        "components of a " + std::to_string(dim) + "D mesh (no " +
                            std::string(1, axes[d]) + ")");
          for (unsigned int d = 0; d < dim; ++d)
            {
              components[d] = boundary.components[d];
              if (!components[d])
                value[d] = 0.;
            }
          check_entry(std::any_of(components.begin(), components.end(), [](bool c) { return c; }),
                      entry + "/Components",
                      boundary.components_text,
                      "at least one component");
        }
      else if (boundary.type == "roller")
        {
          // The axis every face of the boundary is normal to.
          unsigned int axis = dim;
          for (const auto &f : where.faces)
            {
              dealii::Tensor<1, dim> normal;
              if constexpr (dim == 2)
                {
                  const dealii::Tensor<1, 2> t = f->vertex(1) - f->vertex(0);
                  normal[0]                    = -t[1];
                  normal[1]                    = t[0];
                }
              else
                normal = dealii::cross_product_3d(f->vertex(1) - f->vertex(0),
                                                  f->vertex(2) - f->vertex(0));
              unsigned int largest = 0;
              for (unsigned int d = 1; d < dim; ++d)
                if (std::abs(normal[d]) > std::abs(normal[largest]))
                  largest = d;
              const bool aligned = std::abs(normal[largest]) > (1. - 1e-9) * normal.norm();
              check_entry(aligned && (axis == dim || axis == largest),
                          entry + "/Type",
                          "roller",
                          "a boundary normal to x, y or z ('" + boundary.name + "' is not)");
              axis = largest;
            }
          components[axis] = true;
          value            = dealii::Tensor<1, dim>();
          value[axis]      = 1.;
        }
      else
        check_entry(value.norm() > 0.,
                    entry + "/Value",
                    boundary.value_text,
                    "a nonzero traction (Pa per unit load factor)");

      // A boundary held at zero whose reaction nobody asked for needs no load factor.
      const bool        traction = boundary.type == "traction";
      const std::string own      = boundary.load.empty() ? boundary.name : boundary.load;
      const auto       &names    = model.load_names;
      unsigned int      load     = 0;
      if (value.norm() > 0. || !boundary.load.empty() ||
          std::find(names.begin(), names.end(), own) != names.end())
        load = load_index(own, !traction, entry + "/Load");

      const dealii::types::boundary_id id = b + 1;
      for (const auto &f : where.faces)
        {
          check_entry(f->boundary_id() == 0 || f->boundary_id() == id,
                      entry + "/Name",
                      boundary.name,
                      "a boundary no other condition acts on (it shares faces with Boundary "
                      "condition " +
                          std::to_string(f->boundary_id()) + ")");
          f->set_boundary_id(id);
        }
      if (traction)
        {
          TractionCondition<dim> condition;
          condition.boundary_id = id;
          condition.traction    = value;
          condition.load        = load;
          model.tractions.push_back(condition);
        }
      else
        {
          DirichletCondition<dim> condition;
          condition.boundary_id  = id;
          condition.points       = where.points;
          condition.components   = components;
          condition.displacement = value;
          condition.load         = load;
          model.dirichlet.push_back(condition);
        }
    }
}

template <int dim>
void
MeshModel<dim>::set_stages()
{
  const auto &names = model.load_names;
  for (const MeshInputs::Stage &input : inputs.stages)
    {
      LoadStage stage;
      stage.name = input.name;
      stage.load = std::find(names.begin(), names.end(), input.load) - names.begin();
      bool moves = false;
      for (const auto &condition : model.dirichlet)
        moves |= condition.load == stage.load && condition.displacement.norm() > 0.;
      for (const auto &condition : model.tractions)
        moves |= condition.load == stage.load;
      check_entry(moves,
                  input.entry + "/Load",
                  input.load,
                  "a load that moves or loads a boundary (the Value of its boundary conditions "
                  "is zero)");
      stage.target            = input.target;
      stage.target_force      = input.target_force;
      stage.until_separation  = input.until_separation;
      stage.initial_increment = input.initial_increment;
      stage.maximum_increment = input.maximum_increment;
      if (!input.servo_load.empty())
        {
          const auto servo = std::find(names.begin(), names.end(), input.servo_load);
          check_entry(servo != names.end() && servo - names.begin() != int(stage.load) &&
                          displacement_loads[servo - names.begin()],
                      input.entry + "/Servo load",
                      input.servo_load,
                      "another displacement load of the boundary conditions");
          stage.servo_load  = servo - names.begin();
          stage.servo_force = input.servo_force;
        }
      load_stages.push_back(stage);
    }
}

template class MeshModel<2>;
template class MeshModel<3>;
} // namespace ljcz::Scenes
