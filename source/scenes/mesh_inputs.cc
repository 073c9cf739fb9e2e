#include <ljcz/base/parameter_checks.h>
#include <ljcz/laws/cohesive_law.h>
#include <ljcz/model/elastic_material.h>
#include <ljcz/scenes/mesh_inputs.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

namespace ljcz::Scenes
{
namespace
{
using namespace dealii;

std::string
trimmed(const std::string &text)
{
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos)
    return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

/// "spec" or "spec : slot", split at the last colon.
std::pair<std::string, std::string>
split_slot(const std::string &text)
{
  const auto colon = text.rfind(':');
  if (colon == std::string::npos)
    return {trimmed(text), ""};
  return {trimmed(text.substr(0, colon)), trimmed(text.substr(colon + 1))};
}

/// The index of `name` in `slots` plus one, 0 if it is none of them.
unsigned int
slot_number(const std::vector<std::string> &slots, const std::string &name)
{
  for (unsigned int k = 0; k < slots.size(); ++k)
    if (slots[k] == name)
      return k + 1;
  return 0;
}

std::string
joined(const std::vector<std::string> &names)
{
  std::string text;
  for (const std::string &name : names)
    text += (text.empty() ? "" : ", ") + name;
  return text;
}

const char *const figure_names[] = {"peak_force",
                                    "displacement_at_peak",
                                    "fpz_length_at_peak",
                                    "dissipation_cohesive",
                                    "peak_stress",
                                    "strain_at_peak",
                                    "effective_youngs_modulus",
                                    "fracture_plane_angle"};

void
declare_references(ParameterHandler &prm, const std::string &source)
{
  prm.declare_entry(source + " name",
                    "",
                    Patterns::Anything(),
                    "How summary.json names this source of reference figures (e.g. "
                    "'experiment (Wei et al.)').");
  prm.declare_entry(source,
                    "",
                    Patterns::Anything(),
                    "Figures of this source, 'figure: value, ...' in SI units, for the figures "
                    "peak_force (N, per the thickness in 2D), displacement_at_peak (m), "
                    "fpz_length_at_peak (m), dissipation_cohesive (J) and, with subsection "
                    "Specimen, peak_stress (Pa), strain_at_peak (-), effective_youngs_modulus "
                    "(Pa) and fracture_plane_angle (degrees); each gets its relative error in "
                    "summary.json" +
                        std::string(source == "Paper" ? ", named <figure>_vs_paper." : "."));
}
} // namespace

std::vector<std::string>
MeshInputs::law_slots()
{
  return {"Interface law A", "Interface law B", "Interface law C"};
}

std::vector<std::string>
MeshInputs::material_slots()
{
  return {"Region material A", "Region material B", "Region material C"};
}

void
MeshInputs::declare_parameters(ParameterHandler &prm)
{
  prm.enter_subsection("Mesh");
  prm.declare_entry(
      "File",
      "",
      Patterns::Anything(),
      "The mesh: a gmsh .msh file (ASCII, format 2.2 or 4.1), or a .geo file that ljcz meshes by "
      "running gmsh (on the PATH). Its dimension (2D or 3D) is the run's. One cell type: "
      "quadrilaterals/hexahedra (FE_DGQ) or triangles/tetrahedra (FE_SimplexDGP), first order. "
      "Physical groups name the regions, the cohesive interfaces and the boundaries.");
  prm.declare_entry("Element size",
                    "0",
                    Patterns::Double(0.),
                    "For a .geo: passed to gmsh as '-setnumber element_size <value>' (the .geo "
                    "declares 'DefineConstant[ element_size = ... ];' and sizes its mesh by it); "
                    "0 = the .geo's own value [m]; range >= 0.");
  prm.declare_entry("Thickness",
                    "1",
                    Patterns::Double(),
                    "Out-of-plane thickness of a 2D mesh (plane strain): forces and energies are "
                    "per this thickness [m]; range > 0.");
  prm.declare_entry(
      "Cohesive interfaces",
      "",
      Patterns::Anything(),
      "Which interior faces carry the cohesive law, a comma-separated list of: the name of a "
      "physical line (2D) or surface (3D) inside the body; 'all' (every interior face); 'all "
      "in <region>' (every face between two cells of that physical region, e.g. a band around "
      "the expected crack path). Each may end with ': <law>', <law> one of 'Interface law "
      "A|B|C' (default: subsection Cohesive law); a face takes the law of the first item it "
      "matches. Every other interior face is bonded (SIPG). Empty = none.");
  prm.declare_entry("Region materials",
                    "",
                    Patterns::Anything(),
                    "Regions of a material of their own, 'region: Region material A|B|C, ...'; "
                    "cells of other regions are of subsection Elastic material.");
  prm.leave_subsection();

  for (const std::string &slot : law_slots())
    {
      prm.enter_subsection(slot);
      CohesiveLaws::declare_parameters(prm);
      prm.leave_subsection();
    }
  for (const std::string &slot : material_slots())
    {
      prm.enter_subsection(slot);
      ElasticMaterial::declare_parameters(prm);
      prm.leave_subsection();
    }

  for (unsigned int b = 1; b <= n_boundary_slots; ++b)
    {
      prm.enter_subsection("Boundary condition " + std::to_string(b));
      prm.declare_entry("Name",
                        "",
                        Patterns::Anything(),
                        "The physical group it acts on: a boundary line (2D) or surface (3D), or "
                        "a physical point (displacement only); empty = this slot is unused.");
      prm.declare_entry(
          "Type",
          "displacement",
          Patterns::Selection("displacement|roller|traction"),
          "'displacement': the Components are prescribed, Value x the load factor (held at "
          "zero when the factor is not driven: a support; a rigid platen is a boundary whose "
          "normal component is prescribed, a servo holds its force, see Stage). 'roller': the "
          "component normal to the boundary is held (the boundary must be normal to x, y or "
          "z). 'traction': a traction Value x the load factor.");
      prm.declare_entry("Components",
                        "x, y",
                        Patterns::Anything(),
                        "The prescribed displacement components ('x, y', 'y', 'x, y, z', ...); "
                        "Type displacement only.");
      prm.declare_entry(
          "Value",
          "0, 0",
          Patterns::List(Patterns::Double(), 0, 3),
          "Per unit load factor, one number per coordinate: the displacement (m; only the "
          "prescribed components count) or the traction (Pa). For a boundary held at zero it "
          "sets the direction its reaction is reported in (history.csv: <load>_force); all zero "
          "= not reported. Type roller: ignored (the reaction along the normal is reported).");
      prm.declare_entry("Load",
                        "",
                        Patterns::Anything(),
                        "The load factor that scales it, by name: boundaries that name the same "
                        "load move (or are loaded) together and report one force. Empty = a load "
                        "factor of its own called by Name. A Stage drives a load factor; the "
                        "others stay at their values (zero at the start).");
      prm.leave_subsection();
    }

  for (unsigned int s = 1; s <= n_stage_slots; ++s)
    {
      prm.enter_subsection("Stage " + std::to_string(s));
      prm.declare_entry("Load",
                        "",
                        Patterns::Anything(),
                        "The load factor this stage drives (a Load of the boundary conditions); "
                        "empty = no such stage. Stages run in order; Stage 1 must be set.");
      prm.declare_entry("Name", "", Patterns::Anything(), "Its name in messages; empty = Load.");
      prm.declare_entry("Target load factor",
                        "0.01",
                        Patterns::Double(),
                        "The stage ends when its load factor reaches this value [m for "
                        "displacements, Pa for tractions]; range != 0.");
      prm.declare_entry("Target force",
                        "",
                        Patterns::Anything(),
                        "Or when the force of its load reaches this value (N, per the thickness "
                        "in 2D; the last step is aimed by secants); empty = none.");
      prm.declare_entry(
          "Until separation", "true", Patterns::Bool(), "Or when every cohesive point is broken.");
      prm.declare_entry("Servo load",
                        "",
                        Patterns::Anything(),
                        "A servo: this other displacement load is adjusted during the stage so "
                        "that its force stays at Servo force (a rigid platen under a constant "
                        "force); empty = none.");
      prm.declare_entry("Servo force",
                        "0",
                        Patterns::Double(),
                        "The force the servo holds [N, per the thickness in 2D].");
      prm.declare_entry("Initial increment",
                        "0",
                        Patterns::Double(0.),
                        "First increment of this stage's load factor; 0 = Path following's.");
      prm.declare_entry("Maximum increment",
                        "0",
                        Patterns::Double(0.),
                        "Largest increment of this stage's load factor; 0 = Path following's.");
      prm.leave_subsection();
    }

  prm.enter_subsection("Specimen");
  prm.declare_entry("Loaded area",
                    "0",
                    Patterns::Double(0.),
                    "The area the force of summary.json's peak_force acts on, for peak_stress "
                    "(peak_force / area) and effective_youngs_modulus [m^2; in 2D the loaded "
                    "length times Mesh/Thickness, as the forces are]; 0 = no stresses; range >= 0.");
  prm.declare_entry("Gauge length",
                    "0",
                    Patterns::Double(0.),
                    "The length the displacement of the loaded stage is measured over, for "
                    "strain_at_peak (displacement_at_peak / length) and "
                    "effective_youngs_modulus (the chord modulus: least-squares slope of stress "
                    "on strain over the steps before the peak between 10 % and 40 % of it) [m]; "
                    "0 = no strains; range >= 0.");
  prm.declare_entry("Loading axis",
                    "",
                    Patterns::List(Patterns::Double(), 0, 3),
                    "Direction of the load, e.g. '0, 0, 1', for fracture_plane_angle: the angle "
                    "between the plane fitted (least squares, weighted by area) through the "
                    "cohesive points past their peak traction (broken or softening) and the "
                    "plane normal to this axis, 0 = across the axis, 90 = along it [degrees]; "
                    "also fracture_plane_thickness, the RMS distance of those points from the "
                    "plane [m]. Empty = no fracture plane.");
  prm.leave_subsection();

  prm.enter_subsection("Reference figures");
  declare_references(prm, "Experiment");
  declare_references(prm, "Paper");
  prm.leave_subsection();
}

void
MeshInputs::parse_parameters(ParameterHandler &prm)
{
  prm.enter_subsection("Mesh");
  file                           = prm.get("File");
  element_size                   = prm.get_double("Element size");
  thickness                      = prm.get_double("Thickness");
  const std::string cohesive     = prm.get("Cohesive interfaces");
  const std::string region_slots = prm.get("Region materials");
  prm.leave_subsection();
  check_entry(!file.empty(), "Mesh/File", "(empty)", "a mesh file (.msh or .geo)");
  check_entry(thickness > 0., "Mesh/Thickness", thickness, "> 0 (m)");

  const std::vector<std::string> laws = law_slots();
  for (const std::string &item : Utilities::split_string_list(cohesive))
    {
      const auto [spec, slot] = split_slot(item);
      Interface interface;
      interface.text = item;
      interface.law  = slot.empty() ? 0 : slot_number(laws, slot);
      check_entry(slot.empty() || interface.law > 0,
                  "Mesh/Cohesive interfaces",
                  item,
                  "'<interface>: <law>' with <law> one of " + joined(laws));
      if (spec == "all")
        interface.kind = Interface::Kind::all;
      else if (spec.rfind("all in ", 0) == 0)
        {
          interface.kind = Interface::Kind::all_in_region;
          interface.name = trimmed(spec.substr(7));
        }
      else
        interface.name = spec;
      check_entry(interface.kind == Interface::Kind::all || !interface.name.empty(),
                  "Mesh/Cohesive interfaces",
                  item,
                  "a physical name, 'all' or 'all in <region>'");
      interfaces.push_back(interface);
    }

  const std::vector<std::string> material_names = material_slots();
  for (const std::string &item : Utilities::split_string_list(region_slots))
    {
      const auto [region, slot] = split_slot(item);
      const unsigned int number = slot_number(material_names, slot);
      check_entry(!region.empty() && number > 0,
                  "Mesh/Region materials",
                  item,
                  "'<region>: <material>' with <material> one of " + joined(material_names));
      materials.push_back({region, number, item});
    }

  for (unsigned int b = 1; b <= n_boundary_slots; ++b)
    {
      Boundary boundary;
      boundary.entry = "Boundary condition " + std::to_string(b);
      prm.enter_subsection(boundary.entry);
      boundary.name            = prm.get("Name");
      boundary.type            = prm.get("Type");
      boundary.components_text = prm.get("Components");
      boundary.value_text      = prm.get("Value");
      boundary.load            = trimmed(prm.get("Load"));
      prm.leave_subsection();
      if (boundary.name.empty())
        continue;
      for (const std::string &value : Utilities::split_string_list(boundary.value_text))
        boundary.value.push_back(Utilities::string_to_double(value));
      if (boundary.type == "displacement")
        for (const std::string &component : Utilities::split_string_list(boundary.components_text))
          {
            const auto axis = std::string("xyz").find(component);
            check_entry(component.size() == 1 && axis != std::string::npos,
                        boundary.entry + "/Components",
                        boundary.components_text,
                        "a list of x, y, z");
            boundary.components[axis] = true;
          }
      boundaries.push_back(boundary);
    }

  for (unsigned int s = 1; s <= n_stage_slots; ++s)
    {
      Stage stage;
      stage.entry = "Stage " + std::to_string(s);
      prm.enter_subsection(stage.entry);
      stage.load              = trimmed(prm.get("Load"));
      stage.name              = prm.get("Name");
      stage.target            = prm.get_double("Target load factor");
      const std::string force = trimmed(prm.get("Target force"));
      stage.until_separation  = prm.get_bool("Until separation");
      stage.servo_load        = trimmed(prm.get("Servo load"));
      stage.servo_force       = prm.get_double("Servo force");
      stage.initial_increment = prm.get_double("Initial increment");
      stage.maximum_increment = prm.get_double("Maximum increment");
      prm.leave_subsection();
      if (stage.load.empty())
        continue;
      check_entry(stages.size() + 1 == s,
                  stage.entry + "/Load",
                  stage.load,
                  "an empty entry (Stage " + std::to_string(s - 1) + " is not set)");
      if (stage.name.empty())
        stage.name = stage.load;
      stage.target_force = std::numeric_limits<double>::quiet_NaN();
      if (!force.empty())
        {
          check_entry(Patterns::Double().match(force),
                      stage.entry + "/Target force",
                      force,
                      "a number (N) or empty");
          stage.target_force = Utilities::string_to_double(force);
        }
      check_entry(stage.target != 0., stage.entry + "/Target load factor", 0., "a value != 0");
      stages.push_back(stage);
    }
  check_entry(!stages.empty(), "Stage 1/Load", "(empty)", "the load factor the run drives");

  prm.enter_subsection("Reference figures");
  const std::vector<std::string> names(std::begin(figure_names), std::end(figure_names));
  for (const std::string source : {"Experiment", "Paper"})
    {
      References set;
      set.name                = prm.get(source + " name");
      set.suffix              = source == std::string("Paper") ? "_vs_paper" : "";
      const std::string entry = "Reference figures/" + source;
      for (const std::string &item : Utilities::split_string_list(prm.get(source)))
        {
          const auto        colon  = item.find(':');
          const std::string figure = trimmed(item.substr(0, colon));
          const std::string value =
              colon == std::string::npos ? "" : trimmed(item.substr(colon + 1));
          const bool known = std::find(names.begin(), names.end(), figure) != names.end();
          check_entry(known && Patterns::Double().match(value),
                      entry,
                      item,
                      "'figure: value' with figure one of " + joined(names));
          set.values.emplace_back(figure, Utilities::string_to_double(value));
        }
      if (!set.values.empty())
        references.push_back(set);
    }
  prm.leave_subsection();

  prm.enter_subsection("Specimen");
  specimen.loaded_area  = prm.get_double("Loaded area");
  specimen.gauge_length = prm.get_double("Gauge length");
  const std::string axis     = prm.get("Loading axis");
  specimen.loading_axis_text = axis;
  for (const std::string &component : Utilities::split_string_list(axis))
    specimen.loading_axis.push_back(Utilities::string_to_double(component));
  prm.leave_subsection();
  double length = 0.;
  for (const double component : specimen.loading_axis)
    length += component * component;
  check_entry(specimen.loading_axis.empty() ||
                  (specimen.loading_axis.size() >= 2 && length > 0.),
              "Specimen/Loading axis",
              axis,
              "empty, or 2 (2D) or 3 (3D) components, not all zero");
}
} // namespace ljcz::Scenes
