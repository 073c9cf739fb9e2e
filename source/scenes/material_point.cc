#include <ljcz/base/csv_writer.h>
#include <ljcz/base/json_writer.h>
#include <ljcz/base/parameter_checks.h>
#include <ljcz/output/output_directory.h>
#include <ljcz/scenes/material_point.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <fstream>
#include <sstream>

namespace ljcz::Scenes
{
void
MaterialPoint::declare_parameters(dealii::ParameterHandler &prm)
{
  CohesiveLaws::declare_parameters(prm);
  prm.enter_subsection("Material point");
  prm.declare_entry("Path",
                    "0,0; 1e-4,0",
                    dealii::Patterns::Anything(),
                    "Corners of the jump path: 'dn,ds' pairs separated by ';' [m] (opening, "
                    "slip). At least two points.");
  prm.declare_entry("Path file",
                    "",
                    dealii::Patterns::Anything(),
                    "Alternative to Path: a file with one 'dn,ds' pair per line [m]; lines "
                    "starting with '#' are comments. Empty = use Path.");
  prm.declare_entry("Substeps",
                    "100",
                    dealii::Patterns::Integer(1),
                    "Evaluations per path segment, equally spaced [-]; range >= 1.");
  prm.leave_subsection();
}

std::vector<dealii::Point<2>>
MaterialPoint::parse_path(const std::string &text, const std::string &entry)
{
  const std::string expected = "'dn,ds' pairs of numbers separated by ';', at least two";
  std::vector<dealii::Point<2>> points;
  for (const std::string &pair : dealii::Utilities::split_string_list(text, ';'))
    {
      const std::vector<std::string> values = dealii::Utilities::split_string_list(pair, ',');
      check_entry(values.size() == 2, entry, text, expected);
      dealii::Point<2> point;
      for (unsigned int i = 0; i < 2; ++i)
        {
          std::istringstream stream(values[i]);
          stream >> point[i];
          check_entry(
              !stream.fail() && stream.eof() && std::isfinite(point[i]), entry, text, expected);
        }
      points.push_back(point);
    }
  check_entry(points.size() >= 2, entry, text, expected);
  return points;
}

MaterialPoint::MaterialPoint(dealii::ParameterHandler &prm)
{
  output_directory = ljcz::output_directory(prm);
  law              = CohesiveLaws::create_cohesive_law<2>(prm);

  prm.enter_subsection("Material point");
  substeps                    = prm.get_integer("Substeps");
  const std::string path_file = prm.get("Path file");
  if (path_file.empty())
    path = parse_path(prm.get("Path"), "Material point/Path");
  else
    {
      std::ifstream file(path_file);
      check_entry(file.good(), "Material point/Path file", path_file, "a readable file");
      std::string line, joined;
      while (std::getline(file, line))
        if (!line.empty() && line[0] != '#')
          joined += (joined.empty() ? "" : ";") + line;
      path = parse_path(joined, "Material point/Path file");
    }
  prm.leave_subsection();
}

bool
MaterialPoint::run()
{
  prepare_output_directory(output_directory);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return true;

  CsvWriter table(output_directory + "/law.csv",
                  {"step",
                   "dn",
                   "ds",
                   "traction_n",
                   "traction_s",
                   "k_nn",
                   "k_ns",
                   "k_sn",
                   "k_ss",
                   "energy_stored",
                   "dissipation_cohesive",
                   "dissipation_friction",
                   "broken"});

  CohesiveLaws::PointState<2> committed, trial;
  CohesiveLaws::Response<2>   response;
  unsigned int                step     = 0;
  const auto                  evaluate = [&](const dealii::Point<2> &jump) {
    law->evaluate(jump, committed, trial, response);
    committed = trial;
    table.write_row({double(step++),
                     jump[0],
                     jump[1],
                     response.traction[0],
                     response.traction[1],
                     response.tangent[0][0],
                     response.tangent[0][1],
                     response.tangent[1][0],
                     response.tangent[1][1],
                     response.stored_energy,
                     committed.dissipation_cohesive,
                     committed.dissipation_friction,
                     committed.broken ? 1. : 0.});
  };

  evaluate(path.front());
  for (unsigned int segment = 0; segment + 1 < path.size(); ++segment)
    for (unsigned int k = 1; k <= substeps; ++k)
      {
        const double fraction = double(k) / substeps;
        evaluate(path[segment] + fraction * (path[segment + 1] - path[segment]));
      }

  JsonObject summary;
  summary.add("scene", "material point")
      .add("converged", true)
      .add("message", "path completed")
      .add("steps", step);
  for (const auto &[name, value] : law->constants())
    summary.add(name, value);
  summary.add("dissipation_cohesive", committed.dissipation_cohesive)
      .add("dissipation_friction", committed.dissipation_friction)
      .add("broken", committed.broken);
  write_json_file(output_directory + "/summary.json", summary);

  std::cout << "Material point: " << step << " evaluations; law.csv and summary.json written to "
            << output_directory << "/" << std::endl;
  return true;
}

LJCZ_REGISTER_SCENE(MaterialPoint,
                    "material point",
                    "drive one cohesive law along a prescribed (opening, slip) path, no mesh")
} // namespace ljcz::Scenes
