// The command-line tool's input path: read a mesh file as a polygon soup, check it, repair what
// can be repaired without guessing, and build a triangle Surface_mesh. Every repair is counted, so
// that the tool can say what it did; everything else is a std::invalid_argument with a one-line
// message. Shared by the tool, its tests and its fuzz target.

#ifndef MESH_DENOISING_CLI_READ_INPUT_H
#define MESH_DENOISING_CLI_READ_INPUT_H

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <istream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mesh_denoising_cli {

enum class Format { off, obj, ply, stl };

// The format named by a file name's extension, case-insensitively.
inline std::optional<Format> format_of(const std::string& file_name)
{
  const std::size_t dot = file_name.find_last_of('.');
  if(dot == std::string::npos || file_name.find('/', dot) != std::string::npos)
    return std::nullopt;
  std::string e = file_name.substr(dot + 1);
  for(char& c : e)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  if(e == "off") return Format::off;
  if(e == "obj") return Format::obj;
  if(e == "ply") return Format::ply;
  if(e == "stl") return Format::stl;
  return std::nullopt;
}

// What the reader found and what it changed.
struct Read_report
{
  std::size_t points = 0;               // vertices in the file
  std::size_t polygons = 0;             // faces in the file
  std::size_t merged_points = 0;        // vertices at the same position as another, merged
  std::size_t dropped_polygons = 0;     // faces with fewer than 3 distinct vertices, dropped
  std::size_t duplicate_polygons = 0;   // faces on the same vertices as another, dropped
  std::size_t split_points = 0;         // copies made to split non-manifold vertices and edges
  std::size_t reversed_faces = 0;       // faces turned to agree with their component
  std::size_t isolated_points = 0;      // vertices of no face (kept; they do not move)
  std::size_t triangulated_polygons = 0;// faces with more than 3 vertices, triangulated
  std::size_t triangles = 0;            // faces of the mesh built

  // One line per change, for the tool to print.
  std::vector<std::string> notes() const
  {
    std::vector<std::string> n;
    auto add = [&](std::size_t k, const std::string& what) {
      if(k > 0)
        n.push_back(std::to_string(k) + " " + what);
    };
    add(merged_points, "vertices at the position of another vertex were merged with it");
    add(dropped_polygons, "faces with fewer than 3 distinct vertices were dropped");
    add(duplicate_polygons, "faces repeating another face's vertices were dropped");
    add(split_points, "vertex copies were made to split non-manifold vertices or edges");
    add(reversed_faces, "faces were reversed to agree with the orientation of their component");
    add(isolated_points, "vertices belong to no face (kept, not moved)");
    add(triangulated_polygons, "polygons with more than 3 vertices were triangulated");
    return n;
  }
};

namespace internal {

// Lower bound on the bytes an ASCII OFF file needs for the counts its header declares, so that a
// corrupt header cannot make the reader allocate gigabytes for a file of a few bytes.
inline void check_off_header(std::istream& is, std::streamoff size, const std::string& name)
{
  const std::streampos start = is.tellg();
  std::string magic;
  is >> magic;
  if(magic.size() >= 3 && magic.size() <= 6 && magic.compare(magic.size() - 3, 3, "OFF") == 0)
  {
    // skip comments; a binary OFF file has no numbers here and is left to the reader
    while(is >> std::ws && is.peek() == '#')
    {
      std::string line;
      std::getline(is, line);
    }
    double nv = 0, nf = 0;
    if(is >> nv >> nf)
    {
      // a vertex takes at least "0 0 0\n", a face at least "3 0 0 0\n"
      if(!(nv >= 0) || !(nf >= 0) || 6.0 * nv + 8.0 * nf > double(size) + 64.0)
        throw std::invalid_argument(name + " is not a valid OFF file: its header declares " +
                                    std::to_string(static_cast<long long>(std::min(nv, 1e18))) +
                                    " vertices and " +
                                    std::to_string(static_cast<long long>(std::min(nf, 1e18))) +
                                    " faces, more than the file can hold");
    }
  }
  is.clear();
  is.seekg(start);
}

// A binary STL file is 84 bytes of header and count, then 50 bytes per triangle. Its coordinates
// are checked here, before the reader, which merges a NaN vertex into whatever point it happens to
// compare equal to.
inline void check_binary_stl(std::istream& is, std::streamoff size, const std::string& name)
{
  if(size < 84)
    return;
  const std::streampos start = is.tellg();
  char header[84];
  is.read(header, 84);
  std::uint32_t count = 0;
  std::memcpy(&count, header + 80, 4);
  if(is && size == 84 + 50 * std::streamoff(count))
  {
    char triangle[50];
    for(std::uint32_t t = 0; t < count && is.read(triangle, 50); ++t)
      for(int k = 3; k < 12; ++k) // k < 3: the facet normal, which is not used
      {
        float x;
        std::memcpy(&x, triangle + 4 * k, 4);
        if(!std::isfinite(x))
          throw std::invalid_argument(name + ": triangle " + std::to_string(t) +
                                      " has a coordinate that is not a finite number");
      }
  }
  is.clear();
  is.seekg(start);
}

// Merges exactly coincident points, keeping the first of each as it comes in the file; returns how
// many were merged. (Sorting indices: a tree of points is several times slower on large scans.)
template <typename Point, typename Polygon>
std::size_t merge_coincident_points(std::vector<Point>& points, std::vector<Polygon>& polygons)
{
  const std::size_t n = points.size();
  std::vector<std::size_t> order(n);
  for(std::size_t i = 0; i < n; ++i)
    order[i] = i;
  auto key = [&](std::size_t i) {
    return std::array<double, 3>{CGAL::to_double(points[i].x()), CGAL::to_double(points[i].y()),
                                 CGAL::to_double(points[i].z())};
  };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto ka = key(a), kb = key(b);
    return ka < kb || (ka == kb && a < b);
  });
  std::vector<std::size_t> representative(n);
  std::size_t merged = 0;
  for(std::size_t k = 0; k < n; ++k)
  {
    const bool same = k > 0 && key(order[k]) == key(order[k - 1]);
    representative[order[k]] = same ? representative[order[k - 1]] : order[k];
    merged += same ? 1 : 0;
  }
  if(merged == 0)
    return 0;
  std::vector<std::size_t> new_id(n, std::size_t(-1));
  std::vector<Point> kept;
  kept.reserve(n - merged);
  for(std::size_t i = 0; i < n; ++i)
    if(representative[i] == i)
    {
      new_id[i] = kept.size();
      kept.push_back(points[i]);
    }
  for(Polygon& p : polygons)
    for(auto& v : p)
      v = new_id[representative[v]];
  points.swap(kept);
  return merged;
}

// Drops every polygon on the same vertex set as an earlier one, whatever its orientation; returns
// how many were dropped.
template <typename Polygon>
std::size_t drop_repeated_polygons(std::vector<Polygon>& polygons)
{
  std::vector<Polygon> keys(polygons.size());
  std::vector<std::size_t> order(polygons.size());
  for(std::size_t i = 0; i < polygons.size(); ++i)
  {
    keys[i] = polygons[i];
    std::sort(keys[i].begin(), keys[i].end());
    order[i] = i;
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return keys[a] < keys[b] || (keys[a] == keys[b] && a < b);
  });
  std::vector<char> drop(polygons.size(), 0);
  std::size_t dropped = 0;
  for(std::size_t k = 1; k < order.size(); ++k)
    if(keys[order[k]] == keys[order[k - 1]])
    {
      drop[order[k]] = 1;
      ++dropped;
    }
  if(dropped == 0)
    return 0;
  std::size_t out = 0;
  for(std::size_t i = 0; i < polygons.size(); ++i)
    if(!drop[i])
    {
      if(out != i)
        polygons[out] = std::move(polygons[i]);
      ++out;
    }
  polygons.resize(out);
  return dropped;
}

template <typename Polygon>
bool is_rotation_of_reversed(const Polygon& p, const Polygon& original)
{
  if(p.size() != original.size() || p.empty())
    return false;
  Polygon r(original.rbegin(), original.rend());
  for(std::size_t s = 0; s < r.size(); ++s)
  {
    bool same = true;
    for(std::size_t k = 0; k < r.size() && same; ++k)
      same = p[k] == r[(k + s) % r.size()];
    if(same)
      return true;
  }
  return false;
}

} // namespace internal

// Reads `is`, a whole file of format `format` (`name` is used in messages), into `mesh`, which
// must be empty. Returns what was found and changed. Throws std::invalid_argument, with a
// message naming `name`, if the file cannot be read or describes no usable surface; `mesh` is
// then left empty.
template <typename Mesh>
Read_report read_triangle_mesh(std::istream& is, Format format, const std::string& name,
                               Mesh& mesh)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type;
  using Polygon = std::vector<std::size_t>;
  namespace PMP = CGAL::Polygon_mesh_processing;

  if(!is)
    throw std::invalid_argument("cannot open " + name);
  is.seekg(0, std::ios::end);
  const std::streamoff size = is.tellg();
  is.seekg(0, std::ios::beg);
  if(size <= 0 || !is)
    throw std::invalid_argument(name + " is empty");

  std::vector<Point> points;
  std::vector<Polygon> polygons;
  bool ok = false;
  const auto quiet = CGAL::parameters::verbose(false);
  switch(format)
  {
  case Format::off:
    internal::check_off_header(is, size, name);
    ok = CGAL::IO::read_OFF(is, points, polygons, quiet);
    break;
  case Format::obj:
    ok = CGAL::IO::read_OBJ(is, points, polygons, quiet);
    break;
  case Format::ply:
    ok = CGAL::IO::read_PLY(is, points, polygons, quiet);
    break;
  case Format::stl:
  {
    internal::check_binary_stl(is, size, name);
    std::vector<std::array<std::size_t, 3>> triangles;
    ok = CGAL::IO::read_STL(is, points, triangles, quiet);
    polygons.reserve(triangles.size());
    for(const auto& t : triangles)
      polygons.emplace_back(t.begin(), t.end());
    break;
  }
  }
  static const char* const format_names[] = {"OFF", "OBJ", "PLY", "STL"};
  if(!ok)
    throw std::invalid_argument("cannot read " + name + ": not a valid " +
                                format_names[int(format)] + " file, or truncated");
  if(polygons.empty())
    throw std::invalid_argument(name + " has no faces");

  Read_report report;
  report.points = points.size();
  report.polygons = polygons.size();

  for(std::size_t i = 0; i < points.size(); ++i)
  {
    const Point& p = points[i];
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
       !std::isfinite(CGAL::to_double(p.z())))
      throw std::invalid_argument(name + ": vertex " + std::to_string(i) +
                                  " has a coordinate that is not a finite number");
  }
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(std::size_t v : polygons[f])
      if(v >= points.size())
        throw std::invalid_argument(name + ": face " + std::to_string(f) + " refers to vertex " +
                                    std::to_string(v) + ", but there are only " +
                                    std::to_string(points.size()) + " vertices");

  // Exactly coincident vertices are one vertex: a seam would otherwise be an open boundary.
  report.merged_points = internal::merge_coincident_points(points, polygons);

  // Repeated vertices: drop consecutive repeats; a face left with fewer than 3 distinct vertices,
  // or one that passes twice through a vertex, is dropped.
  {
    std::vector<Polygon> kept;
    kept.reserve(polygons.size());
    Polygon sorted;
    for(Polygon& p : polygons)
    {
      Polygon q;
      q.reserve(p.size());
      for(std::size_t v : p)
        if(q.empty() || q.back() != v)
          q.push_back(v);
      while(q.size() > 1 && q.front() == q.back())
        q.pop_back();
      sorted = q;
      std::sort(sorted.begin(), sorted.end());
      if(q.size() >= 3 && std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end())
        kept.push_back(std::move(q));
      else
        ++report.dropped_polygons;
    }
    polygons.swap(kept);
  }
  if(polygons.empty())
    throw std::invalid_argument(name + " has no face with 3 distinct vertices");
  report.duplicate_polygons = internal::drop_repeated_polygons(polygons);

  {
    std::vector<char> used(points.size(), 0);
    for(const Polygon& p : polygons)
      for(std::size_t v : p)
        used[v] = 1;
    report.isolated_points =
      static_cast<std::size_t>(std::count(used.begin(), used.end(), char(0)));
  }

  // The common case first: the faces already make an oriented surface.
  Mesh built;
  {
    using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
    std::vector<vertex_descriptor> vertex(points.size()), corners;
    for(std::size_t v = 0; v < points.size(); ++v)
    {
      vertex[v] = add_vertex(built);
      put(CGAL::get(CGAL::vertex_point, built), vertex[v], points[v]);
    }
    bool all_added = true;
    for(const Polygon& p : polygons)
    {
      corners.clear();
      for(std::size_t v : p)
        corners.push_back(vertex[v]);
      if(CGAL::Euler::add_face(corners, built) == boost::graph_traits<Mesh>::null_face())
      {
        all_added = false;
        break;
      }
    }
    if(!all_added)
      built = Mesh();
  }

  if(num_faces(built) == 0)
  {
    // Consistent orientation; non-manifold vertices and edges are split by copying vertices.
    const std::size_t points_before_orient = points.size();
    const std::vector<Polygon> before_orient = polygons;
    PMP::orient_polygon_soup(points, polygons);
    report.split_points = points.size() - points_before_orient;
    if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
      throw std::invalid_argument(name + ": cannot make a manifold surface of its faces");

    // Which faces the orientation turned, seen through the vertex copies (positions are unique
    // among the original vertices, since coincident ones were merged).
    std::vector<char> reversed(polygons.size(), 0);
    {
      std::vector<std::size_t> original(points.size());
      for(std::size_t v = 0; v < points.size(); ++v)
        original[v] = v;
      if(report.split_points > 0)
      {
        std::map<Point, std::size_t> id_of;
        for(std::size_t v = 0; v < points_before_orient; ++v)
          id_of.emplace(points[v], v);
        for(std::size_t v = points_before_orient; v < points.size(); ++v)
          original[v] = id_of.at(points[v]);
      }
      Polygon p;
      for(std::size_t f = 0; f < polygons.size(); ++f)
      {
        p.clear();
        for(std::size_t v : polygons[f])
          p.push_back(original[v]);
        reversed[f] = internal::is_rotation_of_reversed(p, before_orient[f]) ? 1 : 0;
      }
    }

    PMP::polygon_soup_to_polygon_mesh(points, polygons, built);

    // The orientation of a component is that of the majority of its faces as given in the file,
    // so that a small flipped patch is the one that turns. Faces are numbered as the polygons.
    using face_descriptor = typename boost::graph_traits<Mesh>::face_descriptor;
    std::vector<face_descriptor> face_list(faces(built).begin(), faces(built).end());
    auto component = built.template add_property_map<face_descriptor, std::size_t>(
      "f:mesh_denoising_cli_component", 0).first;
    const std::size_t n_components = PMP::connected_components(built, component);
    std::vector<std::size_t> turned(n_components, 0), total(n_components, 0);
    for(std::size_t f = 0; f < face_list.size(); ++f)
    {
      ++total[get(component, face_list[f])];
      turned[get(component, face_list[f])] += reversed[f];
    }
    std::vector<face_descriptor> to_turn; // whole components
    for(std::size_t f = 0; f < face_list.size(); ++f)
      if(2 * turned[get(component, face_list[f])] > total[get(component, face_list[f])])
        to_turn.push_back(face_list[f]);
    for(std::size_t c = 0; c < n_components; ++c)
      report.reversed_faces += (2 * turned[c] > total[c]) ? total[c] - turned[c] : turned[c];
    if(!to_turn.empty())
      PMP::reverse_face_orientations(to_turn, built);
    built.remove_property_map(component);
  }

  if(!CGAL::is_triangle_mesh(built))
  {
    for(auto f : faces(built))
      report.triangulated_polygons += (degree(f, built) > 3) ? 1 : 0;
    if(!PMP::triangulate_faces(built))
      throw std::invalid_argument(name + ": cannot triangulate its polygons");
  }
  report.triangles = num_faces(built);
  mesh = std::move(built);
  return report;
}

} // namespace mesh_denoising_cli

#endif // MESH_DENOISING_CLI_READ_INPUT_H
