#ifndef ljcz_mesh_physical_groups_h
#define ljcz_mesh_physical_groups_h

#include <ljcz/mesh/gmsh_file.h>

#include <deal.II/base/point.h>
#include <deal.II/grid/tria.h>

#include <string>
#include <vector>

namespace ljcz::Meshes
{
/**
 * The physical groups of a mesh, by name, on the serial triangulation built from it:
 * regions (groups of cells), face groups (lines in 2D, surfaces in 3D; on the boundary
 * or inside the body) and point groups.
 */
template <int dim> struct PhysicalGroups
{
  using FaceIterator = typename dealii::Triangulation<dim>::face_iterator;

  struct Group
  {
    std::string name;
    /// 0 points, dim - 1 faces, dim regions (other dimensions: kept for messages only).
    int dimension = 0;
    /// Faces of a face group.
    std::vector<FaceIterator> faces;
    unsigned int              n_boundary_faces = 0;
    /// Coordinates of a point group.
    std::vector<dealii::Point<dim>> points;
  };

  std::vector<Group> groups;
  /// Per material id, the regions (indices into groups) its cells belong to.
  std::vector<std::vector<unsigned int>> regions_of_material;

  /// The group called `name`, nullptr if there is none (a face group is preferred
  /// where a name is used in several dimensions).
  const Group *
  find(const std::string &name) const;

  /// Is material id `material` a part of region `region` (an index into groups)?
  bool
  material_in_region(unsigned int material, unsigned int region) const;

  /// "body (region), notch_ligament (interior line), top (boundary line), ..." for messages.
  std::string
  describe() const;

  /// The kind of a group in words ("boundary line", "region", ...).
  std::string
  kind(const Group &group) const;

  /// The same with its article ("a boundary line", "an interior line").
  std::string
  kind_with_article(const Group &group) const;
};

/**
 * Build `triangulation` (serial, all cells) from the cells of `file` (its elements of
 * the highest dimension) and match its groups with the triangulation's faces. Cells
 * carry the material id of their combination of regions. Checks, with messages that
 * name `entry` and `file_name`: one cell type, 2D meshes in a plane z = const, no
 * degenerate cells, no inverted cells (in 2D a surface meshed clockwise as a whole is
 * turned over: that is gmsh's orientation of a surface whose normal points to -z),
 * face groups made of faces of the cells.
 */
template <int dim>
PhysicalGroups<dim>
build_triangulation(const GmshFile             &file,
                    dealii::Triangulation<dim> &triangulation,
                    const std::string          &entry,
                    const std::string          &file_name);
} // namespace ljcz::Meshes

#endif
