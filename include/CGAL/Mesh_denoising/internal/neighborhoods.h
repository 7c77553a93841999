// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Face neighbourhoods on the flat mesh: faces sharing an edge (N_I) or a vertex (N_II), and the
// statistics of edge-adjacent faces that the automatic widths come from.

#ifndef CGAL_MESH_DENOISING_INTERNAL_NEIGHBORHOODS_H
#define CGAL_MESH_DENOISING_INTERNAL_NEIGHBORHOODS_H

#include <CGAL/Mesh_denoising/internal/Flat_mesh.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_denoising {
namespace internal {

// Sums over the faces that share an edge with one face, for the automatic sigma_c and radius.
struct Edge_sums
{
  std::vector<double> centroid_distance; // per face
  std::vector<Index> count;
};

// Face neighbourhoods N_I (shared edge) or N_II (shared vertex), the face itself excluded, in
// increasing face index. Both are symmetric: j in N(i) iff i in N(j). If `sums` is given, it
// receives, per face i, the sum of |c_i - c_j| over its edge neighbours j > i (each
// edge-adjacent pair once), whatever neighbourhood is built.
inline Csr face_neighbors(const Flat_mesh& m, bool vertex_neighborhood,
                          const Execution& exec = {}, Edge_sums* sums = nullptr,
                          const std::vector<Vec3>* centroids = nullptr)
{
  const std::size_t nf = m.number_of_faces();
  Csr n;
  resize_large(n.offsets, nf + 1, Index(0));
  if(sums)
  {
    sums->centroid_distance.assign(nf, 0.0);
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
          double distance = 0;
          for(std::size_t k = 0; k < found.second; ++k)
            distance += std::sqrt(squared_length((*centroids)[i] - (*centroids)[edge_items[k]]));
          sums->centroid_distance[i] = distance;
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

// Where one piece of rows_by_pieces writes its rows: a window of a buffer that the calling thread
// allocates for all pieces, as long as a bound on the piece's rows; past it (which the bound
// makes rare) a vector of its own. The threads thus allocate nothing in the common case: what a
// thread of glibc's malloc frees stays in that thread's arena, out of reach of the calling
// thread's later arrays, and growing a vector per piece on the threads raised the two-thread
// peak by about 40 bytes per face over one thread (guided defaults, nefertiti-100k; it went away
// with MALLOC_ARENA_MAX=1).
class Row_writer
{
public:
  Row_writer(Index* window, std::size_t capacity) : m_window(window), m_capacity(capacity) {}

  std::size_t size() const { return m_size; }
  Index* data() { return m_spilled ? m_spill.data() : m_window; }
  Index& operator[](std::size_t k) { return data()[k]; }
  // the items past the old size are left as they are, to be written
  void resize(std::size_t n)
  {
    if(n > m_capacity || m_spilled)
      spill(n);
    m_size = n;
  }
  void push_back(Index v)
  {
    resize(m_size + 1);
    data()[m_size - 1] = v;
  }
  template <typename Iterator>
  void append(Iterator first, Iterator last)
  {
    const std::size_t at = m_size;
    resize(m_size + std::size_t(std::distance(first, last)));
    std::copy(first, last, data() + at);
  }
  void release() { std::vector<Index>().swap(m_spill); }

private:
  void spill(std::size_t n)
  {
    if(!m_spilled)
    {
      m_spill.assign(m_window, m_window + m_size);
      m_spilled = true;
    }
    if(m_spill.size() < n)
      m_spill.resize(std::max(n, 2 * m_spill.size()));
  }

  Index* m_window;
  std::size_t m_capacity;
  std::size_t m_size = 0;
  bool m_spilled = false;
  std::vector<Index> m_spill;
};

// A Csr of `rows` rows, row r holding what append(r, out) appends to `out` (a Row_writer): fixed
// pieces of rows, each written into a window of one buffer, then copied behind one another, so
// that the arrays are the same whatever the number of threads. room(r) bounds how many items row
// r may take (more only costs a copy); pages of the buffer that no row reaches are never touched.
// Each run of pieces calls a copy of `append`, which may keep scratch space of its own.
template <typename Room, typename Append>
Csr rows_by_pieces(std::size_t rows, const Execution& exec, const Room& room, const Append& append)
{
  constexpr std::size_t piece = 4096;
  const std::size_t pieces = (rows + piece - 1) / piece;
  std::vector<std::size_t> bound(pieces + 1, 0);
  for_blocks(exec, pieces, [&](std::size_t first_piece, std::size_t last_piece) {
    for(std::size_t b = first_piece; b < last_piece; ++b)
      for(std::size_t r = b * piece; r < std::min(rows, (b + 1) * piece); ++r)
        bound[b + 1] += room(r);
  }, 1);
  for(std::size_t b = 0; b < pieces; ++b)
    bound[b + 1] += bound[b];
  Scratch<Index> buffer(bound[pieces]);
  std::vector<Row_writer> written;
  written.reserve(pieces);
  for(std::size_t b = 0; b < pieces; ++b)
    written.emplace_back(buffer.data() + bound[b], bound[b + 1] - bound[b]);
  Csr n;
  resize_large(n.offsets, rows + 1, Index(0));
  for_blocks(exec, pieces, [&](std::size_t first_piece, std::size_t last_piece) {
    Append own = append;
    for(std::size_t b = first_piece; b < last_piece; ++b)
      for(std::size_t r = b * piece; r < std::min(rows, (b + 1) * piece); ++r)
      {
        const std::size_t before = written[b].size();
        own(r, written[b]);
        n.offsets[r + 1] = Index(written[b].size() - before);
      }
  }, 1);
  for(std::size_t r = 0; r < rows; ++r)
    n.offsets[r + 1] += n.offsets[r];
  resize_large(n.items, std::size_t(n.offsets[rows]));
  for_blocks(exec, pieces, [&](std::size_t first_piece, std::size_t last_piece) {
    for(std::size_t b = first_piece; b < last_piece; ++b)
    {
      std::copy(written[b].data(), written[b].data() + written[b].size(),
                n.items.begin() + n.offsets[b * piece]);
      written[b].release();
    }
  }, 1);
  return n;
}

// Appends item(k) to `out` for the k in [b, e) where keep(k) holds, without branches: each item
// is written, then kept or not by how far the end moves (for tests that are as good as random).
template <typename Out, typename Item, typename Keep>
void append_where(Out& out, Index b, Index e, const Item& item, const Keep& keep)
{
  std::size_t size = out.size();
  out.resize(size + (e - b));
  for(Index k = b; k < e; ++k)
  {
    out[size] = item(k);
    size += keep(k) ? 1 : 0;
  }
  out.resize(size);
}

// true if the triangles t and u share a vertex
inline bool share_a_vertex(const std::array<Index, 3>& t, const std::array<Index, 3>& u)
{
  return ((u[0] == t[0]) | (u[0] == t[1]) | (u[0] == t[2]) | (u[1] == t[0]) | (u[1] == t[1]) |
          (u[1] == t[2]) | (u[2] == t[0]) | (u[2] == t[1]) | (u[2] == t[2])) != 0;
}

// Each row of the square pattern `rows` (rows in increasing order) merged with its column by
// merge(row begin, row end, column begin, column end, output), a set union or intersection.
template <typename Merge>
Csr merged_with_columns(const Csr& rows, const Merge& merge)
{
  const std::size_t n = rows.rows();
  Csr t; // the transpose, rows in increasing order
  t.offsets.assign(n + 1, 0);
  for(Index j : rows.items)
    ++t.offsets[j + 1];
  for(std::size_t i = 0; i < n; ++i)
    t.offsets[i + 1] += t.offsets[i];
  t.items.resize(rows.items.size());
  std::vector<Index> at(t.offsets.begin(), t.offsets.end() - 1);
  for(std::size_t i = 0; i < n; ++i)
    for(Index k = rows.begin(i); k < rows.end(i); ++k)
      t.items[at[rows.items[k]]++] = Index(i);
  Csr u;
  u.offsets.assign(n + 1, 0);
  for(std::size_t i = 0; i < n; ++i)
  {
    merge(rows.items.begin() + rows.begin(i), rows.items.begin() + rows.end(i),
          t.items.begin() + t.begin(i), t.items.begin() + t.end(i), std::back_inserter(u.items));
    u.offsets[i + 1] = Index(u.items.size());
  }
  return u;
}

// The radius neighbourhood of Zhang et al. (2015): f_i and the faces reachable from f_i across
// shared vertices through faces whose centroid lies within `radius` of c_i, in increasing face
// index, from the centroids given. The search starts from the vertex neighbourhood `vertex_nb`
// (N_II, face_neighbors), then expands the vertices of the faces it accepts that f_i does not
// have, each once. With `include_self` false, f_i is left out of its own row; with `symmetric`,
// the rows are completed to j in N(i) iff i in N(j) (the global scheme's operator needs a
// symmetric pattern; the search alone is not quite, since the faces on the way are measured
// from c_i).
inline Csr radius_neighbors(const Flat_mesh& m, const Csr& vertex_nb,
                            const std::vector<Vec3>& centroids, double radius, bool include_self,
                            bool symmetric, const Execution& exec = {})
{
  const std::size_t nf = m.number_of_faces();
  const double r2 = radius * radius;
  // scratch, copied for each run: the row (a few dozen items), and per face and per vertex the
  // last row that met it (sized on first use, so that the copies are empty)
  std::vector<Index> row, face_seen, vertex_seen;
  // room: twice the vertex neighbourhood (the rows at the default radius hold 0.9-1.4 times as
  // many faces in all, on the public pairs and nefertiti-100k)
  const auto room = [&](std::size_t i) { return 2 * std::size_t(vertex_nb.end(i) - vertex_nb.begin(i) + 1); };
  Csr n = rows_by_pieces(nf, exec, room, [&m, &vertex_nb, &centroids, r2, include_self, row, face_seen,
                                    vertex_seen](std::size_t i, Row_writer& out) mutable {
    constexpr Index none = ~Index(0);
    if(face_seen.empty())
    {
      face_seen.assign(m.number_of_faces(), none);
      vertex_seen.assign(m.number_of_vertices(), none);
    }
    const Index me = Index(i);
    const std::array<Index, 3>& t = m.faces[i];
    const Vec3& c = centroids[i];
    // f_i, its vertices and N_II(i) are met; the faces of N_II(i) within the radius start the
    // queue
    face_seen[i] = me;
    for(Index v : t)
      vertex_seen[v] = me;
    row.assign(1, me);
    for(Index k = vertex_nb.begin(i); k < vertex_nb.end(i); ++k)
    {
      const Index j = vertex_nb.items[k];
      face_seen[j] = me;
      if(squared_length(centroids[j] - c) <= r2)
        row.push_back(j);
    }
    for(std::size_t q = 1; q < row.size(); ++q) // the row is the queue too
      for(Index v : m.faces[row[q]])
      {
        if(vertex_seen[v] == me)
          continue;
        vertex_seen[v] = me;
        for(Index k = m.vertex_faces.begin(v); k < m.vertex_faces.end(v); ++k)
        {
          const Index j = m.vertex_faces.items[k];
          if(face_seen[j] == me)
            continue;
          face_seen[j] = me;
          if(squared_length(centroids[j] - c) <= r2)
            row.push_back(j);
        }
      }
    if(include_self)
      row.push_back(me);
    std::sort(row.begin() + 1, row.end());
    out.append(row.begin() + 1, row.end());
  });
  if(!symmetric)
    return n;
  // j in N(i) iff i in N(j): each row merged with its column
  return merged_with_columns(n, [](auto a0, auto a1, auto b0, auto b1, auto out) {
    std::set_union(a0, a1, b0, b1, out);
  });
}

// The faces that share an edge with each face (two vertices), picked from its vertex
// neighbourhood `vertex_nb` (face_neighbors with N_II), in increasing face index.
inline Csr edge_neighbors_from(const Flat_mesh& m, const Csr& vertex_nb, const Execution& exec = {})
{
  const auto room = [&](std::size_t a) { return std::size_t(vertex_nb.end(a) - vertex_nb.begin(a)); };
  return rows_by_pieces(m.number_of_faces(), exec, room, [&](std::size_t a, Row_writer& out) {
    const auto face = [&](Index k) { return vertex_nb.items[k]; };
    append_where(out, vertex_nb.begin(a), vertex_nb.end(a), face, [&](Index k) {
      int shared = 0;
      for(Index u : m.faces[a])
        for(Index v : m.faces[face(k)])
          shared += u == v;
      return shared >= 2;
    });
  });
}

// true if the faces q and r share an edge that is not constrained (Flat_mesh::crease)
inline bool joined(const Flat_mesh& m, Index q, Index r)
{
  const std::array<Index, 3>& a = m.faces[q];
  const std::array<Index, 3>& b = m.faces[r];
  bool in[3];
  for(int c = 0; c < 3; ++c)
    in[c] = a[c] == b[0] || a[c] == b[1] || a[c] == b[2];
  for(int k = 0; k < 3; ++k) // the k-th halfedge of q runs from corner k - 1 to corner k
    if(in[(k + 2) % 3] && in[k] && !(m.crease[q] & (1u << k)))
      return true;
  return false;
}

// The face across the k-th edge of face f (its k-th halfedge's, from corner k - 1 to corner k):
// no_face on a border, many_faces on an edge of three or more faces.
inline Index face_across(const Flat_mesh& m, std::size_t f, int k)
{
  const Index u = m.faces[f][(k + 2) % 3], w = m.faces[f][k];
  Index found = no_face;
  for(Index q = m.vertex_faces.begin(u); q < m.vertex_faces.end(u); ++q)
  {
    const Index g = m.vertex_faces.items[q];
    const std::array<Index, 3>& t = m.faces[g];
    if(g != Index(f) && (t[0] == w || t[1] == w || t[2] == w))
      found = found == no_face ? g : many_faces;
  }
  return found;
}

// face_across for each edge k of face f, from two loops over vertex fans instead of three: the
// fan of corner 0 holds the faces across edges 1 (corners 0-1) and 0 (corners 2-0), that of
// corner 1 the face across edge 2 (corners 1-2). A face shares an edge with f where it holds
// both of its corners, whichever corner's fan it is found in, so each entry is face_across's.
inline std::array<Index, 3> faces_across_edges(const Flat_mesh& m, std::size_t f)
{
  const std::array<Index, 3>& t = m.faces[f];
  std::array<Index, 3> found{no_face, no_face, no_face};
  auto meet = [&found](int k, Index g) { found[k] = found[k] == no_face ? g : many_faces; };
  for(Index q = m.vertex_faces.begin(t[0]); q < m.vertex_faces.end(t[0]); ++q)
  {
    const Index g = m.vertex_faces.items[q];
    if(g == Index(f))
      continue;
    const std::array<Index, 3>& u = m.faces[g];
    if(u[0] == t[1] || u[1] == t[1] || u[2] == t[1])
      meet(1, g);
    if(u[0] == t[2] || u[1] == t[2] || u[2] == t[2])
      meet(0, g);
  }
  for(Index q = m.vertex_faces.begin(t[1]); q < m.vertex_faces.end(t[1]); ++q)
  {
    const Index g = m.vertex_faces.items[q];
    const std::array<Index, 3>& u = m.faces[g];
    if(g != Index(f) && (u[0] == t[2] || u[1] == t[2] || u[2] == t[2]))
      meet(2, g);
  }
  return found;
}

// The faces across the edges of face f as faces_across_edges gives them: read from the halfedges
// where the mesh came from a halfedge graph (Flat_mesh::across), found in the vertex fans
// otherwise. In a halfedge graph an edge has two faces at most, and two faces with two common
// vertices share their edge unless the graph has two edges between those vertices, so the two
// agree but there.
inline std::array<Index, 3> across_edges(const Flat_mesh& m, std::size_t f)
{
  return m.across.empty() ? faces_across_edges(m, f) : m.across[f];
}

// Per face, face_across for each of its edges.
inline std::vector<std::array<Index, 3>> faces_across(const Flat_mesh& m, const Execution& exec)
{
  if(!m.across.empty())
    return m.across;
  std::vector<std::array<Index, 3>> across;
  resize_large(across, m.number_of_faces());
  for_blocks(exec, m.number_of_faces(), [&](std::size_t b, std::size_t e) {
    for(std::size_t f = b; f < e; ++f)
      across[f] = faces_across_edges(m, f);
  });
  return across;
}

// The neighbourhoods `rows` (rows in increasing face index, the face itself in its row or not)
// cut at the caller's constrained edges: row i keeps the faces that can be reached from f_i
// through faces of the row, each step across an edge that is not constrained. A row whose faces
// (f_i too) have no constrained edge is kept as it is. Without constrained edges, `rows` is
// returned unchanged. The search steps across the faces' edges (`across`, from faces_across),
// in time linear in the row.
inline Csr cut_at_creases(const Flat_mesh& m, Csr rows,
                          const std::vector<std::array<Index, 3>>& across,
                          const Execution& exec = {})
{
  if(m.crease.empty())
    return rows;
  // scratch, copied for each run: per face, the last row that holds it and whether it is
  // reached (sized on first use, so that the copies are empty)
  std::vector<Index> member, queue;
  std::vector<char> reached;
  const auto room = [&](std::size_t i) { return std::size_t(rows.end(i) - rows.begin(i)); };
  return rows_by_pieces(rows.rows(), exec, room, [&m, &rows, &across, member, reached,
                                            queue](std::size_t i, Row_writer& out) mutable {
    const Index b = rows.begin(i), e = rows.end(i);
    bool near = m.crease[i] != 0;
    for(Index k = b; k < e && !near; ++k)
      near = m.crease[rows.items[k]] != 0;
    if(!near)
    {
      out.append(rows.items.begin() + b, rows.items.begin() + e);
      return;
    }
    if(member.empty())
    {
      member.assign(m.number_of_faces(), no_face);
      reached.assign(m.number_of_faces(), 0);
    }
    const Index me = Index(i);
    for(Index k = b; k < e; ++k)
    {
      member[rows.items[k]] = me;
      reached[rows.items[k]] = 0;
    }
    member[i] = me;
    reached[i] = 1;
    queue.assign(1, me);
    auto reach = [&](Index r) {
      if(member[r] == me && !reached[r])
      {
        reached[r] = 1;
        queue.push_back(r);
      }
    };
    for(std::size_t q = 0; q < queue.size(); ++q)
    {
      const Index f = queue[q];
      for(int k = 0; k < 3; ++k)
      {
        if(m.crease[f] & (1u << k))
          continue;
        const Index r = across[f][k];
        if(r == many_faces) // a non-manifold edge: every face of the row on it
        {
          for(Index j = b; j < e; ++j)
            if(joined(m, f, rows.items[j]))
              reach(rows.items[j]);
        }
        else if(r != no_face)
          reach(r);
      }
    }
    for(Index k = b; k < e; ++k)
      if(reached[rows.items[k]])
        out.push_back(rows.items[k]);
  });
}

// The rows for a region (Flat_mesh::in_region): the rows of the faces outside emptied, so that
// they keep their normals, and the faces outside left out of the rows inside, so that the
// neighbourhoods stop at the region's border. (Reading the faces outside, fixed at their
// normals, was measured worse on the four public pairs tried: within three rings of the border
// it pulls the region towards the outside's noise; doc/reference.md, "Regions".) The rows stay
// symmetric where they were.
inline Csr region_rows(const Flat_mesh& m, const Csr& rows)
{
  Csr r;
  r.offsets.assign(rows.rows() + 1, 0);
  r.items.reserve(rows.items.size());
  for(std::size_t i = 0; i < rows.rows(); ++i)
  {
    if(m.in_region[i])
      for(Index k = rows.begin(i); k < rows.end(i); ++k)
        if(m.in_region[rows.items[k]])
          r.items.push_back(rows.items[k]);
    r.offsets[i + 1] = Index(r.items.size());
  }
  return r;
}

// The pairs of `rows` that are in each other's rows: j in N(i) and i in N(j), the rows in
// increasing face index (for the global scheme's symmetric pattern).
inline Csr mutual_neighbors(const Csr& rows)
{
  return merged_with_columns(rows, [](auto a0, auto a1, auto b0, auto b1, auto out) {
    std::set_intersection(a0, a1, b0, b1, out);
  });
}

// Means over the pairs of edge-adjacent faces of the input mesh.
struct Edge_adjacent_statistics
{
  double mean_centroid_distance = 0; // sigma_c when the caller gives none (Section 3)
};

// The means, from the per-face sums (added in face order, so that the result does not depend on
// the number of threads).
inline Edge_adjacent_statistics edge_adjacent_statistics(const Edge_sums& sums)
{
  double distance = 0;
  std::size_t count = 0;
  for(std::size_t i = 0; i < sums.count.size(); ++i)
  {
    distance += sums.centroid_distance[i];
    count += sums.count[i];
  }
  Edge_adjacent_statistics e;
  if(count > 0)
    e.mean_centroid_distance = distance / double(count);
  return e;
}

inline Edge_adjacent_statistics edge_adjacent_statistics(const Flat_mesh& m,
                                                         const std::vector<Vec3>& centroids,
                                                         const Execution& exec = {})
{
  Edge_sums sums;
  face_neighbors(m, false, exec, &sums, &centroids);
  return edge_adjacent_statistics(sums);
}

} // namespace internal
} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_INTERNAL_NEIGHBORHOODS_H
