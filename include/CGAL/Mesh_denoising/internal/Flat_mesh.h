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
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_denoising {
namespace internal {

using Index = std::uint32_t;

// 1/3 as a literal: CGAL compiles with -frounding-math, under which a quotient of constants is
// computed at run time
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

// e^x for x <= 0, lane by lane, in single precision: 0 below -87, else within 3e-7 relative
// plus |x| 6e-8 from rounding x to a float (so within 1.3e-6 where e^x > 1e-7). The weights
// need no more, and this form vectorises: x = k ln2 + r with |r| <= ln2/2, k read off the
// mantissa of x/ln2 + 1.5 2^23 (round to nearest), e^x = 2^k p(r) with p the degree-6 Taylor
// polynomial in Estrin's form. F is float or a vector of floats, U the matching unsigned ints.
template <typename F, typename U>
inline F exp_nonpositive_lanes(F x)
{
  const F t = x * 1.44269504f + 12582912.0f;
  const F k = t - 12582912.0f;
  const F r = (x - k * 0.693359375f) - k * -2.12194440e-4f; // ln2 in two parts
  const F r2 = r * r;
  const F p = (1.0f + r) + r2 * ((0.5f + r * 0.166666672f) +
                                 r2 * ((0.0416666679f + r * 0.00833333377f) + r2 * 0.00138888892f));
  U bits;
  std::memcpy(&bits, &t, sizeof bits);
  bits = (bits + 127u) << 23; // the low bits of t hold k; this is 2^k
  F scale;
  std::memcpy(&scale, &bits, sizeof scale);
  const F zero{};
  return x < -87.0f ? zero : scale * p;
}

// Four floats, added and scaled lane by lane: a vector of the compiler's where it has vector
// extensions (one load and one multiply-add per gathered normal), a plain struct elsewhere.
#if defined(__GNUC__)
typedef float Float4 __attribute__((vector_size(16)));
typedef std::uint32_t Uint4 __attribute__((vector_size(16)));
#else
struct Float4
{
  float v[4] = {0, 0, 0, 0};
  float& operator[](int i) { return v[i]; }
  float operator[](int i) const { return v[i]; }
  Float4& operator+=(const Float4& o)
  {
    for(int i = 0; i < 4; ++i)
      v[i] += o.v[i];
    return *this;
  }
  friend Float4 operator-(Float4 a, const Float4& b)
  {
    for(int i = 0; i < 4; ++i)
      a.v[i] -= b.v[i];
    return a;
  }
  friend Float4 operator*(float s, Float4 a)
  {
    for(int i = 0; i < 4; ++i)
      a.v[i] *= s;
    return a;
  }
};
#endif

// e[i] <- e^e[i] for i < n, n a multiple of 4, with exp_nonpositive_lanes (4 lanes at a time
// where the compiler has vector extensions; the same operations one by one elsewhere).
inline void exp_nonpositive_in_place(float* e, std::size_t n)
{
#if defined(__GNUC__)
  for(std::size_t i = 0; i < n; i += 4)
  {
    Float4 v;
    std::memcpy(&v, e + i, sizeof v);
    v = exp_nonpositive_lanes<Float4, Uint4>(v);
    std::memcpy(e + i, &v, sizeof v);
  }
#else
  for(std::size_t i = 0; i < n; ++i)
    e[i] = exp_nonpositive_lanes<float, std::uint32_t>(e[i]);
#endif
}

inline Float4 to_float4(const Vec3& v)
{
  Float4 f{};
  f[0] = float(v.x);
  f[1] = float(v.y);
  f[2] = float(v.z);
  return f;
}

inline Vec3 to_vec3(const Float4& f) { return Vec3{double(f[0]), double(f[1]), double(f[2])}; }

inline float squared_length3(const Float4& a) { return a[0] * a[0] + a[1] * a[1] + a[2] * a[2]; }

// Compressed sparse rows: the items of row r are items[offsets[r] .. offsets[r+1]).
struct Csr
{
  std::vector<Index> offsets{0};
  std::vector<Index> items;

  std::size_t rows() const { return offsets.size() - 1; }
  Index begin(std::size_t r) const { return offsets[r]; }
  Index end(std::size_t r) const { return offsets[r + 1]; }
};

// For the rows [begin, end) of `nb`, in pieces of about 512 items: exponent(i, j) gives the
// exponent (<= 0, as a double; clamped to -1000, where NaN goes too, so that it converts to a
// float) for item j of row i, then row(i, e) receives, for each row, e[k - nb.begin(i)]
// = e^exponent for its items k. The exponentials go through exp_nonpositive_in_place a piece at a
// time, so that they vectorise; each value depends on its exponent only, not on the pieces.
template <typename Exponent, typename Row>
void for_rows_with_exponentials(const Csr& nb, std::size_t begin, std::size_t end,
                                std::vector<float>& buffer, Exponent&& exponent, Row&& row)
{
  constexpr Index piece = 512;
  for(std::size_t r0 = begin; r0 < end;)
  {
    const Index k0 = nb.begin(r0);
    std::size_t r1 = r0 + 1;
    while(r1 < end && nb.end(r1) - k0 <= piece)
      ++r1;
    const std::size_t count = nb.end(r1 - 1) - k0, padded = (count + 3) & ~std::size_t(3);
    if(buffer.size() < padded)
      buffer.resize(padded);
    for(std::size_t i = r0; i < r1; ++i)
      for(Index k = nb.begin(i); k < nb.end(i); ++k)
        buffer[k - k0] = static_cast<float>(std::max(-1e3, exponent(i, nb.items[k])));
    std::fill(buffer.begin() + count, buffer.begin() + padded, 0.0f);
    exp_nonpositive_in_place(buffer.data(), padded);
    for(std::size_t i = r0; i < r1; ++i)
      row(i, buffer.data() + (nb.begin(i) - k0));
    r0 = r1;
  }
}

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
  // Calls emit(j, shares_an_edge) for each neighbour j of face i, in increasing order: a merge
  // of the three sorted vertex -> faces rows of f_i, in which a face sharing an edge with f_i
  // appears twice (once per shared vertex) and f_i itself three times.
  // (The rows are copied behind one another, each closed by a mark above every face index, so
  // that the merge runs without tests for the ends of the rows.)
  constexpr Index end_mark = std::numeric_limits<Index>::max();
  auto for_each_neighbor = [&](Index i, std::vector<Index>& rows, auto&& emit) {
    rows.clear();
    std::size_t start[3];
    for(int c = 0; c < 3; ++c)
    {
      const Index v = m.faces[i][c];
      start[c] = rows.size();
      rows.insert(rows.end(), m.vertex_faces.items.begin() + m.vertex_faces.begin(v),
                  m.vertex_faces.items.begin() + m.vertex_faces.end(v));
      rows.push_back(end_mark);
    }
    const Index* a = rows.data() + start[0];
    const Index* b = rows.data() + start[1];
    const Index* c = rows.data() + start[2];
    Index last = end_mark;
    int copies = 0;
    for(;;)
    {
      const Index j = std::min(std::min(*a, *b), *c);
      if(j == end_mark)
        break;
      const bool in_a = *a == j, in_b = *b == j, in_c = *c == j;
      a += in_a;
      b += in_b;
      c += in_c;
      const int n = int(in_a) + int(in_b) + int(in_c);
      if(j == last) // a face listed twice in one row (a degenerate face with a repeated vertex)
        copies += n;
      else
      {
        if(last != end_mark && last != i)
          emit(last, copies >= 2);
        last = j;
        copies = n;
      }
    }
    if(last != end_mark && last != i)
      emit(last, copies >= 2);
  };
  // One pass over fixed pieces of the faces, each into its own buffer, then the buffers are
  // concatenated: the same arrays whatever the number of threads.
  constexpr std::size_t piece = 4096;
  const std::size_t pieces = (nf + piece - 1) / piece;
  std::vector<std::vector<Index>> buffers(pieces);
  for_blocks(exec, pieces, [&](std::size_t first_piece, std::size_t last_piece) {
    std::vector<Index> rows;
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
        for_each_neighbor(Index(i), rows, [&](Index j, bool edge) {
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
