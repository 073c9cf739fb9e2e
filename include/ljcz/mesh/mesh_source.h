#ifndef ljcz_mesh_mesh_source_h
#define ljcz_mesh_mesh_source_h

#include <mpi.h>

#include <string>

namespace ljcz::Meshes
{
/**
 * The text of a gmsh mesh: `file` itself when it is a .msh, or, for a .geo, the mesh
 * gmsh makes of it (`gmsh -3 -format msh41`, with `-setnumber element_size
 * <element_size>` when element_size > 0: the .geo declares it with DefineConstant).
 * Rank 0 reads (and meshes) into a temporary file it removes again, the others receive
 * the text, so every rank fails alike. Errors name `entry` and the file: missing or
 * unreadable file, a .geo without gmsh on the PATH, gmsh's own error.
 */
std::string
read_mesh_source(const std::string &file,
                 double             element_size,
                 const std::string &entry,
                 const std::string &size_entry,
                 MPI_Comm           communicator);
} // namespace ljcz::Meshes

#endif
