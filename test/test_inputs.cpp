// Awkward inputs: the command-line tool's reader (repairs and errors), and the library on holes,
// many components, seams of duplicated vertices and pinched vertices.
#include "check.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Mesh_denoising/denoise_mesh.h>
#include <CGAL/Mesh_denoising/metrics.h>

#include "../examples/cli/read_input.h"
#include "../examples/cli/write_output.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace MD = CGAL::Mesh_denoising;
namespace params = CGAL::Mesh_denoising::parameters;
namespace cli = mesh_denoising_cli;

namespace {

const std::string shipped = MESH_DENOISING_DATA_DIR;
const std::string test_data = MESH_DENOISING_TEST_DATA_DIR;

struct Soup
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> faces;

  std::string off() const
  {
    std::ostringstream s;
    s << std::setprecision(17) << "OFF\n" << points.size() << " " << faces.size() << " 0\n";
    for(const Point& p : points)
      s << p << "\n";
    for(const auto& f : faces)
    {
      s << f.size();
      for(std::size_t v : f)
        s << " " << v;
      s << "\n";
    }
    return s.str();
  }
};

Soup soup_of(const Mesh& m)
{
  Soup s;
  for(auto v : vertices(m))
    s.points.push_back(m.point(v));
  for(auto f : faces(m))
  {
    s.faces.emplace_back();
    for(auto v : vertices_around_face(halfedge(f, m), m))
      s.faces.back().push_back(std::size_t(v));
  }
  return s;
}

std::string file_contents(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

cli::Read_report read(const std::string& text, cli::Format format, Mesh& m)
{
  std::istringstream in(text);
  return cli::read_triangle_mesh(in, format, "input", m);
}

// The message of the std::invalid_argument that reading `text` throws, or "" if it reads.
std::string read_error(const std::string& text, cli::Format format = cli::Format::off)
{
  Mesh m;
  try
  {
    read(text, format, m);
  }
  catch(const std::invalid_argument& e)
  {
    CHECK(num_vertices(m) == 0 && num_faces(m) == 0);
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part)
{
  const bool found = s.find(part) != std::string::npos;
  if(!found)
    std::cerr << "  '" << s << "' does not contain '" << part << "'" << std::endl;
  return found;
}

// CGAL::is_valid_polygon_mesh, which calls an isolated vertex (no halfedge) invalid although
// Surface_mesh allows it: checked on a copy without them.
bool valid_but_for_isolated_vertices(const Mesh& m)
{
  Mesh c = m;
  for(auto v : vertices(c))
    if(c.halfedge(v) == Mesh::null_halfedge())
      c.remove_vertex(v);
  c.collect_garbage();
  return CGAL::is_valid_polygon_mesh(c, true);
}

// Isolated vertices count as border: they have no halfedge to circulate around.
bool on_border(Mesh::Vertex_index v, const Mesh& m)
{
  return m.halfedge(v) == Mesh::null_halfedge() || CGAL::is_border(v, m);
}

bool all_finite(const Mesh& m)
{
  for(auto v : vertices(m))
    if(!std::isfinite(m.point(v).x()) || !std::isfinite(m.point(v).y()) ||
       !std::isfinite(m.point(v).z()))
      return false;
  return true;
}

// Position after denoising, keyed by position before: compares results across vertex orders.
std::map<Point, Point> moves(const Mesh& before, const Mesh& after)
{
  std::map<Point, Point> r;
  for(auto v : vertices(before))
    r[before.point(v)] = after.point(v);
  return r;
}

double max_difference(const std::map<Point, Point>& a, const std::map<Point, Point>& b)
{
  if(a.size() != b.size())
    return 1e300;
  double worst = 0;
  for(const auto& [p, q] : a)
  {
    const auto it = b.find(p);
    if(it == b.end())
      return 1e300;
    worst = std::max(worst, std::sqrt(CGAL::squared_distance(q, it->second)));
  }
  return worst;
}

// A face's normal direction, by its vertex positions, for orientation comparisons.
std::map<std::array<Point, 3>, int> oriented_faces(const Mesh& m)
{
  std::map<std::array<Point, 3>, int> r;
  for(auto f : faces(m))
  {
    std::array<Point, 3> t;
    int k = 0;
    for(auto v : vertices_around_face(halfedge(f, m), m))
      t[k++] = m.point(v);
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    r[t] = 1;
  }
  return r;
}

} // namespace

TEST_CASE(reader_repairs_what_it_can)
{
  const std::string noisy_text = file_contents(shipped + "/fandisk_noisy.off");
  Mesh reference;
  const cli::Read_report clean_report = read(noisy_text, cli::Format::off, reference);
  CHECK(clean_report.notes().empty());
  CHECK(num_faces(reference) == 12946 && num_vertices(reference) == 6475);
  const Soup soup = soup_of(reference);
  const auto np = params::sigma_s(0.35).sigma_c(MD::automatic_sigmas(reference).sigma_c);
  Mesh denoised_reference = reference;
  MD::denoise_mesh(denoised_reference, np);
  const auto reference_moves = moves(reference, denoised_reference);
  const auto reference_orientation = oriented_faces(reference);

  // every face with its own three vertices: merged back into the same surface
  {
    Soup split;
    split.points.reserve(3 * soup.faces.size());
    for(const auto& f : soup.faces)
    {
      split.faces.push_back({});
      for(std::size_t v : f)
      {
        split.faces.back().push_back(split.points.size());
        split.points.push_back(soup.points[v]);
      }
    }
    Mesh m;
    const cli::Read_report r = read(split.off(), cli::Format::off, m);
    CHECK(r.merged_points == 3 * 12946 - 6475);
    CHECK(num_vertices(m) == 6475 && num_faces(m) == 12946);
    CHECK(oriented_faces(m) == reference_orientation);
    Mesh d = m;
    MD::denoise_mesh(d, np);
    CHECK(max_difference(moves(m, d), reference_moves) < 1e-12);
  }

  // a flipped patch of 200 faces turns back; so does the whole rest if the patch is the majority
  for(const bool patch_is_majority : {false, true})
  {
    Soup flipped = soup;
    for(std::size_t f = 0; f < flipped.faces.size(); ++f)
      if((f < 200) != patch_is_majority)
        std::reverse(flipped.faces[f].begin(), flipped.faces[f].end());
    Mesh m;
    const cli::Read_report r = read(flipped.off(), cli::Format::off, m);
    CHECK(r.reversed_faces == 200);
    CHECK(contains(r.notes().at(0), "200 triangles were reversed"));
    if(patch_is_majority)
    {
      // the file's majority orientation is the reverse of the reference's; denoising does not care
      Mesh turned = reference;
      CGAL::Polygon_mesh_processing::reverse_face_orientations(turned);
      CHECK(oriented_faces(m) == oriented_faces(turned));
    }
    else
      CHECK(oriented_faces(m) == reference_orientation);
    Mesh d = m;
    MD::denoise_mesh(d, np);
    CHECK(max_difference(moves(m, d), reference_moves) < 1e-12);
  }

  // a non-manifold edge (a fin on an edge), a pinched vertex, a repeated face, a degenerate face,
  // an isolated vertex, a polygon with a doubled vertex
  {
    Soup awkward = soup;
    const std::size_t n = awkward.points.size();
    const auto& f0 = soup.faces[0];
    awkward.points.push_back(Point(1, 1, 1));                    // n: the fin's apex
    awkward.faces.push_back({f0[0], f0[1], n});
    awkward.points.push_back(Point(-1, -1, -1));                 // n+1, n+2: a triangle pinned at
    awkward.points.push_back(Point(-1, -2, -1));                 // a vertex of the surface
    awkward.faces.push_back({soup.faces[500][0], n + 1, n + 2});
    awkward.faces.push_back(soup.faces[100]);                    // repeated face
    awkward.faces.push_back({f0[0], f0[0], f0[1]});              // degenerate face
    awkward.points.push_back(Point(5, 5, 5));                    // n+3: isolated
    awkward.faces.push_back({soup.faces[7][0], soup.faces[7][1], soup.faces[7][1], soup.faces[7][2]});
    Mesh m;
    const cli::Read_report r = read(awkward.off(), cli::Format::off, m);
    CHECK(r.duplicate_polygons == 2); // the repeated face and the doubled-vertex copy of face 7
    CHECK(r.dropped_polygons == 1);
    CHECK(r.split_points >= 3);       // the fin's edge (2 vertices) and the pinned vertex
    CHECK(r.isolated_points == 1);
    CHECK(num_faces(m) == 12946 + 2);
    CHECK(valid_but_for_isolated_vertices(m) && CGAL::is_triangle_mesh(m));
    Mesh d = m;
    MD::denoise_mesh(d, params::sigma_s(0.35));
    CHECK(all_finite(d));
    bool isolated_stays = false;
    for(auto v : vertices(m))
      if(m.point(v) == Point(5, 5, 5))
        isolated_stays = d.point(v) == Point(5, 5, 5);
    CHECK(isolated_stays);
  }

  // quads: a cube in OBJ, triangulated
  {
    Mesh m;
    const cli::Read_report r = read(file_contents(test_data + "/cube_quads.obj"), cli::Format::obj, m);
    CHECK(r.triangulated_polygons == 6 && num_faces(m) == 12 && num_vertices(m) == 8);
    CHECK(contains(r.notes().at(0), "6 polygons with more than 3 vertices were triangulated"));
  }

  // PLY (ASCII and binary), STL (ASCII and binary) and binary OFF of the same mesh read back the same
  {
    std::ostringstream ply(std::ios::binary), ply_ascii, stl_ascii, stl_binary(std::ios::binary);
    CGAL::IO::set_binary_mode(ply); // a stream's mode, not the named parameter, decides
    CGAL::IO::set_binary_mode(stl_binary);
    // binary OFF, which CGAL's write_OFF does not write: big-endian counts, float coordinates,
    // then each face's vertex count, indices and number of colour components
    std::string off_binary = "OFF BINARY\n";
    auto append = [&off_binary](std::uint32_t v) {
      for(int k = 3; k >= 0; --k)
        off_binary += char((v >> (8 * k)) & 0xff);
    };
    for(std::size_t n : {std::size_t(num_vertices(reference)), std::size_t(num_faces(reference)), std::size_t(0)})
      append(std::uint32_t(n));
    for(auto v : vertices(reference))
      for(int k = 0; k < 3; ++k)
      {
        const float x = float(reference.point(v)[k]);
        std::uint32_t bits;
        std::memcpy(&bits, &x, 4);
        append(bits);
      }
    for(auto f : faces(reference))
    {
      append(3);
      for(auto v : vertices_around_face(halfedge(f, reference), reference))
        append(std::uint32_t(v));
      append(0);
    }
    CHECK(CGAL::IO::write_PLY(ply, reference));
    CHECK(CGAL::IO::write_PLY(ply_ascii, reference, CGAL::parameters::stream_precision(17)));
    CHECK(CGAL::IO::write_STL(stl_ascii, reference, CGAL::parameters::use_binary_mode(false)
                                                      .stream_precision(17)));
    CHECK(CGAL::IO::write_STL(stl_binary, reference));
    CHECK(stl_binary.str().size() == 84 + 50 * 12946);
    for(const auto& [text, format] : {std::pair{ply.str(), cli::Format::ply},
                                      std::pair{ply_ascii.str(), cli::Format::ply},
                                      std::pair{stl_ascii.str(), cli::Format::stl}})
    {
      Mesh m;
      const cli::Read_report r = read(text, format, m);
      CHECK(r.notes().empty());
      CHECK(num_faces(m) == 12946 && num_vertices(m) == 6475);
      CHECK(oriented_faces(m) == reference_orientation);
    }
    // binary STL and OFF store floats: same topology, positions to float precision
    for(const auto& [text, format] : {std::pair{stl_binary.str(), cli::Format::stl},
                                      std::pair{off_binary, cli::Format::off}})
    {
      Mesh m;
      CHECK(read(text, format, m).notes().empty());
      CHECK(num_faces(m) == 12946 && num_vertices(m) == 6475);
    }
  }
  return 0;
}

TEST_CASE(reader_rejects_what_it_cannot_use)
{
  const std::string noisy_text = file_contents(shipped + "/fandisk_noisy.off");
  CHECK(contains(read_error(""), "is empty"));
  CHECK(contains(read_error("this is not a mesh\n\x01\x02\x03"), "not a valid OFF file"));
  CHECK(contains(read_error(noisy_text.substr(0, noisy_text.size() / 2)), "truncated"));
  CHECK(contains(read_error(noisy_text.substr(0, noisy_text.size() / 2), cli::Format::ply),
                 "not a valid PLY file"));
  CHECK(contains(read_error("OFF\n2000000000 1 0\n0 0 0\n"), "more than the file can hold"));
  {
    // PLY list lengths, which the reader would allocate before reading a single index
    const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                               "property float y\nproperty float z\nelement face 1\n"
                               "property list ";
    const std::string points = "end_header\n0 0 0\n1 0 0\n0 1 0\n";
    CHECK(read_error(header + "uchar int vertex_indices\n" + points + "3 0 1 2\n", cli::Format::ply)
              .empty());
    for(const auto& [types, face, message] :
        {std::tuple{"uint int", "4000000000 0 1 2",
                    "face 0, property 'vertex_indices': a list of 4000000000 items, more than"},
         std::tuple{"int int", "-1 0 1 2", "a negative list length"},
         std::tuple{"uchar int", "300 0 1 2", "a list length too large for its type"},
         std::tuple{"uchar int", "3 0 1 2.5", "'2.5' is not a number of its type"}})
      CHECK(contains(read_error(header + types + " vertex_indices\n" + points + face + "\n",
                                cli::Format::ply),
                     message));
    // the same in binary: a length of 1.75e9 ints in a file of a hundred bytes
    std::string binary = header + "int int vertex_indices\n" + "end_header\n";
    binary.replace(binary.find("ascii"), 5, "binary_little_endian");
    auto append = [&binary](std::uint32_t v) { // little-endian, whatever the host
      for(int k = 0; k < 4; ++k)
        binary += char((v >> (8 * k)) & 0xff);
    };
    for(float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f})
    {
      std::uint32_t bits;
      std::memcpy(&bits, &x, 4);
      append(bits);
    }
    for(std::uint32_t v : {1750000000u, 0u, 1u, 2u})
      append(v);
    CHECK(contains(read_error(binary, cli::Format::ply), "a list of 1750000000 items, more than"));
    binary.replace(binary.size() - 16, 4, "\x03\0\0\0", 4);
    CHECK(read_error(binary, cli::Format::ply).empty());
    // cut short: the reader would take a length from past the end
    CHECK(contains(read_error(binary.substr(0, binary.size() - 14), cli::Format::ply),
                   "face 0, property 'vertex_indices': the file ends there"));
    // a second format line, which the reader would ignore
    std::string twice = binary;
    twice.insert(twice.find("element"), "format ascii 1.0\n");
    CHECK(contains(read_error(twice, cli::Format::ply), "unknown header line 'format ascii 1.0'"));
  }
  {
    // binary OFF (big-endian): a face that claims a billion vertices, then the same face right
    std::string off = "OFF BINARY\n";
    auto append = [&off](std::uint32_t v) {
      for(int k = 3; k >= 0; --k)
        off += char((v >> (8 * k)) & 0xff);
    };
    for(std::uint32_t v : {3u, 1u, 0u})
      append(v);
    for(float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f})
    {
      std::uint32_t bits;
      std::memcpy(&bits, &x, 4);
      append(bits);
    }
    const std::size_t face = off.size();
    for(std::uint32_t v : {1000000000u, 0u, 1u, 2u, 0u})
      append(v);
    CHECK(contains(read_error(off), "the number of vertices of face 0: 1000000000, more than the rest"));
    off[face] = off[face + 1] = off[face + 2] = '\0';
    off[face + 3] = '\3';
    CHECK(read_error(off).empty());
    CHECK(contains(read_error("C" + off), "only plain 'OFF BINARY' is read"));
    CHECK(contains(read_error(off.substr(0, off.size() - 6)), "not a valid binary OFF file"));
  }
  CHECK(contains(read_error("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "has no faces"));
  CHECK(contains(read_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"), "not a valid OFF file"));
  CHECK(contains(read_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", cli::Format::obj),
                 "not a valid OBJ file"));
  {
    // a binary STL triangle with a NaN coordinate: text formats cannot even spell one
    std::string stl(80, ' ');
    const std::uint32_t count = 1;
    stl.append(reinterpret_cast<const char*>(&count), 4);
    const float values[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, std::nanf(""), 0};
    stl.append(reinterpret_cast<const char*>(values), sizeof values);
    stl.append(2, '\0');
    CHECK(contains(read_error(stl, cli::Format::stl), "has a coordinate that is not a finite number"));
  }
  CHECK(contains(read_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 0 1\n"),
                 "no face with 3 distinct vertices"));
  CHECK(contains(read_error("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", cli::Format::stl),
                 "has no faces"));
  return 0;
}

// The library, on a mesh with a hole, a second copy of itself, 40 separate triangles, a seam of
// duplicated vertices and a pinched vertex: components do not interact, borders stay.
TEST_CASE(holes_components_seams_and_pinched_vertices)
{
  Mesh noisy;
  {
    std::ifstream in(shipped + "/fandisk_noisy.off");
    cli::read_triangle_mesh(in, cli::Format::off, "fandisk_noisy.off", noisy);
  }
  const Soup base = soup_of(noisy);
  const double extent = 2.0; // fandisk spans about [-1, 1]

  // the base with a hole: the faces around a few vertices removed
  Soup holed;
  holed.points = base.points;
  std::set<std::size_t> removed_vertices{100, 101, 102, 2000};
  for(const auto& f : base.faces)
    if(std::none_of(f.begin(), f.end(), [&](std::size_t v) { return removed_vertices.count(v); }))
      holed.faces.push_back(f);

  auto append = [](Soup& s, const Soup& part, const Vector& shift) {
    const std::size_t offset = s.points.size();
    for(const Point& p : part.points)
      s.points.push_back(p + shift);
    for(auto f : part.faces)
    {
      for(std::size_t& v : f)
        v += offset;
      s.faces.push_back(f);
    }
  };
  Soup all = holed;
  append(all, base, Vector(3 * extent, 0, 0));
  for(int k = 0; k < 40; ++k) // separate triangles
    append(all, Soup{{Point(0, 0, 0), Point(0.01, 0, 0), Point(0, 0.01, 0.001 * k)}, {{0, 1, 2}}},
           Vector(-2 * extent, 0.05 * k, 0));
  // a fan of four triangles split along a seam of two duplicated vertices, and two triangles that
  // share only a vertex (pinched)
  append(all, Soup{{Point(0, 0, 0), Point(1, 0, 0.1), Point(0, 1, -0.1), Point(-1, 0, 0.1),
                    Point(0, -1, -0.1), Point(0, 0, 0), Point(1, 0, 0.1), Point(3, 0, 0),
                    Point(4, 1, 0), Point(4, 0, 1), Point(2, 1, 0), Point(2, 0, 1)},
                   {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {5, 4, 6}, {7, 8, 9}, {7, 10, 11}}},
         Vector(0, -3 * extent, 0));

  auto build = [](const Soup& s) {
    Mesh m;
    for(const Point& p : s.points)
      m.add_vertex(p);
    for(const auto& f : s.faces)
    {
      const auto face = m.add_face(Mesh::Vertex_index(std::uint32_t(f[0])),
                                   Mesh::Vertex_index(std::uint32_t(f[1])),
                                   Mesh::Vertex_index(std::uint32_t(f[2])));
      CHECK(face != Mesh::null_face());
    }
    return m;
  };
  Mesh whole = build(all);
  CHECK(valid_but_for_isolated_vertices(whole));
  Soup shifted;
  append(shifted, base, Vector(3 * extent, 0, 0));
  const Mesh copy_alone = build(shifted);
  const Mesh holed_alone = build(holed);
  const double sigma_c = MD::automatic_sigmas(noisy).sigma_c;

  for(const MD::Scheme scheme : {MD::Scheme::local, MD::Scheme::global})
  {
    // every parameter given: the automatic ones are chosen per mesh, from its own noise level;
    // and without the fold-over repair, whose bounds are from the whole mesh's noise level and
    // mean edge length too (with it, the holed base came out 1.7e-5 of the extent from itself
    // alone)
    const auto np = params::sigma_s(0.35).sigma_c(sigma_c).scheme(scheme).number_of_iterations(5)
                      .lambda(0.01).repair_fold_overs(false);
    Mesh w = whole, c = copy_alone, h = holed_alone;
    MD::denoise_mesh(w, np);
    MD::denoise_mesh(c, np);
    MD::denoise_mesh(h, np);
    CHECK(all_finite(w));
    // the copy and the holed base move as they do alone, up to rounding: the flat arrays are in
    // a spatial order (Flat_mesh), which is not the same within a component when the others are
    // there, so sums run in another order, and the range weights amplify the difference over the
    // iterations: measured 2.3e-9 and 8.9e-9 of the extent (copy, holed base). The global solve
    // stops at a residual relative to the whole system, so it agrees to the solver's tolerance
    // only: measured 3.8e-6 of the extent
    const double tolerance = scheme == MD::Scheme::local ? 1e-7 : 1e-4;
    double copy_diff = 0, holed_diff = 0, border_move = 0, small_move = 0;
    const std::size_t holed_n = holed.points.size(), base_n = base.points.size();
    for(std::size_t i = 0; i < holed_n; ++i)
    {
      const Mesh::Vertex_index v{std::uint32_t(i)};
      holed_diff = std::max(holed_diff, std::sqrt(CGAL::squared_distance(w.point(v), h.point(v))));
      if(on_border(v, whole))
        border_move = std::max(border_move, std::sqrt(CGAL::squared_distance(w.point(v), whole.point(v))));
    }
    for(std::size_t i = 0; i < base_n; ++i)
      copy_diff = std::max(copy_diff, std::sqrt(CGAL::squared_distance(
                                        w.point(Mesh::Vertex_index(std::uint32_t(holed_n + i))),
                                        c.point(Mesh::Vertex_index(std::uint32_t(i))))));
    for(std::size_t i = holed_n + base_n; i < all.points.size(); ++i)
    {
      const Mesh::Vertex_index v{std::uint32_t(i)};
      small_move = std::max(small_move, std::sqrt(CGAL::squared_distance(w.point(v), whole.point(v))));
    }
    std::cout << (scheme == MD::Scheme::local ? "local" : "global")
              << ": copy differs by " << copy_diff << ", holed base by " << holed_diff
              << ", border and seam vertices moved by " << border_move + small_move << std::endl;
    CHECK(copy_diff < tolerance * extent);
    CHECK(holed_diff < tolerance * extent);
    // every vertex of the separate triangles, the seam and the pinched pair is on a border
    CHECK(border_move == 0 && small_move == 0);
    // the hole's border is a border, and the interior did move
    double interior_move = 0;
    for(std::size_t i = 0; i < holed_n; ++i)
    {
      const Mesh::Vertex_index v{std::uint32_t(i)};
      interior_move = std::max(interior_move, std::sqrt(CGAL::squared_distance(w.point(v), whole.point(v))));
    }
    CHECK(interior_move > 1e-3);
  }
  return 0;
}

// The tool's OFF and OBJ writer: the positions read back bit for bit (the shortest decimal of each
// double), through CGAL's readers and the tool's own, with the faces in order; face colours in
// OFF; and the numbering skips removed vertices.
TEST_CASE(writer_keeps_every_bit)
{
  Mesh m;
  const double awkward[] = {1.0 / 3.0, -0.1, 1e-300, 2.2250738585072014e-308, 1e22,
                            -123456.789012345678, 0.0, -0.0, 0.30000000000000004, 7.0};
  std::vector<Mesh::Vertex_index> v;
  Mesh::Vertex_index gone;
  for(int i = 0; i < 12; ++i)
  {
    if(i == 5)
      gone = m.add_vertex(Point(5, 5, 5)); // removed below: not written, the others numbered without it
    v.push_back(m.add_vertex(Point(awkward[i % 10], awkward[(i + 3) % 10] + i, awkward[(i + 7) % 10] - i)));
  }
  for(int i = 0; i + 2 < 12; i += 2)
    m.add_face(v[i], v[i + 1], v[i + 2]);
  m.add_face(v[11], v[0], v[10]);
  m.remove_vertex(gone);
  auto colour = m.add_property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
  int k = 0;
  for(auto f : faces(m))
  {
    colour[f] = CGAL::IO::Color(static_cast<unsigned char>(10 * k), 200, static_cast<unsigned char>(255 - k));
    ++k;
  }
  Soup expected = soup_of(m); // raw indices: the ones after the removed vertex move down by one
  for(auto& f : expected.faces)
    for(std::size_t& i : f)
      i -= i > std::size_t(gone) ? 1 : 0;
  for(bool obj : {false, true})
  {
    std::ostringstream out;
    CHECK(cli::write_ascii(out, m, obj));
    const std::string text = out.str();
    // CGAL's soup reader, then the tool's checked reader
    std::istringstream in(text);
    std::vector<Point> points;
    std::vector<std::vector<std::size_t>> polygons;
    CHECK(obj ? CGAL::IO::read_OBJ(in, points, polygons) : CGAL::IO::read_OFF(in, points, polygons));
    bool same = points.size() == expected.points.size();
    for(std::size_t i = 0; same && i < points.size(); ++i)
      same = points[i] == expected.points[i] &&
             std::signbit(points[i].x()) == std::signbit(expected.points[i].x());
    CHECK(same);
    CHECK(polygons == expected.faces);
    Mesh back;
    read(text, obj ? cli::Format::obj : cli::Format::off, back);
    CHECK(num_faces(back) == num_faces(m) && num_vertices(back) == 12);
    if(!obj) // the first face: its indices, then its colour
    {
      std::istringstream lines(text);
      std::string line;
      for(int skip = 0; skip < 2 + 12; ++skip)
        std::getline(lines, line);
      std::getline(lines, line);
      const auto& f = expected.faces[0];
      CHECK(line == "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " +
                      std::to_string(f[2]) + " 0 200 255");
    }
  }
  return 0;
}

// The tool's OBJ parser reads what CGAL's read_OBJ reads, the same way: signs, exponents, extra
// values after a vertex's three, "i/t/n" items, negative (relative) indices, comments, ignored
// statements, CRLF line ends; and rejects what it rejects.
TEST_CASE(obj_parser_reads_as_cgal_does)
{
  const std::string valid[] = {
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
    "# a comment\nv +1 -2 .5\nv 1e3 2 3 0.5 extra\nv 0 0 0\r\nvt 0 0\nvn 0 0 1\ng part\n"
    "usemtl x\nf 1/1/1 2//1 -1\r\n  \n\nf -3 -2 -1 1\n",
    "v 1 2 3\nv 4 5 6\nv 7 8 9\nf 1 2 3 a 4\nf\nf 3 2 1 # behind\n",
    "v 1 2 3\nv 4 5 6\nv 7 8 9\nf 1 2 4\n"}; // index 4 of 3 vertices: let through, as CGAL does
  const std::string invalid[] = {
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "v 0 0\nf 1 1 1\n", "v 0 0 0\nbogus 1\nf 1 1 1\n",
    "v 0 0 0\n", "f 1 2 3\n", "v 1e999 0 0\nf 1 1 1\n", "v 0 0 0\nf -5 1 1\n", "v1 0 0 0\nf 1 1 1\n"};
  for(const std::string* texts : {valid, invalid})
    for(std::size_t k = 0; k < (texts == valid ? std::size(valid) : std::size(invalid)); ++k)
    {
      std::vector<Point> p1, p2;
      std::vector<std::vector<std::size_t>> f1, f2;
      std::istringstream a(texts[k]), b(texts[k]);
      const bool ours = cli::internal::read_obj(a, std::streamoff(texts[k].size()), p1, f1);
      const bool theirs = CGAL::IO::read_OBJ(b, p2, f2, CGAL::parameters::verbose(false));
      CHECK(ours == (texts == valid) && theirs == ours);
      if(ours)
        CHECK(p1 == p2 && f1 == f2);
    }
  return 0;
}

int main(int argc, char** argv) { return test::main(argc, argv); }
