/**
 * ljcz: cohesive fracture of rock with a Lennard-Jones traction law, solved
 * quasi-statically with discontinuous Galerkin displacements.
 *
 *   ljcz scene.prm                     run the scene the file selects
 *   ljcz --resume DIR [scene.prm]      continue a stopped run from its checkpoint
 *   ljcz --print-parameters [scene]    every entry with its documentation and default
 *   ljcz --help
 *
 * This executable answers --help alone and loads libljcz_core, and with it deal.II,
 * only for the rest: the ~200 shared libraries deal.II depends on take most of a
 * second to load and relocate, 20 times what --help needs.
 */

#include <ljcz/command_line.h>

#include <ljcz_scene_list.h>

#include <dlfcn.h>
#include <iostream>
#include <string>

namespace
{
void
print_usage(std::ostream &out)
{
  out << "Usage: ljcz <file.prm>                  run the scene selected in the file\n"
         "       ljcz --resume <dir> [file.prm]   continue the run in output directory <dir> from\n"
         "                                        its newest checkpoint (Checkpoint entries)\n"
         "       ljcz --print-parameters [scene]  print every parameter of a scene, with its\n"
         "                                        documentation and default (a prm to start from)\n"
         "       ljcz --help                      this text\n"
         "Runs also under mpirun -np N. Outputs go to 'Output directory' (see doc/outputs.md).\n"
         "Exit status: 0 = finished, 1 = bad input, 2 = stopped early (summary.json says why;\n"
         "SIGINT, SIGTERM and SIGHUP stop after the current step with a checkpoint).\n"
         "Scenes:\n"
      << ljcz_scene_descriptions;
}
} // namespace

int
main(int argc, char **argv)
{
  const std::string first = argc > 1 ? argv[1] : "";
  if (first.empty() || first == "--help" || first == "-h")
    {
      print_usage(first.empty() ? std::cerr : std::cout);
      return first.empty() ? 1 : 0;
    }

  // Found through this executable's run path. Lazy binding: RTLD_NOW would resolve every
  // function of the 200 libraries up front (25 % more start-up, measured). Global: Open
  // MPI's plug-ins, opened later, look up the symbols of libmpi.
  void      *core = dlopen(LJCZ_CORE_LIBRARY, RTLD_LAZY | RTLD_GLOBAL);
  const auto entry =
      core ? reinterpret_cast<decltype(&ljcz_main)>(dlsym(core, "ljcz_main")) : nullptr;
  if (entry == nullptr)
    {
      std::cerr << "ljcz: error: cannot load " << LJCZ_CORE_LIBRARY << ": " << dlerror()
                << std::endl;
      return 1;
    }
  return entry(argc, argv);
}
