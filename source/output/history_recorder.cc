#include <ljcz/base/number_text.h>
#include <ljcz/output/history_recorder.h>

#include <iomanip>
#include <sstream>

namespace ljcz
{
namespace
{
const std::vector<std::string> fixed_columns = {"step",
                                                "time",
                                                "load_factor",
                                                "displacement",
                                                "force",
                                                "crack_ratio",
                                                "work_external",
                                                "energy_elastic",
                                                "energy_interface",
                                                "dissipation_cohesive",
                                                "dissipation_friction",
                                                "newton_iterations",
                                                "wall_seconds"};
} // namespace

HistoryRecorder::HistoryRecorder(const std::string              &file,
                                 const std::vector<LoadColumn>  &loads,
                                 const std::vector<std::string> &measures,
                                 const MPI_Comm                  communicator,
                                 dealii::ConditionalOStream     &out,
                                 const std::vector<std::string> &extras)
    : out(out)
{
  std::vector<std::string> columns = fixed_columns;
  for (const LoadColumn &load : loads)
    if (load.displacement_load)
      columns.insert(columns.end(), {load.name + "_displacement", load.name + "_force"});
    else
      columns.insert(columns.end(), {load.name + "_traction", load.name + "_displacement"});
  columns.insert(columns.end(), measures.begin(), measures.end());
  columns.insert(columns.end(), extras.begin(), extras.end());
  if (dealii::Utilities::MPI::this_mpi_process(communicator) == 0)
    {
      csv = std::make_unique<CsvWriter>(file, columns);
      csv->write_row(std::vector<double>(columns.size(), 0.));
    }
}

void
HistoryRecorder::record(const HistoryRow &row)
{
  write(row);
  // Formatted apart, so that the fixed notation does not stick to the terminal stream.
  std::ostringstream line;
  line << "  step " << std::setw(4) << row.step << "  load " << std::setw(11)
       << scientific(row.figures.load_factor, 4) << "  it " << std::setw(2) << row.iterations
       << "  |R| " << scientific(row.residual, 2) << "  crack " << std::fixed
       << std::setprecision(3) << row.figures.crack_ratio << "  force "
       << scientific(row.figures.force, 4);
  out << line.str() << std::endl;
}

void
HistoryRecorder::write(const HistoryRow &row)
{
  if (csv)
    {
      const StateFigures &f      = row.figures;
      std::vector<double> values = {double(row.step),
                                    row.time,
                                    f.load_factor,
                                    f.displacement,
                                    f.force,
                                    f.crack_ratio,
                                    f.work_external,
                                    f.energy_elastic,
                                    f.energy_interface,
                                    f.dissipation_cohesive,
                                    f.dissipation_friction,
                                    double(row.iterations),
                                    row.wall};
      values.insert(values.end(), row.load_columns.begin(), row.load_columns.end());
      values.insert(values.end(), row.measures.begin(), row.measures.end());
      values.insert(values.end(), row.extras.begin(), row.extras.end());
      csv->write_row(values);
    }
}
} // namespace ljcz
