#ifndef ljcz_output_checkpoint_h
#define ljcz_output_checkpoint_h

#include <ljcz/model/dg_model.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <cstdint>
#include <functional>
#include <string>

namespace ljcz
{
/// subsection Checkpoint: when to write the state a run can continue from, and whether
/// this run continues from one.
struct CheckpointParameters
{
  /// Every this many steps (0: not by steps).
  unsigned int steps = 0;
  /// Every this many seconds of wall time (0: not by time).
  double seconds = 600.;
  bool   resume  = false;
  /// Not an entry: false for a run that cannot be resumed (a sample of a direct shear
  /// series), which then writes no checkpoint, a signal stopping it without one.
  bool resumable = true;

  static void
  declare_parameters(dealii::ParameterHandler &prm);

  void
  parse_parameters(dealii::ParameterHandler &prm);

  bool
  enabled() const
  {
    return steps > 0 || seconds > 0.;
  }
};

/// The entries that define the problem, one "Subsection/Entry = value" a line: every
/// entry but `Output directory` and those of subsection Checkpoint.
std::string
problem_entries(const dealii::ParameterHandler &prm);

/// A hash of what a rank's part of the problem is made of: the number of dofs, the
/// centres of its cells and the locations of its cohesive points, in their order. The
/// mesh is rebuilt from the prm on restart; equal fingerprints say it came out the same,
/// partition and numbering included.
template <int dim>
std::uint64_t
mesh_fingerprint(const DGModel<dim> &model);

/**
 * The checkpoints of a run, in `<Output directory>/checkpoints/` (doc/outputs.md):
 * `checkpoint-NNNNNN.RRRR`, one state per rank, and `checkpoint-NNNNNN.info` by rank 0,
 * written last: a checkpoint is complete when its info is there and every rank's file
 * has its length and checksum. Each file is written under a temporary name and renamed,
 * and the two newest checkpoints are kept, so a run killed while writing one still has
 * the one before. `parameters.prm` holds every entry of the run, so that `ljcz --resume
 * <Output directory>` needs no prm. All members are collective.
 */
class Checkpoints
{
public:
  /// For the run of `prm` writing into `output_directory`; a run that does not resume
  /// removes the checkpoints of an earlier one there.
  Checkpoints(const CheckpointParameters     &parameters,
              const dealii::ParameterHandler &prm,
              const std::string              &output_directory,
              MPI_Comm                        communicator);

  /// The output directory the checkpoints belong to.
  const std::string &
  output_directory() const
  {
    return output;
  }

  /// Is one due after `step` steps at `seconds` of wall time (rank 0's clock decides)?
  bool
  due(unsigned int step, double seconds) const;

  /// Write this rank's `state` as the next checkpoint, taken after `step` steps.
  void
  write(const std::string &state, unsigned int step, double seconds);

  /// This rank's state in the newest complete checkpoint. Throws, naming
  /// Checkpoint/Resume, when there is none, when it was written on another number of
  /// ranks or for a problem whose entries differ.
  std::string
  read_newest();

private:
  /// The numbers of the checkpoints whose info file exists, newest first.
  std::vector<unsigned int>
  listed() const;

  /// This rank's file of checkpoint `number` if its length and checksum hold.
  bool
  read_rank_file(unsigned int number, std::string &state) const;

  std::string
  file_name(unsigned int number, const std::string &suffix) const;

  CheckpointParameters parameters;
  std::string          output, directory;
  std::string          entries;
  MPI_Comm             communicator;
  unsigned int         rank, n_ranks;
  /// The number of the next checkpoint, and the step and time of the last one.
  unsigned int next         = 0;
  unsigned int last_step    = 0;
  double       last_seconds = 0.;
};

/**
 * Where a solver may stop (between its steps): a checkpoint of `state()` when one is due
 * after `step` steps at `seconds` of wall time or a stop signal came to any rank. The
 * stop message when a signal came ("stopped by SIGTERM <where>", and how to resume when a
 * checkpoint was written), else empty. `checkpoints` may be null (a run that cannot be
 * resumed): then only the signal is asked.
 */
std::string
checkpoint_or_stop(Checkpoints                        *checkpoints,
                   unsigned int                        step,
                   double                              seconds,
                   MPI_Comm                            communicator,
                   dealii::TimerOutput                &timers,
                   const std::function<std::string()> &state,
                   const std::string                  &where);
} // namespace ljcz

#endif
