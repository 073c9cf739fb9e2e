#include <ljcz/base/parameter_checks.h>
#include <ljcz/base/stop_signal.h>
#include <ljcz/command_line.h>
#include <ljcz/scenes/scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace
{
const char *const default_scene = "mode I tension";

/**
 * A process that no launcher started (no mpirun, srun) is an MPI singleton: Open MPI
 * would fork a daemon (orted) for it and open every transport. Without them MPI_Init
 * took 0.2 s instead of 1.0 s (measured on Open MPI 4.1, 2 cores). A user's own
 * settings win; other MPI implementations ignore these variables.
 */
void
prefer_lean_singleton_mpi()
{
  for (const char *launched : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(launched) != nullptr)
      return;
  setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
  setenv("OMPI_MCA_pml", "ob1", 0);
  setenv("OMPI_MCA_btl", "self", 0);
}

int
print_parameters(const int argc, char **argv)
{
  // Declaring parameters needs no MPI: printing them starts none.
  try
    {
      dealii::ParameterHandler prm;
      ljcz::Scenes::declare_parameters(prm, argc > 2 ? argv[2] : default_scene);
      prm.print_parameters(std::cout,
                           dealii::ParameterHandler::PRM |
                               dealii::ParameterHandler::KeepDeclarationOrder);
      return 0;
    }
  catch (const std::exception &error)
    {
      std::cerr << "ljcz: error: " << ljcz::one_line_message(error) << std::endl;
      return 1;
    }
}

/**
 * `ljcz <file.prm>`, or `ljcz --resume <output directory> [file.prm]`: the run of the
 * file (by default the one the checkpoints keep) continued in that directory.
 */
int
run(int argc, char **argv)
{
  prefer_lean_singleton_mpi();
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ljcz::catch_stop_signals();
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  try
    {
      const bool        resume    = std::string(argv[1]) == "--resume";
      const std::string directory = resume && argc > 2 ? argv[2] : "";
      const std::string file      = !resume    ? argv[1]
                                    : argc > 3 ? argv[3]
                                               : directory + "/checkpoints/parameters.prm";
      if (resume)
        ljcz::check_entry(argc == 3 || argc == 4,
                          "command line",
                          "--resume" + (argc > 2 ? " " + directory : std::string()) + " ...",
                          "--resume <output directory> [file.prm]");
      else
        ljcz::check_entry(argc == 2, "command line", file + " ...", "one parameter file");
      if (resume && argc == 3)
        ljcz::check_entry(std::filesystem::exists(file),
                          "--resume",
                          directory,
                          "the output directory of a run that wrote a checkpoint (" + file +
                              " does not exist)");
      const std::string scene = ljcz::Scenes::scene_in_file(file);
      ljcz::check_entry(!scene.empty(),
                        "Scene",
                        "(not set in " + file + ")",
                        "one of " + ljcz::Scenes::registered_names());
      dealii::ParameterHandler prm;
      ljcz::Scenes::declare_parameters(prm, scene);
      prm.parse_input(file);
      if (resume)
        {
          prm.set("Output directory", directory);
          ljcz::check_entry(prm.subsection_path_exists({"Checkpoint"}),
                            "Scene",
                            scene,
                            "a scene that writes checkpoints (--resume)");
          prm.enter_subsection("Checkpoint");
          prm.set("Resume", true);
          prm.leave_subsection();
        }

      const auto run = ljcz::Scenes::create_scene(prm);
      return run->run() ? 0 : 2;
    }
  catch (const std::exception &error)
    {
      if (root)
        std::cerr << "ljcz: error: " << ljcz::one_line_message(error) << std::endl;
      return 1;
    }
}
} // namespace

extern "C" int
ljcz_main(int argc, char **argv)
{
  if (argc > 1 && std::string(argv[1]) == "--print-parameters")
    return print_parameters(argc, argv);
  return run(argc, argv);
}
