/**
 * ljcz: cohesive fracture of rock with a Lennard-Jones traction law, solved
 * quasi-statically with discontinuous Galerkin displacements.
 *
 *   ljcz scene.prm                     run the scene the file selects
 *   ljcz --print-parameters [scene]    every entry with its documentation and default
 *   ljcz --help
 */

#include <ljcz/base/parameter_checks.h>
#include <ljcz/scenes/scene.h>

#include <deal.II/base/mpi.h>

#include <iostream>

namespace
{
const char *const default_scene = "mode I tension";

void
print_usage(std::ostream &out)
{
  out << "Usage: ljcz <file.prm>                  run the scene selected in the file\n"
         "       ljcz --print-parameters [scene]  print every parameter of a scene, with its\n"
         "                                        documentation and default (a prm to start from)\n"
         "       ljcz --help                      this text\n"
         "Runs also under mpirun -np N. Outputs go to 'Output directory' (see doc/outputs).\n"
         "Exit status: 0 = finished, 1 = bad input, 2 = stopped early (summary.json says why).\n"
         "Scenes:\n"
      << ljcz::Scenes::descriptions();
}
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;

  try
    {
      const std::string first = argc > 1 ? argv[1] : "";
      if (first.empty() || first == "--help" || first == "-h")
        {
          if (root)
            print_usage(first.empty() ? std::cerr : std::cout);
          return first.empty() ? 1 : 0;
        }

      dealii::ParameterHandler prm;
      if (first == "--print-parameters")
        {
          ljcz::Scenes::declare_parameters(prm, argc > 2 ? argv[2] : default_scene);
          if (root)
            prm.print_parameters(std::cout,
                                 dealii::ParameterHandler::PRM |
                                     dealii::ParameterHandler::KeepDeclarationOrder);
          return 0;
        }

      ljcz::check_entry(argc == 2, "command line", first + " ...", "one parameter file");
      const std::string scene = ljcz::Scenes::scene_in_file(first);
      ljcz::check_entry(!scene.empty(),
                        "Scene",
                        "(not set in " + first + ")",
                        "one of " + ljcz::Scenes::registered_names());
      ljcz::Scenes::declare_parameters(prm, scene);
      prm.parse_input(first);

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
