#include <ljcz/mesh/gmsh_file.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <sstream>

namespace ljcz::Meshes
{
namespace
{
/// Nodes per element of the first-order types ljcz reads.
int
nodes_of(const int type)
{
  switch (type)
    {
    case 15:
      return 1;
    case 1:
      return 2;
    case 2:
      return 3;
    case 3:
      return 4;
    case 4:
      return 4;
    case 5:
      return 8;
    default:
      return -1;
    }
}

/// Dimensions of gmsh's higher-order and other element types, for a clear message.
int
other_dimension(const int type)
{
  switch (type)
    {
    case 8:
    case 26:
    case 27:
    case 28:
      return 1;
    case 9:
    case 10:
    case 16:
    case 20:
    case 21:
    case 22:
    case 23:
    case 24:
    case 25:
      return 2;
    default:
      return 3;
    }
}

class Reader
{
public:
  Reader(const std::string &text, const std::string &entry, const std::string &file_name)
      : in(text), entry(entry), file_name(file_name)
  {
  }

  GmshFile
  read();

private:
  [[noreturn]] void
  fail(const std::string &expected) const
  {
    // The one-line form of check_entry.
    throw dealii::ExcMessage(entry + " = " + file_name + ": expected " + expected);
  }

  template <class T>
  T
  next(const std::string &section)
  {
    T value;
    if (!(in >> value))
      fail("a gmsh mesh file (the " + section + " section is cut short or malformed)");
    return value;
  }

  void
  expect_end(const std::string &section)
  {
    std::string word;
    in >> word;
    if (word != "$End" + section)
      fail("a gmsh mesh file ($" + section + " does not end with $End" + section + ")");
  }

  void
  read_format();
  void
  read_physical_names();
  void
  read_entities();
  void
  read_nodes();
  void
  read_elements();
  void
  add_element(GmshFile::Element element);

  std::istringstream in;
  std::string        entry, file_name;
  std::string        version;
  GmshFile           file;
  /// Format 4.1: (entity dimension, entity tag) -> physical tags.
  std::map<std::pair<int, int>, std::vector<int>> entity_groups;
};

GmshFile
Reader::read()
{
  std::string word;
  while (in >> word)
    {
      if (word == "$MeshFormat")
        read_format();
      else if (word == "$PhysicalNames")
        read_physical_names();
      else if (word == "$Entities")
        read_entities();
      else if (word == "$Nodes")
        read_nodes();
      else if (word == "$Elements")
        read_elements();
      else if (word == "$PartitionedEntities")
        fail("an unpartitioned gmsh mesh (ljcz partitions it itself)");
      else if (word.size() > 1 && word[0] == '$')
        {
          // Sections ljcz does not use ($Periodic, $NodeData, ...).
          const std::string end = "$End" + word.substr(1);
          while (in >> word && word != end)
            ;
        }
      else
        fail("a gmsh mesh file (found '" + word + "' outside a section)");
    }
  if (version.empty())
    fail("a gmsh mesh file (no $MeshFormat section)");
  if (file.elements.empty())
    fail("a gmsh mesh file with elements (no $Elements section)");
  return file;
}

void
Reader::read_format()
{
  version             = next<std::string>("$MeshFormat");
  const int file_type = next<int>("$MeshFormat");
  next<int>("$MeshFormat");
  if (version != "2.2" && version != "4.1")
    fail("a gmsh mesh of format 2.2 or 4.1 (this one is " + version +
         "; gmsh -format msh41 or msh22 writes one)");
  if (file_type != 0)
    fail("an ASCII gmsh mesh (this one is binary; gmsh -bin 0 writes ASCII)");
  std::string rest;
  std::getline(in, rest);
  expect_end("MeshFormat");
}

void
Reader::read_physical_names()
{
  const int n = next<int>("$PhysicalNames");
  for (int i = 0; i < n; ++i)
    {
      const int   dimension = next<int>("$PhysicalNames");
      const int   tag       = next<int>("$PhysicalNames");
      std::string name;
      std::getline(in, name);
      const auto first = name.find('"'), last = name.rfind('"');
      if (first == std::string::npos || last == first)
        fail("a gmsh mesh file (a physical name is not quoted)");
      file.physical_names[{dimension, tag}] = name.substr(first + 1, last - first - 1);
    }
  expect_end("PhysicalNames");
}

void
Reader::read_entities()
{
  const std::string section = "$Entities";
  int               counts[4];
  for (int &count : counts)
    count = next<int>(section);
  for (int dimension = 0; dimension < 4; ++dimension)
    for (int i = 0; i < counts[dimension]; ++i)
      {
        const int tag = next<int>(section);
        // A point has its coordinates, the others their bounding box.
        for (int k = 0; k < (dimension == 0 ? 3 : 6); ++k)
          next<double>(section);
        const int        n_physical = next<int>(section);
        std::vector<int> groups;
        for (int k = 0; k < n_physical; ++k)
          groups.push_back(next<int>(section));
        entity_groups[{dimension, tag}] = groups;
        if (dimension > 0)
          {
            const int n_bounding = next<int>(section);
            for (int k = 0; k < n_bounding; ++k)
              next<int>(section);
          }
      }
  expect_end("Entities");
}

void
Reader::read_nodes()
{
  const std::string section = "$Nodes";
  if (version == "2.2")
    {
      const std::size_t n = next<std::size_t>(section);
      for (std::size_t i = 0; i < n; ++i)
        {
          const std::size_t tag = next<std::size_t>(section);
          dealii::Point<3>  x;
          for (unsigned int d = 0; d < 3; ++d)
            x[d] = next<double>(section);
          file.nodes[tag] = x;
        }
    }
  else
    {
      const std::size_t n_blocks = next<std::size_t>(section);
      next<std::size_t>(section);
      next<std::size_t>(section);
      next<std::size_t>(section);
      for (std::size_t b = 0; b < n_blocks; ++b)
        {
          const int         dimension  = next<int>(section);
          const int         entity     = next<int>(section);
          const int         parametric = next<int>(section);
          const std::size_t n          = next<std::size_t>(section);
          (void)entity;
          std::vector<std::size_t> tags(n);
          for (std::size_t &tag : tags)
            tag = next<std::size_t>(section);
          for (const std::size_t tag : tags)
            {
              dealii::Point<3> x;
              for (unsigned int d = 0; d < 3; ++d)
                x[d] = next<double>(section);
              for (int k = 0; k < (parametric != 0 ? dimension : 0); ++k)
                next<double>(section);
              file.nodes[tag] = x;
            }
        }
    }
  expect_end("Nodes");
}

void
Reader::add_element(GmshFile::Element element)
{
  if (nodes_of(element.type) < 0)
    fail("a mesh of first-order points, lines, triangles, quadrangles, tetrahedra or hexahedra "
         "(element " +
         std::to_string(element.tag) + " has gmsh type " + std::to_string(element.type) +
         (other_dimension(element.type) < 3 || element.type == 11 || element.type == 12
              ? ", a higher-order element: mesh with Mesh.ElementOrder = 1)"
              : "; one cell type per mesh, no prisms or pyramids)"));
  for (const std::size_t node : element.nodes)
    if (file.nodes.find(node) == file.nodes.end())
      fail("a consistent gmsh mesh (element " + std::to_string(element.tag) + " uses node " +
           std::to_string(node) + ", which $Nodes does not define)");
  file.elements.push_back(std::move(element));
}

void
Reader::read_elements()
{
  const std::string section = "$Elements";
  if (file.nodes.empty())
    fail("a gmsh mesh file with $Nodes before $Elements");
  if (version == "2.2")
    {
      const std::size_t n = next<std::size_t>(section);
      for (std::size_t i = 0; i < n; ++i)
        {
          GmshFile::Element element;
          element.tag             = next<std::size_t>(section);
          element.type            = next<int>(section);
          const int        n_tags = next<int>(section);
          std::vector<int> tags(n_tags);
          for (int &tag : tags)
            tag = next<int>(section);
          // Tag 0: the physical group (0 = none), tag 1: the elementary entity.
          if (n_tags > 0 && tags[0] != 0)
            element.physical_tags.push_back(tags[0]);
          element.entity    = n_tags > 1 ? tags[1] : 0;
          const int n_nodes = nodes_of(element.type);
          if (n_nodes < 0)
            add_element(element); // fails with the element's type
          for (int k = 0; k < n_nodes; ++k)
            element.nodes.push_back(next<std::size_t>(section));
          add_element(std::move(element));
        }
    }
  else
    {
      const std::size_t n_blocks = next<std::size_t>(section);
      next<std::size_t>(section);
      next<std::size_t>(section);
      next<std::size_t>(section);
      for (std::size_t b = 0; b < n_blocks; ++b)
        {
          const int         dimension = next<int>(section);
          const int         entity    = next<int>(section);
          const int         type      = next<int>(section);
          const std::size_t n         = next<std::size_t>(section);
          const int         n_nodes   = nodes_of(type);
          const auto        groups    = entity_groups.find({dimension, entity});
          for (std::size_t i = 0; i < n; ++i)
            {
              GmshFile::Element element;
              element.tag    = next<std::size_t>(section);
              element.type   = type;
              element.entity = entity;
              if (groups != entity_groups.end())
                element.physical_tags = groups->second;
              if (n_nodes < 0)
                add_element(element);
              for (int k = 0; k < n_nodes; ++k)
                element.nodes.push_back(next<std::size_t>(section));
              add_element(std::move(element));
            }
        }
    }
  expect_end("Elements");
}
} // namespace

int
GmshFile::dimension_of(const int type)
{
  switch (type)
    {
    case 15:
      return 0;
    case 1:
      return 1;
    case 2:
    case 3:
      return 2;
    case 4:
    case 5:
      return 3;
    default:
      return -1;
    }
}

int
GmshFile::dimension() const
{
  int highest = 0;
  for (const Element &element : elements)
    highest = std::max(highest, dimension_of(element.type));
  return highest;
}

std::string
GmshFile::group_name(const int dimension, const int tag) const
{
  const auto named = physical_names.find({dimension, tag});
  return named != physical_names.end() ? named->second : std::to_string(tag);
}

GmshFile
parse_gmsh(const std::string &text, const std::string &entry, const std::string &file_name)
{
  return Reader(text, entry, file_name).read();
}
} // namespace ljcz::Meshes
