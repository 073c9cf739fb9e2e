#include <ljcz/base/json_writer.h>
#include <ljcz/mesh/mesh_source.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace ljcz::Meshes
{
namespace
{
/// The gmsh executable on the PATH, empty if there is none.
std::string
find_gmsh()
{
  const char        *path = std::getenv("PATH");
  std::istringstream directories(path != nullptr ? path : "");
  std::string        directory;
  while (std::getline(directories, directory, ':'))
    {
      const std::filesystem::path candidate =
          std::filesystem::path(directory.empty() ? "." : directory) / "gmsh";
      if (::access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate))
        return candidate.string();
    }
  return "";
}

/// A word the shell takes literally.
std::string
quoted(const std::string &word)
{
  std::string text = "'";
  for (const char c : word)
    text += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return text + "'";
}

std::string
read_text(const std::string &file)
{
  std::ifstream     in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// gmsh's first error line in its log, else its last line.
std::string
gmsh_error(const std::string &log)
{
  std::istringstream lines(log);
  std::string        line, last;
  while (std::getline(lines, line))
    {
      if (line.rfind("Error", 0) == 0)
        return line;
      if (!line.empty())
        last = line;
    }
  return last;
}

/// On rank 0: the text, or throws with the message every rank will report.
std::string
read_on_root(const std::string &file,
             const double       element_size,
             const std::string &entry,
             const std::string &size_entry)
{
  const auto fail = [&](const std::string &expected) {
    throw dealii::ExcMessage(entry + " = " + file + ": expected " + expected);
  };
  if (!std::ifstream(file).good() || std::filesystem::is_directory(file))
    fail("a readable mesh file (.msh, or .geo for gmsh to mesh)");
  const std::string extension = std::filesystem::path(file).extension().string();
  if (extension != ".geo")
    return read_text(file);

  const std::string gmsh = find_gmsh();
  if (gmsh.empty())
    fail("gmsh on the PATH to mesh a .geo file (not found: install gmsh, or give the .msh it "
         "writes)");
  const std::filesystem::path base =
      std::filesystem::temp_directory_path() / ("ljcz-" + std::to_string(::getpid()));
  const std::string mesh = base.string() + ".msh", log = base.string() + ".log";
  std::string       command = quoted(gmsh) + " -3 -format msh41";
  if (element_size > 0.)
    command += " -setnumber element_size " + json_number(element_size);
  command += " -o " + quoted(mesh) + " " + quoted(file) + " > " + quoted(log) + " 2>&1";
  const int         status = std::system(command.c_str());
  const std::string output = read_text(log);
  std::filesystem::remove(log);
  const std::string text = status == 0 ? read_text(mesh) : "";
  std::filesystem::remove(mesh);
  if (status != 0 || text.empty())
    fail("a .geo that gmsh meshes (" + gmsh_error(output) +
         (element_size > 0. ? "; " + size_entry + " = " + json_number(element_size) : "") + ")");
  return text;
}
} // namespace

std::string
read_mesh_source(const std::string &file,
                 const double       element_size,
                 const std::string &entry,
                 const std::string &size_entry,
                 MPI_Comm           communicator)
{
  std::string text, error;
  if (dealii::Utilities::MPI::this_mpi_process(communicator) == 0)
    {
      try
        {
          text = read_on_root(file, element_size, entry, size_entry);
        }
      catch (const dealii::ExceptionBase &exception)
        {
          std::ostringstream message;
          exception.print_info(message);
          error = message.str();
        }
    }
  error = dealii::Utilities::MPI::broadcast(communicator, error, 0);
  if (!error.empty())
    throw dealii::ExcMessage(error);
  return dealii::Utilities::MPI::broadcast(communicator, text, 0);
}
} // namespace ljcz::Meshes
