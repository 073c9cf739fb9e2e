/**
 * A build step: writes the registered scenes and their descriptions into a header, so
 * that `ljcz --help` lists them without loading libljcz_core (see source/main.cc).
 *
 *   ljcz_scene_list <header to write>
 */

#include <ljcz/scenes/scene.h>

#include <fstream>
#include <iostream>

int
main(int argc, char **argv)
{
  if (argc != 2)
    {
      std::cerr << "Usage: ljcz_scene_list <header to write>" << std::endl;
      return 1;
    }
  std::ofstream header(argv[1]);
  header << "// Written by ljcz_scene_list (source/scene_list_header.cc) at build time.\n"
            "#ifndef ljcz_scene_list_h\n#define ljcz_scene_list_h\n"
            "static const char *const ljcz_scene_descriptions = R\"ljcz("
         << ljcz::Scenes::descriptions() << ")ljcz\";\n#endif\n";
  return header ? 0 : 1;
}
