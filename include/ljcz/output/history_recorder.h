#ifndef ljcz_output_history_recorder_h
#define ljcz_output_history_recorder_h

#include <ljcz/base/csv_writer.h>
#include <ljcz/solver/state_figures.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>

#include <memory>
#include <string>
#include <vector>

namespace ljcz
{
/// One converged step as history.csv and the progress line show it.
struct HistoryRow
{
  unsigned int step       = 0;
  double       time       = 0.;
  unsigned int iterations = 0;
  double       residual   = 0.;
  double       wall       = 0.;
  StateFigures figures;
  /// Per load factor: its value and its conjugate as the columns show them.
  std::vector<double> load_columns;
  /// The model's measures.
  std::vector<double> measures;
  /// The solver's own columns, after the measures.
  std::vector<double> extras;
};

/**
 * history.csv (doc/outputs.md) and the progress line of every converged step. The
 * fixed columns come first, then per load factor two columns named by the scene
 * ("<name>_displacement", "<name>_force" for a displacement load, "<name>_traction",
 * "<name>_displacement" for a traction), then the measures, then the solver's own columns
 * (the explicit solver's kinetic and damping energy, the quasi-static one's dashpot work).
 * Rank 0 writes; a row of zeros stands for the unloaded start.
 */
class HistoryRecorder
{
public:
  struct LoadColumn
  {
    std::string name;
    bool        displacement_load;
  };

  HistoryRecorder(const std::string              &file,
                  const std::vector<LoadColumn>  &loads,
                  const std::vector<std::string> &measures,
                  MPI_Comm                        communicator,
                  dealii::ConditionalOStream     &out,
                  const std::vector<std::string> &extras = {});

  /// Write the row and print the progress line.
  void
  record(const HistoryRow &row);

  /// Write the row only (a solver that prints its own progress).
  void
  write(const HistoryRow &row);

  /// The rows written so far (checkpoints): saved from the file, or written back to it
  /// in place of what it holds. Rank 0's alone, the others keep an empty text.
  template <class Archive>
  void
  serialize(Archive &archive)
  {
    std::string text = csv && !Archive::loading ? csv->contents() : std::string();
    archive &text;
    if (csv && Archive::loading)
      csv->replace_contents(text);
  }

private:
  std::unique_ptr<CsvWriter>  csv;
  dealii::ConditionalOStream &out;
};

/// The history columns of a model's load factors, named by its scene.
template <class Model>
std::vector<HistoryRecorder::LoadColumn>
history_load_columns(const Model &model)
{
  const auto                              &description = model.description();
  std::vector<HistoryRecorder::LoadColumn> columns;
  for (unsigned int k = 0; k < description.n_loads; ++k)
    columns.push_back({k < description.load_names.size() ? description.load_names[k]
                                                         : "load_" + std::to_string(k),
                       model.is_displacement_load(k)});
  return columns;
}

/// The history columns of a model's measures.
template <class Model>
std::vector<std::string>
history_measure_names(const Model &model)
{
  std::vector<std::string> names;
  for (const auto &measure : model.description().measures)
    names.push_back(measure.name);
  return names;
}
} // namespace ljcz

#endif
