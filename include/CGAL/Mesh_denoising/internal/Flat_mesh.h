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

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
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
  friend Float4 operator+(Float4 a, const Float4& b) { return a += b; }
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

#if defined(__GNUC__) && defined(__SSE2__)
#define CGAL_MESH_DENOISING_FUSED_RANGE_ROWS 1
// sum_k w[k] e^(scale |normals[i] - normals[j_k]|^2) normals[j_k] over the items k in [b, e) of
// a row i with neighbours j_k = items[k], scale <= 0 (a float, finite): the bilateral sum of
// Scheme I with the range term measured on the spot. Four items at a time in SSE registers:
// their four normals are gathered once, for the exponent and for the sum, the four squared
// lengths come from one transpose, and the four exponentials from one exp_nonpositive_lanes.
// The last group of a row is filled up with its last item under a weight of zero (its weights
// are read past the row, from the next one's, and masked; at the array's end they are read one
// by one), so no index outside [b, e) is followed and nothing past the arrays is read. The
// products are added in item order, as one at a time would.
inline Float4 fused_range_sum(const Float4* normals, const Index* items, const float* w,
                              std::size_t w_size, Index b, Index e, std::size_t i, float scale)
{
  const __m128 ci = normals[i];
  __m128 sum = _mm_setzero_ps();
  for(Index k = b; k < e; k += 4)
  {
    const Index left = e - k; // >= 1
    const Index q1 = k + (left > 1 ? 1 : 0), q2 = k + (left > 2 ? 2 : 0),
                q3 = k + (left > 3 ? 3 : 0);
    const __m128 n0 = normals[items[k]], n1 = normals[items[q1]], n2 = normals[items[q2]],
                 n3 = normals[items[q3]];
    const __m128 d0 = _mm_sub_ps(n0, ci), d1 = _mm_sub_ps(n1, ci), d2 = _mm_sub_ps(n2, ci),
                 d3 = _mm_sub_ps(n3, ci);
    const __m128 s0 = _mm_mul_ps(d0, d0), s1 = _mm_mul_ps(d1, d1), s2 = _mm_mul_ps(d2, d2),
                 s3 = _mm_mul_ps(d3, d3);
    const __m128 t0 = _mm_unpacklo_ps(s0, s1), t1 = _mm_unpackhi_ps(s0, s1),
                 t2 = _mm_unpacklo_ps(s2, s3), t3 = _mm_unpackhi_ps(s2, s3);
    const __m128 l2 = _mm_add_ps(_mm_add_ps(_mm_movelh_ps(t0, t2), _mm_movehl_ps(t2, t0)),
                                 _mm_movelh_ps(t1, t3));
    const __m128 ex = exp_nonpositive_lanes<Float4, Uint4>(_mm_mul_ps(l2, _mm_set1_ps(scale)));
    // the weights of the group's items, zero in the lanes past the row's end (read from the
    // next row, but for the array's last items)
    __m128 wk;
    if(k + 4 <= w_size)
      wk = _mm_and_ps(_mm_loadu_ps(w + k),
                      _mm_castsi128_ps(_mm_cmplt_epi32(_mm_setr_epi32(0, 1, 2, 3),
                                                       _mm_set1_epi32(int(left)))));
    else
      wk = _mm_setr_ps(w[k], left > 1 ? w[q1] : 0.0f, left > 2 ? w[q2] : 0.0f,
                       left > 3 ? w[q3] : 0.0f);
    const __m128 we = _mm_mul_ps(wk, ex);
    sum = _mm_add_ps(sum, _mm_mul_ps(_mm_shuffle_ps(we, we, _MM_SHUFFLE(0, 0, 0, 0)), n0));
    sum = _mm_add_ps(sum, _mm_mul_ps(_mm_shuffle_ps(we, we, _MM_SHUFFLE(1, 1, 1, 1)), n1));
    sum = _mm_add_ps(sum, _mm_mul_ps(_mm_shuffle_ps(we, we, _MM_SHUFFLE(2, 2, 2, 2)), n2));
    sum = _mm_add_ps(sum, _mm_mul_ps(_mm_shuffle_ps(we, we, _MM_SHUFFLE(3, 3, 3, 3)), n3));
  }
  return sum;
}
#endif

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

// Reads `tm` once. Throws std::invalid_argument if a face is not a triangle. With a parallel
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
      if(CGAL::is_border(opposite(h, tm), tm))
        b |= static_cast<unsigned char>(1u << k);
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

  // vertex -> faces, by counting sort so that each row is ordered by face index: the faces cut
  // into one run per thread, each counted and then placed behind the runs before it (the rows
  // are the same for any number of runs)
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
  for_blocks(exec, chunks, [&](std::size_t c0, std::size_t c1) {
    for(std::size_t c = c0; c < c1; ++c)
      for(std::size_t f = c * per_chunk; f < std::min(nf, (c + 1) * per_chunk); ++f)
        for(Index v : m.faces[f])
          m.vertex_faces.items[count[c][v]++] = Index(f);
  }, 1);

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

// Sums over the faces that share an edge with one face, for the automatic widths.
struct Edge_sums
{
  std::vector<double> centroid_distance, normal_difference; // per face
  std::vector<Index> count;
};

// Face neighbourhoods N_I (shared edge) or N_II (shared vertex), the face itself excluded, in
// increasing face index. Both are symmetric: j in N(i) iff i in N(j). If `sums` is given, it
// receives, per face i, the sums of |c_i - c_j| and |n_i - n_j| over its edge neighbours j > i
// (each edge-adjacent pair once), whatever neighbourhood is built.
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
  // The vertex -> faces rows copied behind one another, each closed by a mark above every face
  // index, so that the merges below run without tests for the ends of the rows.
  constexpr Index end_mark = std::numeric_limits<Index>::max();
  const std::size_t nv = m.number_of_vertices();
  Scratch<Index> marked_offsets(nv), marked(m.vertex_faces.items.size() + nv);
  for_blocks(exec, nv, [&](std::size_t begin, std::size_t end) {
    for(std::size_t v = begin; v < end; ++v)
    {
      const Index b = m.vertex_faces.begin(v), e = m.vertex_faces.end(v);
      const std::size_t o = std::size_t(b) + v; // the rows before v and their marks
      marked_offsets[v] = Index(o);
      std::copy(m.vertex_faces.items.begin() + b, m.vertex_faces.items.begin() + e,
                marked.data() + o);
      marked[o + (e - b)] = end_mark;
    }
  });
  // Writes the neighbours of face i to out, in increasing order, and those after it that share
  // an edge with it to edge_out (so that each edge-adjacent pair is counted once); returns their
  // numbers. out needs room for the items of the three rows less two, edge_out for all of them.
  // A merge of the three sorted rows of the vertices of f_i, in which a face sharing an edge
  // with f_i appears twice (once per shared vertex) and f_i itself three times. It has no
  // branches but its loop: each face found is written, then kept or not by how far the write
  // position moves.
  auto neighbors_of = [&](Index i, Index* out, Index* edge_out) {
    const Index* a = marked.data() + marked_offsets[m.faces[i][0]];
    const Index* b = marked.data() + marked_offsets[m.faces[i][1]];
    const Index* c = marked.data() + marked_offsets[m.faces[i][2]];
    std::size_t count = 0, edges = 0;
    Index last = end_mark;
    unsigned copies = 0;
    for(;;)
    {
      const Index j = std::min(std::min(*a, *b), *c);
      const unsigned in_a = *a == j, in_b = *b == j, in_c = *c == j;
      a += in_a;
      b += in_b;
      c += in_c;
      // a new face closes the one before (j == last only where a degenerate face with a
      // repeated vertex is listed twice in one row)
      const bool closes = j != last && last != end_mark && last != i;
      out[count] = last;
      edge_out[edges] = last;
      count += closes && (vertex_neighborhood || copies >= 2);
      edges += closes && copies >= 2 && last > i;
      copies = (j == last ? copies : 0u) + in_a + in_b + in_c;
      last = j;
      if(j == end_mark)
        break;
    }
    return std::make_pair(count, edges);
  };
  // One pass over fixed pieces of the faces, each writing from a bound on the room its faces
  // can need (the lengths of their rows), then the pieces are copied behind one another into
  // an array of the exact size: the same arrays whatever the number of threads.
  constexpr std::size_t piece = 4096;
  const std::size_t pieces = (nf + piece - 1) / piece;
  std::vector<std::size_t> bound(pieces + 1, 0), used(pieces, 0);
  auto room_of = [&](std::size_t i) {
    std::size_t room = 0;
    for(Index v : m.faces[i])
      room += m.vertex_faces.end(v) - m.vertex_faces.begin(v);
    return room;
  };
  for_blocks(exec, pieces, [&](std::size_t first_piece, std::size_t last_piece) {
    for(std::size_t b = first_piece; b < last_piece; ++b)
      for(std::size_t i = b * piece; i < std::min(nf, (b + 1) * piece); ++i)
        bound[b + 1] += room_of(i) - 2; // f_i itself is in each of its rows: 3 items it
                                        // does not keep, less the slot written past the last
  }, 1);
  for(std::size_t b = 0; b < pieces; ++b)
    bound[b + 1] += bound[b];
  Scratch<Index> written(bound[pieces]);
  for_blocks(exec, pieces, [&](std::size_t first_piece, std::size_t last_piece) {
    std::vector<Index> edge_items;
    for(std::size_t b = first_piece; b < last_piece; ++b)
    {
      Index* items = written.data() + bound[b];
      const std::size_t end = std::min(nf, (b + 1) * piece);
      for(std::size_t i = b * piece; i < end; ++i)
      {
        const std::size_t room = room_of(i);
        if(edge_items.size() < room)
          edge_items.resize(room);
        const auto found = neighbors_of(Index(i), items + used[b], edge_items.data());
        used[b] += found.first;
        n.offsets[i + 1] = Index(found.first);
        if(sums)
        {
          double distance = 0, difference = 0;
          for(std::size_t k = 0; k < found.second; ++k)
          {
            const Index j = edge_items[k];
            distance += std::sqrt(squared_length((*centroids)[i] - (*centroids)[j]));
            difference += std::sqrt(squared_length((*normals)[i] - (*normals)[j]));
          }
          sums->centroid_distance[i] = distance;
          sums->normal_difference[i] = difference;
          sums->count[i] = Index(found.second);
        }
      }
    }
  }, 1);
  for(std::size_t i = 0; i < nf; ++i)
    n.offsets[i + 1] += n.offsets[i];
  resize_large(n.items, std::size_t(n.offsets[nf]));
  for_blocks(exec, pieces, [&](std::size_t first_piece, std::size_t last_piece) {
    for(std::size_t b = first_piece; b < last_piece; ++b)
      std::copy(written.data() + bound[b], written.data() + bound[b] + used[b],
                n.items.begin() + n.offsets[b * piece]);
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
