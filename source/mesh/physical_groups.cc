#include <ljcz/mesh/physical_groups.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_description.h>
#include <deal.II/lac/full_matrix.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace ljcz::Meshes
{
namespace
{
/// deal.II's vertex i of a quadrangle/hexahedron is gmsh's node lexicographic[i]: gmsh
/// goes round each face, deal.II numbers lexicographically.
constexpr unsigned int lexicographic[8] = {0, 1, 3, 2, 4, 5, 7, 6};

/// The smallest Jacobian determinant at the corners of a cell, its vertices in deal.II's
/// order: negative if the cell is inverted, about zero if it is degenerate.
template <int dim>
double
smallest_corner_jacobian(const std::vector<dealii::Point<dim>> &x, const bool simplex)
{
  const auto determinant = [](const std::array<dealii::Tensor<1, dim>, dim> &columns) {
    dealii::Tensor<2, dim> jacobian;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        jacobian[i][j] = columns[j][i];
    return dealii::determinant(jacobian);
  };
  std::array<dealii::Tensor<1, dim>, dim> columns;
  if (simplex)
    {
      for (unsigned int d = 0; d < dim; ++d)
        columns[d] = x[d + 1] - x[0];
      return determinant(columns);
    }
  // At corner v the edges along the axes of the reference cell, each pointing the way
  // that axis grows.
  double smallest = std::numeric_limits<double>::max();
  for (unsigned int v = 0; v < x.size(); ++v)
    {
      for (unsigned int d = 0; d < dim; ++d)
        {
          const unsigned int other = v ^ (1u << d);
          columns[d]               = ((v >> d) & 1u) ? x[v] - x[other] : x[other] - x[v];
        }
      smallest = std::min(smallest, determinant(columns));
    }
  return smallest;
}

template <int dim>
double
longest_edge(const std::vector<dealii::Point<dim>> &x)
{
  double longest = 0.;
  for (unsigned int i = 0; i < x.size(); ++i)
    for (unsigned int j = i + 1; j < x.size(); ++j)
      longest = std::max(longest, x[i].distance(x[j]));
  return longest;
}
} // namespace

template <int dim>
const typename PhysicalGroups<dim>::Group *
PhysicalGroups<dim>::find(const std::string &name) const
{
  const Group *found = nullptr;
  for (const Group &group : groups)
    if (group.name == name && (found == nullptr || group.dimension == dim - 1))
      found = &group;
  return found;
}

template <int dim>
bool
PhysicalGroups<dim>::material_in_region(const unsigned int material,
                                        const unsigned int region) const
{
  if (material >= regions_of_material.size())
    return false;
  const auto &regions = regions_of_material[material];
  return std::find(regions.begin(), regions.end(), region) != regions.end();
}

template <int dim>
std::string
PhysicalGroups<dim>::kind(const Group &group) const
{
  if (group.dimension == dim)
    return "region";
  if (group.dimension == 0)
    return "point";
  if (group.dimension == dim - 1)
    {
      const std::string face = dim == 2 ? "line" : "surface";
      if (group.n_boundary_faces == group.faces.size())
        return "boundary " + face;
      if (group.n_boundary_faces == 0)
        return "interior " + face;
      return face + " partly on the boundary";
    }
  return "line";
}

template <int dim>
std::string
PhysicalGroups<dim>::kind_with_article(const Group &group) const
{
  const std::string words = kind(group);
  return (words[0] == 'i' ? "an " : "a ") + words;
}

template <int dim>
std::string
PhysicalGroups<dim>::describe() const
{
  std::string text;
  for (const Group &group : groups)
    text += (text.empty() ? "" : ", ") + group.name + " (" + kind(group) + ")";
  return text.empty() ? "no physical groups" : text;
}

template <int dim>
PhysicalGroups<dim>
build_triangulation(const GmshFile             &file,
                    dealii::Triangulation<dim> &triangulation,
                    const std::string          &entry,
                    const std::string          &file_name)
{
  const auto fail = [&](const std::string &expected) {
    throw dealii::ExcMessage(entry + " = " + file_name + ": expected " + expected);
  };

  // Cells: the elements of dimension dim, of one type.
  int cell_type = -1;
  for (const GmshFile::Element &element : file.elements)
    if (GmshFile::dimension_of(element.type) == dim)
      {
        if (cell_type >= 0 && element.type != cell_type)
          fail("one cell type per mesh (it mixes " +
               std::string(dim == 2 ? "triangles and quadrangles" : "tetrahedra and hexahedra") +
               ")");
        cell_type = element.type;
      }
  const bool simplex = cell_type == 2 || cell_type == 4;

  // Vertices: the nodes of the cells, numbered in the order they first appear.
  std::map<std::size_t, unsigned int> vertex_of_node;
  std::vector<dealii::Point<dim>>     vertices;
  double                              z_min = std::numeric_limits<double>::max(), z_max = -z_min;
  double                              extent = 0.;
  for (const GmshFile::Element &element : file.elements)
    if (GmshFile::dimension_of(element.type) == dim)
      for (const std::size_t node : element.nodes)
        if (vertex_of_node.emplace(node, vertices.size()).second)
          {
            const dealii::Point<3> &x = file.nodes.at(node);
            dealii::Point<dim>      p;
            for (unsigned int d = 0; d < dim; ++d)
              p[d] = x[d];
            vertices.push_back(p);
            z_min  = std::min(z_min, x[2]);
            z_max  = std::max(z_max, x[2]);
            extent = std::max(extent, p.norm());
          }
  if (dim == 2 && z_max - z_min > 1e-12 * std::max(extent, 1e-300))
    fail("a 2D mesh in a plane z = const (its z ranges over [" + std::to_string(z_min) + ", " +
         std::to_string(z_max) + "])");

  PhysicalGroups<dim> result;
  // Named groups, each once, by (dimension, tag).
  std::map<std::pair<int, int>, unsigned int> group_index;
  for (const GmshFile::Element &element : file.elements)
    for (const int tag : element.physical_tags)
      {
        const int dimension = GmshFile::dimension_of(element.type);
        if (group_index.emplace(std::make_pair(dimension, tag), result.groups.size()).second)
          {
            typename PhysicalGroups<dim>::Group group;
            group.name      = file.group_name(dimension, tag);
            group.dimension = dimension;
            result.groups.push_back(group);
          }
      }

  // Cells, checked and turned over per surface where gmsh meshed a whole surface clockwise.
  std::vector<dealii::CellData<dim>>                   cells;
  std::map<std::vector<unsigned int>, unsigned int>    material_of_regions;
  std::map<int, std::pair<unsigned int, unsigned int>> orientation_of_entity; // (+, -) counts
  std::vector<double>                                  corner_jacobians;
  std::vector<int>                                     entity_of_cell;
  std::vector<std::size_t>                             tag_of_cell;
  for (const GmshFile::Element &element : file.elements)
    {
      if (GmshFile::dimension_of(element.type) != dim)
        continue;
      dealii::CellData<dim> cell(element.nodes.size());
      for (unsigned int i = 0; i < element.nodes.size(); ++i)
        cell.vertices[i] = vertex_of_node.at(element.nodes[simplex ? i : lexicographic[i]]);
      std::vector<unsigned int> regions;
      for (const int tag : element.physical_tags)
        regions.push_back(group_index.at({dim, tag}));
      std::sort(regions.begin(), regions.end());
      cell.material_id =
          material_of_regions.emplace(regions, material_of_regions.size()).first->second;

      std::vector<dealii::Point<dim>> x;
      for (const unsigned int v : cell.vertices)
        x.push_back(vertices[v]);
      const double jacobian = smallest_corner_jacobian(x, simplex);
      if (std::abs(jacobian) <= 1e-10 * std::pow(longest_edge(x), dim))
        fail("cells of nonzero " + std::string(dim == 2 ? "area" : "volume") + " (element " +
             std::to_string(element.tag) + " is degenerate)");
      auto &counts = orientation_of_entity[element.entity];
      (jacobian > 0. ? counts.first : counts.second) += 1;
      corner_jacobians.push_back(jacobian);
      entity_of_cell.push_back(element.entity);
      tag_of_cell.push_back(element.tag);
      cells.push_back(cell);
    }
  for (unsigned int c = 0; c < cells.size(); ++c)
    {
      const auto &counts  = orientation_of_entity[entity_of_cell[c]];
      const bool  reverse = dim == 2 && counts.first == 0;
      if (corner_jacobians[c] < 0. && !reverse)
        fail("cells that are not inverted (element " + std::to_string(tag_of_cell[c]) +
             " is inverted or tangled: a negative Jacobian at a corner)");
      if (reverse)
        {
          auto &v = cells[c].vertices;
          if (simplex)
            std::swap(v[1], v[2]);
          else
            {
              std::swap(v[0], v[1]);
              std::swap(v[2], v[3]);
            }
        }
    }
  result.regions_of_material.resize(material_of_regions.size());
  for (const auto &[regions, material] : material_of_regions)
    result.regions_of_material[material] = regions;

  if (!simplex)
    dealii::GridTools::consistently_order_cells(cells);
  try
    {
      triangulation.create_triangulation(vertices, cells, dealii::SubCellData());
    }
  catch (const dealii::ExceptionBase &error)
    {
      std::ostringstream text;
      error.print_info(text);
      fail("a valid mesh (deal.II refused it: " + text.str() + ")");
    }

  // Faces and points of the groups, matched by their vertices.
  std::map<std::vector<unsigned int>, std::vector<unsigned int>> groups_of_face;
  for (const GmshFile::Element &element : file.elements)
    {
      const int dimension = GmshFile::dimension_of(element.type);
      for (const int tag : element.physical_tags)
        {
          auto &group = result.groups[group_index.at({dimension, tag})];
          if (dimension == 0)
            {
              const dealii::Point<3> &x = file.nodes.at(element.nodes[0]);
              dealii::Point<dim>      p;
              for (unsigned int d = 0; d < dim; ++d)
                p[d] = x[d];
              group.points.push_back(p);
            }
          else if (dimension == dim - 1)
            {
              std::vector<unsigned int> key;
              for (const std::size_t node : element.nodes)
                {
                  const auto vertex = vertex_of_node.find(node);
                  if (vertex == vertex_of_node.end())
                    fail("physical " + std::string(dim == 2 ? "lines" : "surfaces") +
                         " made of faces of the cells (element " + std::to_string(element.tag) +
                         " of '" + group.name + "' is not)");
                  key.push_back(vertex->second);
                }
              std::sort(key.begin(), key.end());
              groups_of_face[key].push_back(group_index.at({dimension, tag}));
            }
        }
    }
  std::set<std::vector<unsigned int>> matched;
  for (const auto &cell : triangulation.active_cell_iterators())
    for (const unsigned int f : cell->face_indices())
      {
        const auto face = cell->face(f);
        // An interior face is met from both sides: once is enough.
        if (!face->at_boundary() && cell->neighbor(f)->index() < cell->index())
          continue;
        std::vector<unsigned int> key;
        for (const unsigned int v : face->vertex_indices())
          key.push_back(face->vertex_index(v));
        std::sort(key.begin(), key.end());
        const auto groups = groups_of_face.find(key);
        if (groups == groups_of_face.end())
          continue;
        matched.insert(key);
        for (const unsigned int g : groups->second)
          {
            auto &group = result.groups[g];
            group.faces.push_back(face);
            group.n_boundary_faces += face->at_boundary() ? 1 : 0;
          }
      }
  for (const auto &[key, groups] : groups_of_face)
    if (matched.find(key) == matched.end())
      fail("physical " + std::string(dim == 2 ? "lines" : "surfaces") +
           " made of faces of the cells (an element of '" + result.groups[groups[0]].name +
           "' is not a face of any cell)");
  return result;
}

template struct PhysicalGroups<2>;
template struct PhysicalGroups<3>;
template PhysicalGroups<2>
build_triangulation(const GmshFile &,
                    dealii::Triangulation<2> &,
                    const std::string &,
                    const std::string &);
template PhysicalGroups<3>
build_triangulation(const GmshFile &,
                    dealii::Triangulation<3> &,
                    const std::string &,
                    const std::string &);
} // namespace ljcz::Meshes
