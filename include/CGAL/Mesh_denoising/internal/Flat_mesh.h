// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The one bridge between a generic face graph and the flat arrays that every kernel works on.

#ifndef CGAL_MESH_DENOISING_INTERNAL_FLAT_MESH_H
#define CGAL_MESH_DENOISING_INTERNAL_FLAT_MESH_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <CGAL/Mesh_denoising/internal/arithmetic.h>
#include <CGAL/Mesh_denoising/internal/parallel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_denoising {
namespace internal {

// A triangle mesh as flat arrays, in a spatial order: the faces sorted along a Morton curve
// through their centroids, the vertices in the order the sorted faces first use them (a vertex
// of no face after them, in index order). Neighbours then lie near each other in memory, whatever
// order the source mesh has (one made by subdivision or remeshing has a poor one); every
// neighbourhood kernel gathers less from far away. `vertex(i)` and `face(i)` give the flat index
// of the source's vertex or face of index i (its vertex or face index map).
struct Flat_mesh
{
  std::vector<Vec3> points;
  std::vector<std::array<Index, 3>> faces;
  std::vector<char> is_fixed;   // per vertex: on an open boundary, constrained by the caller,
                                // or with a face outside the region (restrict_to_region)
  Csr vertex_faces;             // vertex -> incident faces, in increasing face index
  std::vector<unsigned char> vertex_corners; // per entry of vertex_faces: the vertex's corner
                                             // (0, 1 or 2) in that face
  // Per face, the face across the edge of its k-th halfedge (from corner k - 1 to corner k), or
  // no_face on a border: from the halfedges where the mesh was read from a halfedge graph
  // (make_flat_mesh), empty otherwise (faces_across_edges then finds them in the vertex fans).
  std::vector<std::array<Index, 3>> across;
  std::vector<Index> vertex_at; // source vertex index -> flat index
  std::vector<Index> face_at;   // source face index -> flat index
  // The caller's constrained edges (edge_is_constrained_map, read_creases), empty without them.
  // Per face, bit k set if the edge of its k-th halfedge (from corner k - 1 to corner k) is
  // constrained; per vertex, the other ends of its two constrained edges for a vertex on exactly
  // two (no_vertex for the others), and whether a vertex is where a crease ends or three or more
  // meet (a junction).
  std::vector<unsigned char> crease;
  std::vector<std::array<Index, 2>> crease_line;
  std::vector<char> crease_junction;
  // The region of the overloads with a face range, per face (empty: the whole mesh). The faces
  // outside keep their normals, and only the vertices whose faces are all inside move.
  std::vector<char> in_region;

  std::size_t number_of_vertices() const { return points.size(); }
  std::size_t number_of_faces() const { return faces.size(); }
  Index vertex(std::size_t source) const { return vertex_at[source]; }
  Index face(std::size_t source) const { return face_at[source]; }
};

constexpr Index no_vertex = ~Index(0);
constexpr Index no_face = ~Index(0), many_faces = ~Index(1);

// 21 bits of x spread to every third bit of the result.
inline std::uint64_t spread_bits(std::uint64_t x)
{
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

// Puts `m`, read in the source's order (with `border`, per face, alongside, and m.across if it is
// not empty), in the spatial order of Flat_mesh, and records where each source vertex and face
// went. The order depends on the positions and the source order only (ties go to the lower
// source index).
inline void sort_spatially(Flat_mesh& m, std::vector<unsigned char>& border, const Execution& exec)
{
  const std::size_t nv = m.points.size(), nf = m.faces.size();
  Vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for(const Vec3& p : m.points)
  {
    lo = Vec3{std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = Vec3{std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  const double to_grid = extent > 0 ? 2097151.0 / extent : 0.0;
  auto cell = [&](double v, double l) {
    return std::uint64_t(std::min(2097151.0, std::max(0.0, (v - l) * to_grid)));
  };
  std::vector<std::pair<std::uint64_t, Index>> key;
  resize_large(key, nf);
  for_blocks(exec, nf, [&](std::size_t b, std::size_t e) {
    for(std::size_t f = b; f < e; ++f)
    {
      const std::array<Index, 3>& t = m.faces[f];
      const Vec3 c = one_third * (m.points[t[0]] + m.points[t[1]] + m.points[t[2]]);
      key[f] = {spread_bits(cell(c.x, lo.x)) | spread_bits(cell(c.y, lo.y)) << 1 |
                  spread_bits(cell(c.z, lo.z)) << 2,
                Index(f)};
    }
  });
  std::sort(key.begin(), key.end());
  constexpr Index unset = ~Index(0);
  m.vertex_at.assign(nv, unset);
  resize_large(m.face_at, nf);
  Index next = 0;
  for(std::size_t k = 0; k < nf; ++k)
  {
    const Index f = key[k].second;
    m.face_at[f] = Index(k);
    for(Index v : m.faces[f])
      if(m.vertex_at[v] == unset)
        m.vertex_at[v] = next++;
  }
  for(std::size_t v = 0; v < nv; ++v)
    if(m.vertex_at[v] == unset)
      m.vertex_at[v] = next++;
  std::vector<Vec3> points;
  std::vector<char> fixed(nv);
  resize_large(points, nv);
  for(std::size_t v = 0; v < nv; ++v)
  {
    points[m.vertex_at[v]] = m.points[v];
    fixed[m.vertex_at[v]] = m.is_fixed[v];
  }
  std::vector<std::array<Index, 3>> faces;
  std::vector<unsigned char> bits(nf);
  resize_large(faces, nf);
  for(std::size_t k = 0; k < nf; ++k)
  {
    const Index f = key[k].second;
    for(int c = 0; c < 3; ++c)
      faces[k][c] = m.vertex_at[m.faces[f][c]];
    bits[k] = border[f];
  }
  if(!m.across.empty())
  {
    std::vector<std::array<Index, 3>> across;
    resize_large(across, nf);
    for(std::size_t k = 0; k < nf; ++k)
      for(int c = 0; c < 3; ++c)
      {
        const Index g = m.across[key[k].second][c];
        across[k][c] = g == no_face ? no_face : m.face_at[g];
      }
    m.across.swap(across);
  }
  m.points.swap(points);
  m.is_fixed.swap(fixed);
  m.faces.swap(faces);
  border.swap(bits);
}

// vertex -> faces of `m` with each entry's corner (vertex_faces, vertex_corners), by counting
// sort so that each row is ordered by face index: the faces cut into one run per thread, each
// counted and then placed behind the runs before it (the rows are the same for any number of
// runs, and one run without `exec`).
inline void build_vertex_faces(Flat_mesh& m, const Execution& exec = {})
{
  const std::size_t nf = m.faces.size(), nv = m.points.size();
  const std::size_t chunks = std::min<std::size_t>(thread_count(exec), 16),
                    per_chunk = (nf + chunks - 1) / chunks;
  std::vector<std::vector<Index>> count(chunks);
  for_blocks(exec, chunks, [&](std::size_t c0, std::size_t c1) {
    for(std::size_t c = c0; c < c1; ++c)
    {
      count[c].assign(nv, 0);
      for(std::size_t f = c * per_chunk; f < std::min(nf, (c + 1) * per_chunk); ++f)
        for(Index v : m.faces[f])
          ++count[c][v];
    }
  }, 1);
  resize_large(m.vertex_faces.offsets, nv + 1, Index(0));
  for(std::size_t v = 0; v < nv; ++v)
  {
    Index total = 0;
    for(std::size_t c = 0; c < chunks; ++c)
      total += count[c][v];
    m.vertex_faces.offsets[v + 1] = m.vertex_faces.offsets[v] + total;
  }
  for_blocks(exec, nv, [&](std::size_t begin, std::size_t end) {
    for(std::size_t v = begin; v < end; ++v)
    {
      Index at = m.vertex_faces.offsets[v]; // count[c][v] becomes where run c writes row v
      for(std::size_t c = 0; c < chunks; ++c)
      {
        const Index k = count[c][v];
        count[c][v] = at;
        at += k;
      }
    }
  });
  resize_large(m.vertex_faces.items, 3 * nf);
  resize_large(m.vertex_corners, 3 * nf);
  for_blocks(exec, chunks, [&](std::size_t c0, std::size_t c1) {
    for(std::size_t c = c0; c < c1; ++c)
      for(std::size_t f = c * per_chunk; f < std::min(nf, (c + 1) * per_chunk); ++f)
        for(int i = 0; i < 3; ++i)
        {
          const Index k = count[c][m.faces[f][i]]++;
          m.vertex_faces.items[k] = Index(f);
          m.vertex_corners[k] = static_cast<unsigned char>(i);
        }
  }, 1);
}

// Reads `tm` once, in the spatial order (sort_spatially). Throws std::invalid_argument if a face is not a triangle. With a parallel
// `exec`, the descriptors are first listed in arrays (a FaceListGraph's ranges need not be
// random access) and the maps are read from several threads.
template <typename TriangleMesh, typename VertexPointMap, typename VertexIndexMap,
          typename FaceIndexMap, typename VertexConstrainedMap>
Flat_mesh make_flat_mesh(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim,
                         FaceIndexMap fim, VertexConstrainedMap vcm, const Execution& exec = {})
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  Flat_mesh m;
  const std::size_t nv = num_vertices(tm);
  const std::size_t nf = num_faces(tm);
  resize_large(m.points, nv);
  m.is_fixed.assign(nv, 0);
  resize_large(m.faces, nf);
  resize_large(m.across, nf);
  // per face: bit k set if the opposite of its k-th halfedge is a border halfedge
  std::vector<unsigned char> border(nf, 0);
  bool not_triangle = false;

  auto read_vertex = [&](vertex_descriptor v) {
    const Index i = static_cast<Index>(get(vim, v));
    const auto& p = get(vpm, v);
    m.points[i] = Vec3{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    if(get(vcm, v))
      m.is_fixed[i] = 1;
  };
  // false if the face is not a triangle
  auto read_face = [&](face_descriptor f) {
    const Index fi = static_cast<Index>(get(fim, f));
    int k = 0;
    unsigned char b = 0;
    for(auto h : halfedges_around_face(halfedge(f, tm), tm))
    {
      if(k == 3)
        return false;
      m.faces[fi][k] = static_cast<Index>(get(vim, target(h, tm)));
      const auto o = opposite(h, tm);
      if(CGAL::is_border(o, tm))
      {
        b |= static_cast<unsigned char>(1u << k);
        m.across[fi][k] = no_face;
      }
      else
        m.across[fi][k] = static_cast<Index>(get(fim, face(o, tm)));
      ++k;
    }
    border[fi] = b;
    return k == 3;
  };
  if(exec.parallel)
  {
    const std::vector<vertex_descriptor> vd(vertices(tm).begin(), vertices(tm).end());
    const std::vector<face_descriptor> fd(faces(tm).begin(), faces(tm).end());
    std::vector<char> bad(fd.size(), 0);
    for_blocks(exec, vd.size(), [&](std::size_t b, std::size_t e) {
      for(std::size_t i = b; i < e; ++i)
        read_vertex(vd[i]);
    });
    for_blocks(exec, fd.size(), [&](std::size_t b, std::size_t e) {
      for(std::size_t i = b; i < e; ++i)
        bad[i] = !read_face(fd[i]);
    });
    not_triangle = std::find(bad.begin(), bad.end(), char(1)) != bad.end();
  }
  else
  {
    for(auto v : vertices(tm))
      read_vertex(v);
    for(auto f : faces(tm))
      if(!read_face(f))
      {
        not_triangle = true;
        break;
      }
  }
  if(not_triangle)
    throw std::invalid_argument("Mesh_denoising: the mesh has a face that is not a triangle");
  sort_spatially(m, border, exec);
  build_vertex_faces(m, exec);

  // A vertex is on an open boundary if one of its edges is; found from the faces' halfedges,
  // which reaches every fan of a pinched vertex: the k-th halfedge of a face runs from its
  // corner k - 1 to its corner k. A vertex of no face has nothing to follow and is fixed too.
  for(std::size_t f = 0; f < nf; ++f)
    if(border[f])
      for(int k = 0; k < 3; ++k)
        if(border[f] & (1u << k))
        {
          m.is_fixed[m.faces[f][k]] = 1;
          m.is_fixed[m.faces[f][(k + 2) % 3]] = 1;
        }
  for(std::size_t v = 0; v < nv; ++v)
    if(m.vertex_faces.begin(v) == m.vertex_faces.end(v))
      m.is_fixed[v] = 1;
  return m;
}

// Reads the caller's constrained edges `ecm` (a readable edge property map of `tm`) into `m`,
// made from `tm` by make_flat_mesh with the face index map `fim`: the crease bits of the faces,
// the crease lines of the vertices on two constrained edges and the junctions. Nothing is stored
// if no edge is constrained.
template <typename TriangleMesh, typename EdgeConstrainedMap, typename FaceIndexMap>
void read_creases(const TriangleMesh& tm, EdgeConstrainedMap ecm, FaceIndexMap fim, Flat_mesh& m)
{
  using edge_descriptor = typename boost::graph_traits<TriangleMesh>::edge_descriptor;
  using Key = typename boost::property_traits<EdgeConstrainedMap>::key_type;
  static_assert(std::is_same<Key, edge_descriptor>::value,
                "edge_is_constrained_map must be a property map whose key is the mesh's "
                "edge_descriptor");
  const std::size_t nf = m.number_of_faces(), nv = m.number_of_vertices();
  std::vector<unsigned char> bits(nf, 0);
  bool any = false;
  for(auto f : faces(tm))
  {
    unsigned char b = 0;
    int k = 0;
    for(auto h : halfedges_around_face(halfedge(f, tm), tm))
    {
      if(get(ecm, edge(h, tm)))
        b |= static_cast<unsigned char>(1u << k);
      ++k;
    }
    bits[m.face(static_cast<std::size_t>(get(fim, f)))] = b;
    any = any || b != 0;
  }
  if(!any)
    return;
  // the constrained edges, each once, as (lower, higher) vertex
  std::vector<std::pair<Index, Index>> edges;
  for(std::size_t f = 0; f < nf; ++f)
    for(int k = 0; k < 3; ++k)
      if(bits[f] & (1u << k))
      {
        const Index u = m.faces[f][(k + 2) % 3], v = m.faces[f][k];
        edges.emplace_back(std::min(u, v), std::max(u, v));
      }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<unsigned> count(nv, 0);
  m.crease_line.assign(nv, {no_vertex, no_vertex});
  auto add = [&](Index v, Index other) {
    if(count[v] < 2)
      m.crease_line[v][count[v]] = other;
    ++count[v];
  };
  for(const auto& e : edges)
    if(e.first != e.second)
    {
      add(e.first, e.second);
      add(e.second, e.first);
    }
  m.crease_junction.assign(nv, 0);
  for(std::size_t v = 0; v < nv; ++v)
    if(count[v] != 2)
    {
      m.crease_line[v] = {no_vertex, no_vertex};
      m.crease_junction[v] = count[v] != 0;
    }
  m.crease.swap(bits);
}

// Restricts `m` to the region `mask` (per source face index, 1 inside): records it per face and
// fixes every vertex of a face outside, so that only the vertices whose faces are all inside
// move (those on the region's border stay).
inline void restrict_to_region(const std::vector<char>& mask, Flat_mesh& m)
{
  m.in_region.assign(m.number_of_faces(), 0);
  for(std::size_t f = 0; f < mask.size(); ++f)
    m.in_region[m.face(f)] = mask[f] != 0;
  for(std::size_t f = 0; f < m.number_of_faces(); ++f)
    if(!m.in_region[f])
      for(Index v : m.faces[f])
        m.is_fixed[v] = 1;
}

// The faces outside the region of `m` (if any) given back their normals `input` in `out`.
inline void keep_outside_normals(const Flat_mesh& m, const std::vector<Vec3>& input,
                                 std::vector<Vec3>& out)
{
  for(std::size_t f = 0; f < m.in_region.size(); ++f)
    if(!m.in_region[f])
      out[f] = input[f];
}

// The unit normal (zero for a degenerate face), the centroid and the area of face f at the
// positions x.
struct Face_geometry
{
  Vec3 normal, centroid;
  double area;
};

// Face f's normal at the positions x, times twice its area.
inline Vec3 area_normal(const Flat_mesh& m, const std::vector<Vec3>& x, std::size_t f)
{
  const std::array<Index, 3>& t = m.faces[f];
  return cross(x[t[1]] - x[t[0]], x[t[2]] - x[t[0]]);
}

// The mean edge length of m at the positions x, each face's three edges counted (an inner edge
// twice); 0 for a mesh without faces.
inline double mean_edge_length(const Flat_mesh& m, const std::vector<Vec3>& x)
{
  double sum = 0;
  for(const auto& t : m.faces)
    for(int k = 0; k < 3; ++k)
      sum += std::sqrt(squared_length(x[t[k]] - x[t[(k + 1) % 3]]));
  return m.faces.empty() ? 0.0 : sum / double(3 * m.faces.size());
}

inline Face_geometry face_geometry(const Flat_mesh& m, const std::vector<Vec3>& x, std::size_t f)
{
  const Vec3& a = x[m.faces[f][0]];
  const Vec3& b = x[m.faces[f][1]];
  const Vec3& c = x[m.faces[f][2]];
  Face_geometry g{area_normal(m, x, f), one_third * (a + b + c), 0.0};
  g.area = 0.5 * std::sqrt(squared_length(g.normal));
  if(!normalize(g.normal))
    g.normal = Vec3{};
  return g;
}

inline void compute_face_normals_and_centroids(const Flat_mesh& m, const std::vector<Vec3>& x,
                                               std::vector<Vec3>& normals,
                                               std::vector<Vec3>& centroids,
                                               std::vector<double>* areas,
                                               const Execution& exec = {})
{
  const std::size_t nf = m.number_of_faces();
  resize_large(normals, nf);
  resize_large(centroids, nf);
  if(areas)
    resize_large(*areas, nf);
  for_blocks(exec, nf, [&](std::size_t begin, std::size_t end) {
    for(std::size_t f = begin; f < end; ++f)
    {
      const Face_geometry g = face_geometry(m, x, f);
      normals[f] = g.normal;
      centroids[f] = g.centroid;
      if(areas)
        (*areas)[f] = g.area;
    }
  });
}

} // namespace internal
} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_INTERNAL_FLAT_MESH_H
