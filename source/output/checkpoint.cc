#include <ljcz/base/atomic_file.h>
#include <ljcz/base/stop_signal.h>
#include <ljcz/output/checkpoint.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

namespace ljcz
{
namespace
{
const char          magic[]    = "ljcz checkpoint\n";
const std::size_t   magic_size = sizeof(magic) - 1;
const std::uint32_t version    = 1;
/// On disk before they are renamed (AtomicFile): a checkpoint must survive a power cut.
const bool synced = true, binary = true;

/// FNV-1a, 64 bit: catches a truncated or damaged file, which is all it is for.
std::uint64_t
hash_bytes(const void *data, const std::size_t size, std::uint64_t hash = 14695981039346656037ull)
{
  const auto *bytes = static_cast<const unsigned char *>(data);
  for (std::size_t i = 0; i < size; ++i)
    hash = (hash ^ bytes[i]) * 1099511628211ull;
  return hash;
}

std::string
read_file(const std::string &path)
{
  std::ifstream file(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

/// The first line of `text` after "key ", empty if none starts so.
std::string
field(const std::string &text, const std::string &key)
{
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (line.compare(0, key.size() + 1, key + " ") == 0)
      return line.substr(key.size() + 1);
  return "";
}

const std::string entries_mark = "\nentries\n", end_mark = "end\n";

/// The entries of an info file: between its "entries" and its "end" line.
std::string
entries_of(const std::string &info)
{
  const std::size_t at = info.find(entries_mark);
  return at == std::string::npos
             ? ""
             : info.substr(at + entries_mark.size(),
                           info.size() - end_mark.size() - at - entries_mark.size());
}

/// Is an info file whole: of this version, and ending where it should?
bool
info_complete(const std::string &info)
{
  return field(info, "ljcz checkpoint") == std::to_string(version) &&
         !field(info, "ranks").empty() && info.find(entries_mark) != std::string::npos &&
         info.size() >= end_mark.size() &&
         info.compare(info.size() - end_mark.size(), end_mark.size(), end_mark) == 0;
}

/// The first entry that differs between two problem_entries() texts, as "name: a / b".
std::string
first_difference(const std::string &stored, const std::string &current)
{
  const auto split = [](const std::string &text) {
    std::vector<std::pair<std::string, std::string>> lines;
    std::istringstream                               in(text);
    for (std::string line; std::getline(in, line);)
      {
        const std::size_t at = line.find(" = ");
        lines.emplace_back(line.substr(0, at), at == std::string::npos ? "" : line.substr(at + 3));
      }
    return lines;
  };
  const auto a = split(stored), b = split(current);
  for (const auto &[name, value] : b)
    {
      const auto match = std::find_if(
          a.begin(), a.end(), [&, name = name](const auto &line) { return line.first == name; });
      if (match == a.end())
        return name + " (not in the checkpoint's problem)";
      if (match->second != value)
        return name + " = " + value + " (the checkpoint's: " + match->second + ")";
    }
  for (const auto &[name, value] : a)
    if (std::none_of(
            b.begin(), b.end(), [&, name = name](const auto &line) { return line.first == name; }))
      return name + " (only in the checkpoint's problem)";
  return "";
}

/// Every entry of `prm`, as a prm file (ShortPRM: no documentation).
std::string
every_entry(const dealii::ParameterHandler &prm)
{
  std::ostringstream printed;
  prm.print_parameters(printed, dealii::ParameterHandler::ShortPRM);
  return printed.str();
}

/// problem_entries() of every_entry()'s text.
std::string
problem_entries_in(const std::string &printed)
{
  std::istringstream       lines(printed);
  std::vector<std::string> sections;
  std::ostringstream       entries;
  for (std::string line; std::getline(lines, line);)
    {
      const std::size_t start = line.find_first_not_of(' ');
      if (start == std::string::npos || line[start] == '#')
        continue;
      line = line.substr(start);
      if (line.compare(0, 11, "subsection ") == 0)
        sections.push_back(line.substr(11));
      else if (line == "end")
        sections.pop_back();
      else if (line.compare(0, 4, "set ") == 0)
        {
          const std::size_t equal = line.find('=');
          std::string       name  = line.substr(4, equal - 4);
          std::string       value = equal == std::string::npos ? "" : line.substr(equal + 1);
          name.erase(name.find_last_not_of(' ') + 1);
          value.erase(0, std::min(value.find_first_not_of(' '), value.size()));
          std::string path;
          for (const std::string &section : sections)
            path += section + "/";
          if ((sections.empty() && name == "Output directory") ||
              (!sections.empty() && sections[0] == "Checkpoint"))
            continue;
          entries << path << name << " = " << value << "\n";
        }
    }
  return entries.str();
}
} // namespace

void
CheckpointParameters::declare_parameters(dealii::ParameterHandler &prm)
{
  prm.enter_subsection("Checkpoint");
  prm.declare_entry("Steps",
                    "0",
                    dealii::Patterns::Integer(0),
                    "Write a checkpoint (the state to continue from) every this many steps (the "
                    "explicit solver: time steps, at the first history row after each multiple); "
                    "0: not by steps [-].");
  prm.declare_entry("Seconds",
                    "600",
                    dealii::Patterns::Double(0.),
                    "Write a checkpoint after a step when this much wall time has passed since "
                    "the last one (or the start); 0: not by time [s]. A signal (SIGINT, "
                    "SIGTERM, SIGHUP) writes one too.");
  prm.declare_entry("Resume",
                    "false",
                    dealii::Patterns::Bool(),
                    "Continue from the newest complete checkpoint in the output directory "
                    "(what `ljcz --resume <directory>` sets); refused when the entries that "
                    "define the problem (all but Output directory and this subsection) differ.");
  prm.leave_subsection();
}

void
CheckpointParameters::parse_parameters(dealii::ParameterHandler &prm)
{
  prm.enter_subsection("Checkpoint");
  steps   = prm.get_integer("Steps");
  seconds = prm.get_double("Seconds");
  resume  = prm.get_bool("Resume");
  prm.leave_subsection();
}

std::string
problem_entries(const dealii::ParameterHandler &prm)
{
  return problem_entries_in(every_entry(prm));
}

template <int dim>
std::uint64_t
mesh_fingerprint(const DGModel<dim> &model)
{
  const dealii::types::global_dof_index n_dofs = model.dof_handler().n_dofs();
  std::uint64_t                         hash   = hash_bytes(&n_dofs, sizeof(n_dofs));
  const dealii::types::global_dof_index first  = model.locally_owned_dofs().n_elements() > 0
                                                     ? model.locally_owned_dofs().nth_index_in_set(0)
                                                     : 0;
  hash                                         = hash_bytes(&first, sizeof(first), hash);
  for (const auto &cell : model.dof_handler().active_cell_iterators())
    if (cell->is_locally_owned())
      {
        const dealii::Point<dim> centre = cell->center();
        hash                            = hash_bytes(&centre, sizeof(centre), hash);
      }
  for (const dealii::Point<dim> &point : model.interface().point_locations())
    hash = hash_bytes(&point, sizeof(point), hash);
  return hash;
}

Checkpoints::Checkpoints(const CheckpointParameters     &parameters,
                         const dealii::ParameterHandler &prm,
                         const std::string              &output_directory,
                         const MPI_Comm                  communicator)
    : parameters(parameters), output(output_directory),
      directory(output_directory + "/checkpoints"), entries(every_entry(prm)),
      communicator(communicator), rank(dealii::Utilities::MPI::this_mpi_process(communicator)),
      n_ranks(dealii::Utilities::MPI::n_mpi_processes(communicator))
{
}

bool
Checkpoints::due(const unsigned int step, const double seconds) const
{
  if (!parameters.enabled() || step == last_step)
    return false;
  bool by_time = parameters.seconds > 0. && seconds - last_seconds >= parameters.seconds;
  by_time      = dealii::Utilities::MPI::broadcast(communicator, by_time, 0);
  // A multiple of Steps passed since the last one: every Steps steps for the quasi-static
  // solver, which asks after every step; the first history row after each multiple for
  // the explicit one, which asks at the rows.
  return by_time ||
         (parameters.steps > 0 && step / parameters.steps > last_step / parameters.steps);
}

std::string
Checkpoints::file_name(const unsigned int number, const std::string &suffix) const
{
  return directory + "/checkpoint-" + dealii::Utilities::int_to_string(number, 6) + "." + suffix;
}

void
Checkpoints::write(const std::string &state, const unsigned int step, const double seconds)
{
  // A new run's first checkpoint replaces those of an earlier run; not before, so that a
  // run that stops on a bad input neither writes nor removes anything.
  if (next == 0 && !parameters.resume)
    {
      if (rank == 0)
        {
          std::filesystem::remove_all(directory);
          std::filesystem::create_directories(directory);
          AtomicFile all(directory + "/parameters.prm");
          all.stream() << entries;
          all.commit();
        }
      MPI_Barrier(communicator);
    }
  {
    AtomicFile file(file_name(next, dealii::Utilities::int_to_string(rank, 4)), binary, synced);
    const std::uint64_t size = state.size();
    const std::uint64_t hash = hash_bytes(state.data(), state.size());
    file.stream().write(magic, magic_size);
    file.stream().write(reinterpret_cast<const char *>(&version), sizeof(version));
    file.stream().write(reinterpret_cast<const char *>(&size), sizeof(size));
    file.stream().write(state.data(), state.size());
    file.stream().write(reinterpret_cast<const char *>(&hash), sizeof(hash));
    file.commit();
  }
  // The info file last: it declares the rank files complete.
  MPI_Barrier(communicator);
  if (rank == 0)
    {
      AtomicFile info(file_name(next, "info"), !binary, synced);
      info.stream() << "ljcz checkpoint " << version << "\nranks " << n_ranks << "\nstep " << step
                    << entries_mark << problem_entries_in(entries) << end_mark;
      info.commit();
      // Keep this one and the one before; any other is older, or left by a run that
      // went further before it was killed and resumed from an earlier one.
      const std::string prefix = "checkpoint-";
      for (const auto &entry : std::filesystem::directory_iterator(directory))
        {
          const std::string name = entry.path().filename().string();
          if (name.compare(0, prefix.size(), prefix) != 0)
            continue;
          const unsigned int number = std::atoi(name.c_str() + prefix.size());
          if (number != next && number + 1 != next)
            std::filesystem::remove(entry.path());
        }
    }
  last_step    = step;
  last_seconds = seconds;
  ++next;
}

std::vector<unsigned int>
Checkpoints::listed() const
{
  std::vector<unsigned int> numbers;
  if (std::filesystem::is_directory(directory))
    for (const auto &entry : std::filesystem::directory_iterator(directory))
      {
        const std::string name = entry.path().filename().string();
        if (name.size() == 22 && name.compare(0, 11, "checkpoint-") == 0 &&
            name.compare(17, 5, ".info") == 0)
          numbers.push_back(std::atoi(name.c_str() + 11));
      }
  std::sort(numbers.rbegin(), numbers.rend());
  return numbers;
}

bool
Checkpoints::read_rank_file(const unsigned int number, std::string &state) const
{
  const std::string bytes = read_file(file_name(number, dealii::Utilities::int_to_string(rank, 4)));
  const std::size_t header = magic_size + sizeof(std::uint32_t) + sizeof(std::uint64_t);
  if (bytes.size() < header + sizeof(std::uint64_t) || bytes.compare(0, magic_size, magic) != 0)
    return false;
  std::uint32_t file_version;
  std::uint64_t size, hash;
  std::memcpy(&file_version, bytes.data() + magic_size, sizeof(file_version));
  std::memcpy(&size, bytes.data() + magic_size + sizeof(file_version), sizeof(size));
  if (file_version != version || bytes.size() != header + size + sizeof(hash))
    return false;
  std::memcpy(&hash, bytes.data() + header + size, sizeof(hash));
  if (hash != hash_bytes(bytes.data() + header, size))
    return false;
  state = bytes.substr(header, size);
  return true;
}

std::string
Checkpoints::read_newest()
{
  const std::string entry = "Checkpoint/Resume = true: ";
  // Rank 0 lists and reads the info files, every rank its own file.
  std::vector<unsigned int> numbers = rank == 0 ? listed() : std::vector<unsigned int>();
  numbers                           = dealii::Utilities::MPI::broadcast(communicator, numbers, 0);
  for (const unsigned int number : numbers)
    {
      std::string refusal;
      bool        complete = true;
      if (rank == 0)
        {
          const std::string info = read_file(file_name(number, "info"));
          complete               = info_complete(info);
          if (complete && field(info, "ranks") != std::to_string(n_ranks))
            refusal = entry + "the checkpoint in " + directory + " was written on " +
                      field(info, "ranks") + " MPI ranks, this run has " + std::to_string(n_ranks);
          else if (complete && entries_of(info) != problem_entries_in(entries))
            refusal = entry + "the checkpoint in " + directory + " is of another problem: " +
                      first_difference(entries_of(info), problem_entries_in(entries));
        }
      refusal = dealii::Utilities::MPI::broadcast(communicator, refusal, 0);
      AssertThrow(refusal.empty(), dealii::ExcMessage(refusal));
      std::string state;
      complete = read_rank_file(number, state) && complete;
      if (dealii::Utilities::MPI::min(complete ? 1 : 0, communicator) == 1)
        {
          next      = number + 1;
          last_step = std::atoi(field(read_file(file_name(number, "info")), "step").c_str());
          return state;
        }
      if (rank == 0)
        std::cout << "Checkpoint " << number << " in " << directory
                  << " is incomplete (a run killed while writing it?): trying the one before"
                  << std::endl;
    }
  AssertThrow(false, dealii::ExcMessage(entry + "no complete checkpoint in " + directory));
  return "";
}

std::string
checkpoint_or_stop(Checkpoints                        *checkpoints,
                   const unsigned int                  step,
                   const double                        seconds,
                   const MPI_Comm                      communicator,
                   dealii::TimerOutput                &timers,
                   const std::function<std::string()> &state,
                   const std::string                  &where)
{
  const int signal = dealii::Utilities::MPI::max(stop_signal(), communicator);
  if (checkpoints != nullptr && (signal != 0 || checkpoints->due(step, seconds)))
    {
      dealii::TimerOutput::Scope scope(timers, "checkpoint");
      checkpoints->write(state(), step, seconds);
    }
  if (signal == 0)
    return "";
  return "stopped by " + signal_name(signal) + " " + where +
         (checkpoints != nullptr ? "; a checkpoint holds that state: continue with ljcz --resume " +
                                       checkpoints->output_directory()
                                 : std::string());
}

template std::uint64_t
mesh_fingerprint(const DGModel<2> &);
template std::uint64_t
mesh_fingerprint(const DGModel<3> &);
} // namespace ljcz
