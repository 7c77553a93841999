// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The one bridge between a generic face graph and the flat arrays that every kernel works on.

#ifndef CGAL_MESH_DENOISING_INTERNAL_FLAT_MESH_H
#define CGAL_MESH_DENOISING_INTERNAL_FLAT_MESH_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <CGAL/Mesh_denoising/internal/parallel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_denoising {
namespace internal {

using Index = std::uint32_t;

// 1/3 as a literal (see exp_nonpositive on -frounding-math)
constexpr double one_third = 0.33333333333333331;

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

// e^x for x <= 0, to about 4e-14 relative (0 below -708), without a library call: the filters
// evaluate one per neighbour and iteration. x = (64 m + j) ln2/64 + r with |r| <= ln2/128, so
// e^x = 2^m 2^(j/64) e^r: the exponent bits, a table of 2^(j/64), and a degree-4 Taylor
// polynomial of e^r. The constants are written out: CGAL compiles with -frounding-math, under
// which a quotient of constants would be computed at run time.
inline double exp_nonpositive(double x)
{
  static constexpr double two_to_j_64[64] = {
    1.0, 1.0108892860517005, 1.0218971486541166, 1.0330248790212284,
    1.0442737824274138, 1.0556451783605572, 1.0671404006768237, 1.0787607977571199,
    1.0905077326652577, 1.102382583307841, 1.1143867425958924, 1.1265216186082418,
    1.1387886347566916, 1.1511892299529827, 1.1637248587775775, 1.1763969916502812,
    1.189207115002721, 1.202156731452703, 1.215247359980469, 1.22848053610687,
    1.241857812073484, 1.255380757024691, 1.2690509571917332, 1.2828700160787783,
    1.2968395546510096, 1.3109612115247644, 1.3252366431597413, 1.339667524053303,
    1.3542555469368927, 1.3690024229745905, 1.383909881963832, 1.3989796725383112,
    1.4142135623730951, 1.42961333839197, 1.4451808069770467, 1.460917794180647,
    1.4768261459394993, 1.4929077282912648, 1.5091644275934228, 1.5255981507445384,
    1.5422108254079407, 1.559004400237837, 1.5759808451078865, 1.593142151342267,
    1.6104903319492543, 1.6280274218573478, 1.645755478153965, 1.6636765803267364,
    1.681792830507429, 1.7001063537185235, 1.718619298122478, 1.7373338352737062,
    1.7562521603732995, 1.7753764925265212, 1.7947090750031072, 1.8142521755003989,
    1.8340080864093424, 1.8539791250833855, 1.8741676341103, 1.8945759815869656,
    1.9152065613971474, 1.9360617934922943, 1.9571441241754002, 1.978456026387951,
  };
  if(!(x > -708.0))
    return 0.0;
  const long long k = static_cast<long long>(x * 92.33248261689366 - 0.5); // round(x 64 / ln2)
  const double kd = static_cast<double>(k);
  // ln2/64 in two parts; the first has trailing zero bits, so k times it is exact
  const double r = (x - kd * 0.010830424260348082) - kd * 4.3590106387089914e-10;
  const long long j = k & 63;
  const long long m = (k - j) / 64;
  const double p =
    1.0 + r * (1.0 + r * (0.5 + r * (1.6666666666666666e-01 + r * 4.1666666666666664e-02)));
  const std::uint64_t bits = static_cast<std::uint64_t>(m + 1023) << 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return scale * (two_to_j_64[j] * p);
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
  resize_large(m.points, nv);
  m.is_fixed.assign(nv, 0);
  resize_large(m.faces, nf);

  for(auto v : vertices(tm))
  {
    const Index i = static_cast<Index>(get(vim, v));
    const auto& p = get(vpm, v);
    m.points[i] = Vec3{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    if(get(vcm, v))
      m.is_fixed[i] = 1;
  }

  // A vertex is on an open boundary if one of its edges is; found from the faces' halfedges,
  // which reaches every fan of a pinched vertex. A vertex of no face has nothing to follow and
  // is fixed too.
  std::vector<char> in_face(nv, 0);
  for(auto f : faces(tm))
  {
    const Index fi = static_cast<Index>(get(fim, f));
    int k = 0;
    for(auto h : halfedges_around_face(halfedge(f, tm), tm))
    {
      if(k == 3)
        throw std::invalid_argument("Mesh_denoising: the mesh has a face that is not a triangle");
      const Index v = static_cast<Index>(get(vim, target(h, tm)));
      m.faces[fi][k++] = v;
      in_face[v] = 1;
      if(CGAL::is_border(opposite(h, tm), tm))
      {
        m.is_fixed[v] = 1;
        m.is_fixed[get(vim, source(h, tm))] = 1;
      }
    }
    if(k != 3)
      throw std::invalid_argument("Mesh_denoising: the mesh has a face that is not a triangle");
  }
  for(std::size_t v = 0; v < nv; ++v)
    if(!in_face[v])
      m.is_fixed[v] = 1;

  // vertex -> faces, by counting sort so that each row is ordered by face index
  m.vertex_faces.offsets.assign(nv + 1, 0);
  for(const auto& f : m.faces)
    for(Index v : f)
      ++m.vertex_faces.offsets[v + 1];
  for(std::size_t v = 0; v < nv; ++v)
    m.vertex_faces.offsets[v + 1] += m.vertex_faces.offsets[v];
  resize_large(m.vertex_faces.items, 3 * nf);
  std::vector<Index> fill(m.vertex_faces.offsets.begin(), m.vertex_faces.offsets.end() - 1);
  for(Index f = 0; f < nf; ++f)
    for(Index v : m.faces[f])
      m.vertex_faces.items[fill[v]++] = f;
  return m;
}

// Sums over the faces that share an edge with one face, for the automatic widths.
struct Edge_sums
{
  std::vector<double> centroid_distance, normal_difference; // per face
  std::vector<Index> count;
};

// Face neighbourhoods N_I (shared edge) or N_II (shared vertex), the face itself excluded, in
// increasing face index. Both are symmetric: j in N(i) iff i in N(j). If `sums` is given, it
// receives, per face, the sums of |c_i - c_j| and |n_i - n_j| over its edge neighbours, whatever
// neighbourhood is built.
inline Csr face_neighbors(const Flat_mesh& m, bool vertex_neighborhood,
                          const Execution& exec = {}, Edge_sums* sums = nullptr,
                          const std::vector<Vec3>* centroids = nullptr,
                          const std::vector<Vec3>* normals = nullptr)
{
  const std::size_t nf = m.number_of_faces();
  Csr n;
  resize_large(n.offsets, nf + 1, Index(0));
  if(sums)
  {
    sums->centroid_distance.assign(nf, 0.0);
    sums->normal_difference.assign(nf, 0.0);
    sums->count.assign(nf, 0);
  }
  // Calls emit(j, shares_an_edge) for each neighbour j of face i, in increasing order.
  auto for_each_neighbor = [&](Index i, std::vector<Index>& ring, auto&& emit) {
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
      emit(ring[a], b - a >= 2);
      a = b;
    }
  };
  // One pass over fixed pieces of the faces, each into its own buffer, then the buffers are
  // concatenated: the same arrays whatever the number of threads.
  constexpr std::size_t piece = 4096;
  const std::size_t pieces = (nf + piece - 1) / piece;
  std::vector<std::vector<Index>> buffers(pieces);
  for_blocks(exec, pieces, [&](std::size_t first_piece, std::size_t last_piece) {
    std::vector<Index> ring;
    for(std::size_t b = first_piece; b < last_piece; ++b)
    {
      std::vector<Index>& items = buffers[b];
      items.reserve(16 * piece);
      const std::size_t end = std::min(nf, (b + 1) * piece);
      for(std::size_t i = b * piece; i < end; ++i)
      {
        const std::size_t before = items.size();
        double distance = 0, difference = 0;
        Index edge_count = 0;
        for_each_neighbor(Index(i), ring, [&](Index j, bool edge) {
          if(vertex_neighborhood || edge)
            items.push_back(j);
          if(sums && edge)
          {
            distance += std::sqrt(squared_length((*centroids)[i] - (*centroids)[j]));
            difference += std::sqrt(squared_length((*normals)[i] - (*normals)[j]));
            ++edge_count;
          }
        });
        n.offsets[i + 1] = Index(items.size() - before);
        if(sums)
        {
          sums->centroid_distance[i] = distance;
          sums->normal_difference[i] = difference;
          sums->count[i] = edge_count;
        }
      }
    }
  }, 1);
  for(std::size_t i = 0; i < nf; ++i)
    n.offsets[i + 1] += n.offsets[i];
  resize_large(n.items, std::size_t(n.offsets[nf]));
  for_blocks(exec, pieces, [&](std::size_t first_piece, std::size_t last_piece) {
    for(std::size_t b = first_piece; b < last_piece; ++b)
    {
      std::copy(buffers[b].begin(), buffers[b].end(), n.items.begin() + n.offsets[b * piece]);
      std::vector<Index>().swap(buffers[b]);
    }
  }, 1);
  return n;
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
    const Vec3& a = x[m.faces[f][0]];
    const Vec3& b = x[m.faces[f][1]];
    const Vec3& c = x[m.faces[f][2]];
    Vec3 n = cross(b - a, c - a);
    if(areas)
      (*areas)[f] = 0.5 * std::sqrt(squared_length(n));
    if(!normalize(n))
      n = Vec3{};
    normals[f] = n;
    centroids[f] = one_third * (a + b + c);
  }
  });
}

} // namespace internal
} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_INTERNAL_FLAT_MESH_H
