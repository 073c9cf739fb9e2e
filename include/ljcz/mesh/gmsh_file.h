#ifndef ljcz_mesh_gmsh_file_h
#define ljcz_mesh_gmsh_file_h

#include <deal.II/base/point.h>

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace ljcz::Meshes
{
/**
 * What ljcz takes from a gmsh mesh file (ASCII, format 2.2 or 4.1): the nodes, the
 * first-order elements of every dimension with the physical groups they belong to,
 * and the groups' names.
 *
 * deal.II's GridIn::read_msh gives physical groups as numbers, not names, and its
 * triangulation refuses boundary ids on interior faces, so the lines (2D) or surfaces
 * (3D) that name a crack path inside the body would be lost or rejected. Reading the
 * file here keeps every group, interior ones included, by name.
 */
struct GmshFile
{
  struct Element
  {
    /// gmsh element tag (for messages).
    std::size_t tag = 0;
    /// gmsh element type: 15 point, 1 line, 2 triangle, 3 quadrangle, 4 tetrahedron,
    /// 5 hexahedron.
    int type = 0;
    /// The gmsh entity it belongs to (its orientation is per entity).
    int entity = 0;
    /// gmsh node tags, in gmsh's order.
    std::vector<std::size_t> nodes;
    /// Physical group tags (none when the element belongs to no group).
    std::vector<int> physical_tags;
  };

  /// Node tag -> coordinates.
  std::map<std::size_t, dealii::Point<3>> nodes;
  std::vector<Element>                    elements;
  /// (dimension, physical tag) -> name; groups without a name are called by their tag.
  std::map<std::pair<int, int>, std::string> physical_names;

  /// Dimension of an element type (-1 for types ljcz does not read).
  static int
  dimension_of(int type);

  /// The highest dimension of an element in the file: the mesh's.
  int
  dimension() const;

  /// The name of physical group `tag` of dimension `dimension`.
  std::string
  group_name(int dimension, int tag) const;
};

/**
 * Parse the text of a gmsh file. Errors name `entry` (the prm entry that gave the file)
 * and `file_name`, and say what was expected: an ASCII file of format 2.2 or 4.1 with
 * first-order elements.
 */
GmshFile
parse_gmsh(const std::string &text, const std::string &entry, const std::string &file_name);
} // namespace ljcz::Meshes

#endif
