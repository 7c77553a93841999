// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The one bridge between a generic face graph and the flat arrays that every kernel works on.

#ifndef CGAL_MESH_DENOISING_INTERNAL_FLAT_MESH_H
#define CGAL_MESH_DENOISING_INTERNAL_FLAT_MESH_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_denoising {
namespace internal {

using Index = std::uint32_t;

struct Vec3
{
  double x = 0, y = 0, z = 0;

  Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
  friend Vec3 operator+(Vec3 a, const Vec3& b) { return a += b; }
  friend Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
  friend double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
  friend Vec3 cross(const Vec3& a, const Vec3& b)
  {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  }
  friend double squared_length(const Vec3& a) { return dot(a, a); }
};

// Normalises `v`; a vector of zero or non-finite length is returned unchanged, as `false`.
inline bool normalize(Vec3& v)
{
  const double l = std::sqrt(squared_length(v));
  if(!(l > 0) || !std::isfinite(l))
    return false;
  v = (1.0 / l) * v;
  return true;
}

// Compressed sparse rows: the items of row r are items[offsets[r] .. offsets[r+1]).
struct Csr
{
  std::vector<Index> offsets{0};
  std::vector<Index> items;

  std::size_t rows() const { return offsets.size() - 1; }
  Index begin(std::size_t r) const { return offsets[r]; }
  Index end(std::size_t r) const { return offsets[r + 1]; }
};

// A triangle mesh as flat arrays, indexed like the source mesh's vertex and face index maps.
struct Flat_mesh
{
  std::vector<Vec3> points;
  std::vector<std::array<Index, 3>> faces;
  std::vector<char> is_fixed;   // per vertex: on an open boundary, or constrained by the caller
  Csr vertex_faces;             // vertex -> incident faces, in increasing face index

  std::size_t number_of_vertices() const { return points.size(); }
  std::size_t number_of_faces() const { return faces.size(); }
};

// Reads `tm` once. Throws std::invalid_argument if a face is not a triangle.
template <typename TriangleMesh, typename VertexPointMap, typename VertexIndexMap,
          typename FaceIndexMap, typename VertexConstrainedMap>
Flat_mesh make_flat_mesh(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim,
                         FaceIndexMap fim, VertexConstrainedMap vcm)
{
  Flat_mesh m;
  const std::size_t nv = num_vertices(tm);
  const std::size_t nf = num_faces(tm);
  m.points.resize(nv);
  m.is_fixed.assign(nv, 0);
  m.faces.resize(nf);

  for(auto v : vertices(tm))
  {
    const Index i = static_cast<Index>(get(vim, v));
    const auto& p = get(vpm, v);
    m.points[i] = Vec3{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    // an isolated vertex has no halfedge to circulate around; it has no face to follow either
    const bool isolated = halfedge(v, tm) == boost::graph_traits<TriangleMesh>::null_halfedge();
    m.is_fixed[i] = (isolated || get(vcm, v) || CGAL::is_border(v, tm)) ? 1 : 0;
  }

  for(auto f : faces(tm))
  {
    const Index fi = static_cast<Index>(get(fim, f));
    int k = 0;
    for(auto v : vertices_around_face(halfedge(f, tm), tm))
    {
      if(k == 3)
        throw std::invalid_argument("Mesh_denoising: the mesh has a face that is not a triangle");
      m.faces[fi][k++] = static_cast<Index>(get(vim, v));
    }
    if(k != 3)
      throw std::invalid_argument("Mesh_denoising: the mesh has a face that is not a triangle");
  }

  // vertex -> faces, by counting sort so that each row is ordered by face index
  m.vertex_faces.offsets.assign(nv + 1, 0);
  for(const auto& f : m.faces)
    for(Index v : f)
      ++m.vertex_faces.offsets[v + 1];
  for(std::size_t v = 0; v < nv; ++v)
    m.vertex_faces.offsets[v + 1] += m.vertex_faces.offsets[v];
  m.vertex_faces.items.resize(3 * nf);
  std::vector<Index> fill(m.vertex_faces.offsets.begin(), m.vertex_faces.offsets.end() - 1);
  for(Index f = 0; f < nf; ++f)
    for(Index v : m.faces[f])
      m.vertex_faces.items[fill[v]++] = f;
  return m;
}

// Face neighbourhoods N_I (shared edge) or N_II (shared vertex), the face itself excluded, in
// increasing face index. Both are symmetric: j in N(i) iff i in N(j).
inline Csr face_neighbors(const Flat_mesh& m, bool vertex_neighborhood)
{
  Csr n;
  const std::size_t nf = m.number_of_faces();
  n.offsets.reserve(nf + 1);
  std::vector<Index> ring;
  for(Index i = 0; i < nf; ++i)
  {
    ring.clear();
    for(Index v : m.faces[i])
      for(Index k = m.vertex_faces.begin(v); k < m.vertex_faces.end(v); ++k)
        if(m.vertex_faces.items[k] != i)
          ring.push_back(m.vertex_faces.items[k]);
    std::sort(ring.begin(), ring.end());
    // a face sharing an edge with f_i appears twice in `ring` (once per shared vertex)
    for(std::size_t a = 0; a < ring.size();)
    {
      std::size_t b = a;
      while(b < ring.size() && ring[b] == ring[a])
        ++b;
      if(vertex_neighborhood || b - a >= 2)
        n.items.push_back(ring[a]);
      a = b;
    }
    n.offsets.push_back(static_cast<Index>(n.items.size()));
  }
  return n;
}

inline void compute_face_normals_and_centroids(const Flat_mesh& m, const std::vector<Vec3>& x,
                                               std::vector<Vec3>& normals,
                                               std::vector<Vec3>& centroids,
                                               std::vector<double>* areas)
{
  const std::size_t nf = m.number_of_faces();
  normals.resize(nf);
  centroids.resize(nf);
  if(areas)
    areas->resize(nf);
  for(std::size_t f = 0; f < nf; ++f)
  {
    const Vec3& a = x[m.faces[f][0]];
    const Vec3& b = x[m.faces[f][1]];
    const Vec3& c = x[m.faces[f][2]];
    Vec3 n = cross(b - a, c - a);
    if(areas)
      (*areas)[f] = 0.5 * std::sqrt(squared_length(n));
    if(!normalize(n))
      n = Vec3{};
    normals[f] = n;
    centroids[f] = (1.0 / 3.0) * (a + b + c);
  }
}

} // namespace internal
} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_INTERNAL_FLAT_MESH_H
