#include <ljcz/base/binary_archive.h>
#include <ljcz/base/parameter_checks.h>
#include <ljcz/mesh/gmsh_file.h>
#include <ljcz/mesh/mesh_source.h>
#include <ljcz/scenes/fracture_plane.h>
#include <ljcz/scenes/mesh_scene.h>

#include <deal.II/base/mpi.h>

#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace ljcz::Scenes
{
namespace
{
/// What the scene keeps of the states it passes: the process zone at the peak, where the
/// first point passed its peak traction, and the force and displacement of every recorded
/// step (for the effective Young's modulus).
template <int dim> struct CrackRecord
{
  double                             process_zone_at_peak = 0.;
  bool                               started              = false;
  dealii::Point<dim>                 start;
  std::vector<std::array<double, 2>> curve;

  /// Its members, for checkpoints (binary_archive.h).
  template <class Archive>
  void
  serialize(Archive &archive)
  {
    archive &process_zone_at_peak &started &start &curve;
  }

  std::string
  save() const
  {
    BinaryWriter writer;
    writer &*this;
    return writer.bytes();
  }

  void
  load(const std::string &bytes)
  {
    BinaryReader reader(bytes);
    reader &*this;
    AssertThrow(reader.at_end(),
                dealii::ExcMessage("a checkpoint has the crack record of another scene"));
  }
};

/**
 * The chord modulus of a recorded curve (force, displacement per step): the least-squares
 * slope of stress |F| / area on strain |u| / gauge over the steps before the peak stress
 * whose stress is 10 % to 40 % of it. Not the first step's secant: an explicit run's first
 * steps are its velocity ramp, and faces that close stiffen the start (contact), so the
 * secant of one step depends on where it is taken. NaN with fewer than two such steps.
 */
double
chord_modulus(const std::vector<std::array<double, 2>> &curve,
              const double                              area,
              const double                              gauge)
{
  std::size_t peak = 0;
  for (std::size_t i = 0; i < curve.size(); ++i)
    if (std::abs(curve[i][0]) > std::abs(curve[peak][0]))
      peak = i;
  const double        top = curve.empty() ? 0. : std::abs(curve[peak][0]);
  std::vector<double> stress, strain;
  for (std::size_t i = 0; i < peak; ++i)
    if (std::abs(curve[i][0]) >= 0.1 * top && std::abs(curve[i][0]) <= 0.4 * top)
      {
        stress.push_back(std::abs(curve[i][0]) / area);
        strain.push_back(std::abs(curve[i][1]) / gauge);
      }
  if (stress.size() < 2)
    return std::numeric_limits<double>::quiet_NaN();
  const double n             = stress.size();
  const double mean_stress   = std::accumulate(stress.begin(), stress.end(), 0.) / n;
  const double mean_strain   = std::accumulate(strain.begin(), strain.end(), 0.) / n;
  double       covariance    = 0.;
  double       strain_spread = 0.;
  for (std::size_t i = 0; i < stress.size(); ++i)
    {
      covariance += (strain[i] - mean_strain) * (stress[i] - mean_stress);
      strain_spread += (strain[i] - mean_strain) * (strain[i] - mean_strain);
    }
  return strain_spread > 0. ? covariance / strain_spread : std::numeric_limits<double>::quiet_NaN();
}

/**
 * The fracture process zone (doc/meshes.md): the cohesive points past their peak traction
 * (damage > 0) and not broken. Its size is the sum of their weights: a length per unit
 * thickness in 2D, an area in 3D.
 */
template <int dim>
double
process_zone_size(const CohesiveInterface<dim> &interface, MPI_Comm communicator)
{
  double size = 0.;
  for (unsigned int p = 0; p < interface.n_points(); ++p)
    if (interface.point_damage()[p] > 0. && !interface.trial_states()[p].broken)
      size += interface.point_weights()[p];
  return dealii::Utilities::MPI::sum(size, communicator);
}

/// The most damaged point over all ranks (the lowest rank's on a tie), if any is damaged.
template <int dim>
bool
most_damaged_point(const CohesiveInterface<dim> &interface,
                   MPI_Comm                      communicator,
                   dealii::Point<dim>           &where)
{
  double       largest = 0.;
  unsigned int point   = dealii::numbers::invalid_unsigned_int;
  for (unsigned int p = 0; p < interface.n_points(); ++p)
    if (interface.point_damage()[p] > largest)
      {
        largest = interface.point_damage()[p];
        point   = p;
      }
  const double overall = dealii::Utilities::MPI::max(largest, communicator);
  if (!(overall > 0.))
    return false;
  const unsigned int rank  = dealii::Utilities::MPI::this_mpi_process(communicator);
  const unsigned int owner = dealii::Utilities::MPI::min(
      largest == overall ? rank : dealii::numbers::invalid_unsigned_int, communicator);
  for (unsigned int d = 0; d < dim; ++d)
    where[d] = dealii::Utilities::MPI::sum(
        rank == owner ? interface.point_locations()[point][d] : 0., communicator);
  return true;
}
} // namespace

void
MeshScene::declare_parameters(dealii::ParameterHandler &prm)
{
  SimulationParameters::declare_parameters(prm, "1e-6", "2e-5", false);
  MeshInputs::declare_parameters(prm);
}

MeshScene::MeshScene(dealii::ParameterHandler &prm)
{
  common.parse_parameters(prm, false);
  inputs.parse_parameters(prm);
  const std::string text = Meshes::read_mesh_source(
      inputs.file, inputs.element_size, "Mesh/File", "Mesh/Element size", MPI_COMM_WORLD);
  const Meshes::GmshFile file = Meshes::parse_gmsh(text, "Mesh/File", inputs.file);
  common.dimension            = file.dimension();
  check_entry(common.dimension == 2 || common.dimension == 3,
              "Mesh/File",
              inputs.file,
              "a mesh of surfaces (2D) or volumes (3D)");
  check_entry(inputs.specimen.loading_axis.empty() ||
                  inputs.specimen.loading_axis.size() == common.dimension,
              "Specimen/Loading axis",
              inputs.specimen.loading_axis_text,
              std::to_string(common.dimension) + " components for this " +
                  std::to_string(common.dimension) + "D mesh");
  if (common.dimension == 2)
    {
      mesh_2d   = std::make_unique<MeshModel<2>>(inputs, file, prm);
      runner_2d = std::make_unique<Simulation<2>>(common, prm);
    }
  else
    {
      mesh_3d   = std::make_unique<MeshModel<3>>(inputs, file, prm);
      runner_3d = std::make_unique<Simulation<3>>(common, prm);
    }
}

bool
MeshScene::run()
{
  return runner_2d ? run_in(*runner_2d, *mesh_2d) : run_in(*runner_3d, *mesh_3d);
}

template <int dim>
bool
MeshScene::run_in(Simulation<dim> &runner, const MeshModel<dim> &mesh)
{
  DGModel<dim> &dg = runner.model();
  dg.set_mesh(mesh.mesh());

  ModelDescription<dim> description = mesh.description();
  auto                  record      = std::make_shared<CrackRecord<dim>>();
  description.after_step =
      [&dg, record](const bool new_peak, const double force, const double displacement) {
        const CohesiveInterface<dim> &interface = dg.interface();
        record->curve.push_back({{force, displacement}});
        if (new_peak)
          record->process_zone_at_peak = process_zone_size(interface, dg.communicator());
        if (!record->started)
          record->started = most_damaged_point(interface, dg.communicator(), record->start);
      };
  description.save_after_step = [record]() { return record->save(); };
  description.load_after_step = [record](const std::string &bytes) { record->load(bytes); };

  const auto figures = [this, record](const RunResults<dim> &results, JsonObject &json) {
    std::vector<std::tuple<std::string, double, std::string>> values = {
        {"peak_force", results.peak_force, "N"},
        {"displacement_at_peak", results.displacement_at_peak, "m"}};
    const MeshInputs::Specimen &specimen = inputs.specimen;
    if (specimen.loaded_area > 0.)
      values.emplace_back("peak_stress", results.peak_force / specimen.loaded_area, "Pa");
    if (specimen.gauge_length > 0.)
      values.emplace_back(
          "strain_at_peak", std::abs(results.displacement_at_peak) / specimen.gauge_length, "-");
    if (specimen.loaded_area > 0. && specimen.gauge_length > 0.)
      if (const double modulus =
              chord_modulus(record->curve, specimen.loaded_area, specimen.gauge_length);
          std::isfinite(modulus))
        values.emplace_back("effective_youngs_modulus", modulus, "Pa");
    std::optional<FracturePlane> plane;
    if (!specimen.loading_axis.empty())
      {
        dealii::Tensor<1, dim> axis;
        for (unsigned int d = 0; d < dim; ++d)
          axis[d] = specimen.loading_axis[d];
        plane = fit_fracture_plane(results.model.interface(), axis, results.model.communicator());
        if (plane->area > 0.)
          values.emplace_back("fracture_plane_angle", plane->angle, "degrees");
      }
    if (results.model.interface().totals(results.model.communicator()).area > 0.)
      {
        // In 2D a length (the zone's area per the thickness), in 3D an area.
        values.emplace_back(dim == 2 ? "fpz_length_at_peak" : "fpz_area_at_peak",
                            record->process_zone_at_peak,
                            dim == 2 ? "m" : "m^2");
        values.emplace_back("dissipation_cohesive", results.final_state.dissipation_cohesive, "J");
      }
    // Each figure against the experiment under its own name, against the paper as
    // <name>_vs_paper (as the built-in scenes do).
    for (const auto &[name, value, unit] : values)
      {
        const auto reference = [&, name = name](const MeshInputs::References &source) {
          for (const auto &[figure, number] : source.values)
            if (figure == name)
              return number;
          return std::numeric_limits<double>::quiet_NaN();
        };
        bool plain = true;
        for (const MeshInputs::References &source : inputs.references)
          if (source.suffix.empty() && std::isfinite(reference(source)))
            {
              json.add_figure(name, value, unit, reference(source), source.name);
              plain = false;
            }
        if (plain)
          json.add_figure(name, value, unit);
        for (const MeshInputs::References &source : inputs.references)
          if (!source.suffix.empty() && std::isfinite(reference(source)))
            json.add_figure(name + source.suffix, value, unit, reference(source), source.name);
      }
    if (plane && plane->area > 0.)
      json.add_figure("fracture_plane_thickness", plane->thickness, "m");
    json.add_figure("crack_ratio", results.final_state.crack_ratio, "-");
    if (record->started)
      for (unsigned int d = 0; d < dim; ++d)
        json.add_figure(std::string("crack_start_") + "xyz"[d], record -> start[d], "m");
  };
  return runner.run("mesh", description, mesh.stages(), figures);
}

LJCZ_REGISTER_SCENE(MeshScene,
                    "mesh",
                    "any gmsh mesh: cohesive interfaces, materials, boundary conditions and load "
                    "stages by physical name, all in the prm file (doc/meshes.md)")
} // namespace ljcz::Scenes
