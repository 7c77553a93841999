// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The vertex update of Sun, Rosin, Martin and Langbein (TVCG 2007): moves the vertices so that
// the faces fit given normals.

#ifndef CGAL_MESH_DENOISING_INTERNAL_VERTEX_UPDATE_H
#define CGAL_MESH_DENOISING_INTERNAL_VERTEX_UPDATE_H

#include <CGAL/Mesh_denoising/parameters.h>
#include <CGAL/Mesh_denoising/internal/Flat_mesh.h>
#include <CGAL/Mesh_denoising/internal/neighborhoods.h>
#include <CGAL/Mesh_denoising/internal/noise_level.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace CGAL {
namespace Mesh_denoising {
namespace internal {

// Scales down the steps of the vertices of faces that the step would invert (turn their normal
// by more than 90 degrees): halved, up to 8 times, then zeroed until no face inverts. A face of
// zero area before the step cannot invert.
inline void limit_steps(const Flat_mesh& m, const std::vector<Vec3>& x, std::vector<Vec3>& step)
{
  const std::size_t nv = m.number_of_vertices();
  std::vector<double> scale(nv, 1.0);
  std::vector<char> marked(nv, 0);
  auto inverted = [&](const std::array<Index, 3>& t) {
    const Vec3 before = cross(x[t[1]] - x[t[0]], x[t[2]] - x[t[0]]);
    auto moved = [&](Index v) { return x[v] + scale[v] * step[v]; };
    const Vec3 after = cross(moved(t[1]) - moved(t[0]), moved(t[2]) - moved(t[0]));
    return squared_length(before) > 0 && dot(before, after) <= 0;
  };
  for(int round = 0;; ++round)
  {
    bool any = false;
    std::fill(marked.begin(), marked.end(), 0);
    for(const auto& t : m.faces)
      if(inverted(t))
      {
        any = true;
        for(Index v : t)
          if(!marked[v])
          {
            marked[v] = 1;
            scale[v] = round < 8 ? 0.5 * scale[v] : 0.0;
          }
      }
    if(!any)
      break;
  }
  for(std::size_t v = 0; v < nv; ++v)
    step[v] = scale[v] * step[v];
}

// A face that bridges a gap, as a scanner's triangulation lays them across holes in its range
// image: an edge longer than gap_edge_length times the root mean square of the mesh's edges
// (each counted once per face it borders), and gap_elongation times as long as the face is high
// over it. Its centroid is not near its vertices in any sense the tangential term's umbrella
// step means: it lies far along the gap, and drew each of them towards it, after which the normal
// term folded the small faces around them. So the vertices of such faces take the tangential step
// only where a face around them is folded against its target, and then towards the mean of the
// centroids of their other faces (none where they have no other), in the fold sweep's iterations
// too: the rest of the time their ring is one-sided, as a border vertex's is, and the umbrella
// step would draw them into the mesh (0.49 against 0.17 mean edge lengths from where the update alone leaves them, on average,
// on bunny-scan-bun000 where they always take it). Measured on the raw scans (doc/results.md,
// "Fold-overs"): bunny-scan-bun000 came out with 60 folded faces with the repair and 31 without
// it, and now 19 with it (23 in the input); rabbit 3 and now 0, as without the repair. Noise does
// not make such faces: on the benchmark's 72 cases the rule changes the output of four models
// only, by at most 0.33% of E_v.
constexpr double gap_edge_length = 3.0;
constexpr double gap_elongation = 8.0;

// The faces of m that bridge a gap at the positions x (see gap_edge_length), and the vertices of
// those faces: 1 per face and per vertex; both empty where there is none.
struct Gap_faces
{
  std::vector<char> face, vertex;
};

inline Gap_faces gap_faces(const Flat_mesh& m, const std::vector<Vec3>& x)
{
  Gap_faces gap;
  const std::size_t nf = m.number_of_faces();
  if(nf == 0)
    return gap;
  // the longest squared edge of each face, and the mean square of the edges
  std::vector<float> longest(nf);
  double total = 0;
  for(std::size_t f = 0; f < nf; ++f)
  {
    const auto& t = m.faces[f];
    const double a = squared_length(x[t[1]] - x[t[0]]), b = squared_length(x[t[2]] - x[t[1]]),
                 c = squared_length(x[t[0]] - x[t[2]]);
    total += a + b + c;
    longest[f] = float(std::max(a, std::max(b, c)));
  }
  const double long2 = gap_edge_length * gap_edge_length * total / (3.0 * double(nf));
  for(std::size_t f = 0; f < nf; ++f)
  {
    if(!(double(longest[f]) > long2))
      continue;
    const auto& t = m.faces[f];
    const Vec3 a = x[t[1]] - x[t[0]], b = x[t[2]] - x[t[1]], c = x[t[0]] - x[t[2]];
    const double l2 = std::max(squared_length(a), std::max(squared_length(b), squared_length(c)));
    // the longest edge over the height on it: l^2 / |2A|
    if(l2 > long2 && l2 > gap_elongation * std::sqrt(squared_length(cross(a, c))))
    {
      if(gap.face.empty())
      {
        gap.face.assign(nf, 0);
        gap.vertex.assign(m.number_of_vertices(), 0);
      }
      gap.face[f] = 1;
      gap.vertex[t[0]] = gap.vertex[t[1]] = gap.vertex[t[2]] = 1;
    }
  }
  return gap;
}

// The repair's bounds. The tangential steps unfold: a vertex takes them only while a face around
// it is folded against its target (drift_fraction), so that once its faces are unfolded it stays
// where the unfolding left it. (Letting it move on within the length its steps took it, as an
// earlier version did, changed the E_v of the 72 cases of the benchmark by 0.34% at most, their
// geometric mean by under 0.01%, and left 0.4% fewer faces flipped and 1.1% more folded, at a
// tenth of the vertex stage on nefertiti-100k; doc/results.md, "Fold-overs".) Everywhere else the umbrella step would be remeshing, which moves the vertices off the surface
// the targets define: with the clean mesh's own normals as targets (benchmark/repair_effect
// --true-normals), on sharp-sphere gaussian-0.1 the vertex update with the steps bounded by twice
// the noise level instead came out at 1.079 times the E_v without the repair, and 1.193 times
// the face-sampled distance. Measured against the bounds of 0.5, 1, 1.5 and 2 times the noise
// level on the benchmark in doc/results.md, "Fold-overs".
//
// The fold sweep moves no vertex farther than noise_sweep_factor nu mean edge lengths (nu, the
// noise level of estimate_noise, in mean edge lengths) from where the iterations left it, but the
// vertices of faces folded beyond doubt (folded_against_most; those of such faces folded against
// their own target too stay bounded, as they move in the whole plane of their targets, see
// sweep_folds): a sweep on the clean sharp-sphere otherwise flattens its thin fins, which the fold
// test reads as folded (doc/reference.md, "Bounded by the noise").
constexpr double noise_sweep_factor = 1.5;

// The bounds of the repair on m, from the positions x of the input and its noise level nu (in
// mean edge lengths; a negative nu: no sweep bound), in the units of x; HUGE_VAL: none.
struct Repair_bounds
{
  double tangential = 0;   // on a vertex's tangential steps summed, but where it unfolds
  double sweep = HUGE_VAL; // on a vertex's move in the fold sweep
};

inline Repair_bounds repair_bounds(const Flat_mesh& m, const std::vector<Vec3>& x, double nu)
{
  Repair_bounds b;
  if(m.number_of_faces() == 0 || !(nu >= 0))
    return b;
  b.sweep = noise_sweep_factor * nu * mean_edge_length(m, x);
  return b;
}

// What a call of update_vertices does besides the iterations of Sun et al.
struct Vertex_update
{
  unsigned iterations = 0;
  bool prevent_inversions = false; // see limit_steps
  bool repair_fold_overs = false;  // the tangential term and the fold sweep, see update_vertices
  // no vertex ends farther than this from its position in `input` (the positions the whole
  // pipeline started from, which may differ from those of this call's x); HUGE_VAL: no bound
  double maximum_displacement = HUGE_VAL;
  const std::vector<Vec3>* input = nullptr;
  Crease_motion creases = Crease_motion::fit; // how the vertices of constrained edges move
  bool sweep_folds = true; // with repair_fold_overs: end with the fold sweep (sweep_folds)
  // with repair_fold_overs: the faces that bridge a gap (gap_faces); nullptr: found by the call,
  // at `input` (or at x where no input is given)
  const Gap_faces* gaps = nullptr;
  // with repair_fold_overs: the input's noise level nu in mean edge lengths (estimate_noise),
  // for the bounds (repair_bounds); negative: update_vertices measures it on m where it measures
  // the bounds
  double noise_level = -1;
  // with repair_fold_overs: the bound on a vertex's tangential steps summed over a call of
  // update_vertices_once, but where it unfolds a face; and the
  // bound on a vertex's move in the fold sweep (Repair_bounds; HUGE_VAL: none); negative:
  // update_vertices measures them at `input` (or at x where no input is given)
  double tangential_bound = -1, sweep_bound = -1;
  // no vertex v ends farther than (*anchor_bound)[v] from its position in `anchor` (the fold
  // sweep's bound; HUGE_VAL: none), as far as maximum_displacement allows, which comes first
  const std::vector<Vec3>* anchor = nullptr;
  const std::vector<double>* anchor_bound = nullptr;
  // with repair_fold_overs: per vertex, 1 where the tangential term moves it in the whole plane
  // normal to the sum of its targets rather than in the directions free_directions leaves (the
  // fold sweep's, for the vertices of faces folded beyond doubt); nullptr: none
  const std::vector<char>* in_plane = nullptr;
};

// Moves x back onto the ball of radius `bound` around `from` where it lies outside.
inline void keep_within(Vec3& x, const Vec3& from, double bound)
{
  const Vec3 r = x - from;
  const double l2 = squared_length(r);
  if(l2 > bound * bound)
    x = from + (bound / std::sqrt(l2)) * r;
}

constexpr std::size_t free_block = 32; // the vertices free_directions takes at a time

// The tangential term's free directions at a vertex: P = (I - M)^128 for M = 1/|F(v)| sum n n^T
// over its faces' target normals (xx, xy, xz, yy, yz, zz). M has trace 1 and eigenvalues in
// [0, 1], so P keeps the eigenvectors of M with the factor (1 - lambda)^128: 1 along directions
// no normal has a component in; 0 along a single normal (lambda 1); 1e-4 across a crease of 30
// degrees between two equal fans (lambda 0.067), 0.11 across one of 15 degrees, 0.38 across one
// of 10; about 0 at a corner (three lambdas of about 1/3). It is smooth in the normals, needs no
// eigen-decomposition, and is the same for n and -n, so a folded face's reversed target does not
// change the plane its vertices move in. (The power was measured on the public pairs: 64 lets
// vertices on the sharp sphere's weak creases slide, 256 unfolds too little; doc/reference.md.)
//
// free_directions computes P for the `count` (at most `block`) vertices from `m` into `out`, the
// vertices side by side in each operation so that the squarings vectorise (block 1: one vertex,
// the same bits).
template <std::size_t block = free_block>
inline void free_directions(const std::array<double, 7>* m, std::size_t count,
                            std::array<double, 6>* out)
{
  alignas(64) double p[6][block], a[6][block];
  for(std::size_t i = 0; i < block; ++i)
  {
    const std::array<double, 7>& q = m[i < count ? i : 0];
    p[0][i] = 1 - q[0]; p[1][i] = -q[1]; p[2][i] = -q[2];
    p[3][i] = 1 - q[3]; p[4][i] = -q[4]; p[5][i] = 1 - q[5];
  }
  for(int k = 0; k < 7; ++k) // square 7 times: the 128th power
  {
    std::memcpy(a, p, sizeof a);
    for(std::size_t i = 0; i < block; ++i)
    {
      p[0][i] = a[0][i] * a[0][i] + a[1][i] * a[1][i] + a[2][i] * a[2][i];
      p[1][i] = a[0][i] * a[1][i] + a[1][i] * a[3][i] + a[2][i] * a[4][i];
      p[2][i] = a[0][i] * a[2][i] + a[1][i] * a[4][i] + a[2][i] * a[5][i];
      p[3][i] = a[1][i] * a[1][i] + a[3][i] * a[3][i] + a[4][i] * a[4][i];
      p[4][i] = a[1][i] * a[2][i] + a[3][i] * a[4][i] + a[4][i] * a[5][i];
      p[5][i] = a[2][i] * a[2][i] + a[4][i] * a[4][i] + a[5][i] * a[5][i];
    }
  }
  for(std::size_t i = 0; i < count; ++i)
    out[i] = {p[0][i], p[1][i], p[2][i], p[3][i], p[4][i], p[5][i]};
}

// The free directions P = I - n n^T of the plane normal to the sum n of the target normals
// around v, for a vertex of a face folded beyond doubt (Vertex_update::in_plane): where the
// targets around it disagree, free_directions leaves it the crease line (or nothing), and a
// sliver folded across a crease, whose corners all lie on the crease, cannot unfold along it.
// Where the sum vanishes, `p`.
inline std::array<double, 6> plane_directions(const Flat_mesh& m, const std::vector<Vec3>& normals,
                                              std::size_t v, const std::array<double, 6>& p)
{
  Vec3 n;
  for(Index k = m.vertex_faces.begin(v), e = m.vertex_faces.end(v); k < e; ++k)
    n += normals[m.vertex_faces.items[k]];
  if(!normalize(n))
    return p;
  return {1 - n.x * n.x, -n.x * n.y, -n.x * n.z, 1 - n.y * n.y, -n.y * n.z, 1 - n.z * n.z};
}

// The unit tangent of the crease line at v (Flat_mesh::crease_line) at the positions x: the
// difference of the unit vectors to its two crease neighbours, which is the line's direction
// where the three are collinear; zero where it is not defined (a neighbour at v's place, or both
// on the same side), and then v does not move.
inline Vec3 crease_tangent(const Flat_mesh& m, const std::vector<Vec3>& x, std::size_t v)
{
  const std::array<Index, 2>& e = m.crease_line[v];
  Vec3 a = x[e[0]] - x[v], b = x[e[1]] - x[v], t;
  if(normalize(a) && normalize(b))
  {
    t = a - b;
    if(!normalize(t))
      t = Vec3{};
  }
  return t;
}

// The step of the tangential term, as a fraction of the way to the mean of the face centroids;
// it is taken every second iteration (measured: the same results as half the step every
// iteration, at two thirds of the extra cost). Fewer leave more folds: on 19 benchmark cases
// (the public pairs and eight of the hardest others, three methods each), every third
// iteration left 18% more folded faces (673 to 808) and every fifth 2.9 times as many.
constexpr double tangential_step = 1.0;
constexpr unsigned tangential_every = 2; // the iterations it is taken in: every this many

// The tangential step is cut so that it folds no face around v that is not folded already.
// Without the cut, a vertex next to a long sliver (scanner meshes bridge gaps with edges of 20
// mean edge lengths) jumps towards the sliver's far centroid and folds its small faces.
//
// tangential_fraction gives the largest t <= 1 for which every face around v whose normal agrees
// with its target n keeps at least 1 - tangential_margin of n . 2A (twice its area along n),
// the other corners held at the positions x of the start of the iteration. Along the step that
// quantity is affine, n . ((a - x_v - t dt) x (b - x_v - t dt)) = f0 - t f1 with
// f0 = n . ((a - x_v) x (b - x_v)) and f1 = n . (dt x (b - a)), so the cut is exact. Faces
// folded against their target (f0 <= 0) are free to unfold. Since |f1| <= |dt| |b - a|, a step
// no longer than tangential_margin times v's least height f0 / |b - a| over the opposite edges
// needs no cut. update_vertices checks that first, from heights measured per face (in single
// precision, well inside the margin), which spares about nine vertices in ten the loop here
// and its gathers (measured on nefertiti-100k: 10% take it, 1% are cut); the loop skips the
// faces the same test clears one by one (from the squared heights in the faces' records).
constexpr double tangential_margin = 0.5;

// What the tangential term's iterations gather per face besides g_j (see update_vertices; with
// the default bound of 0, a vertex that takes the step makes what it needs of its faces' records
// from the positions, corner_record):
// c_j - o, and for each corner the square of its height over the opposite edge along the target
// normal, n . 2A / |opposite edge| (+inf for a face folded against its target normal). The
// gathers bound these iterations; both arrays are prefetched. (Measured on nefertiti-100k: g_j
// and these in one 64-byte record per face, aligned on cache lines, made the tangential vertex
// passes 20% faster, and raised the guided call's peak memory by 5.7 MB, 2.4 MB of it the
// records' own and the rest the allocator's; doc/results.md, "Fold-overs".)
struct Tangential_face
{
  Vec3 c;
  std::array<float, 3> height;
};

// A corner's squared height f0^2 / |e|^2 for a record, in single precision: +inf marks a face
// folded against its target (the tangential iterations read a vertex's faces as folded from it),
// so a height beyond the float range is the largest float, and one that is not a number (an input
// far beyond the unit scale, whose squares overflow) is 0, which leaves the exact test of
// tangential_fraction to that corner.
inline float squared_height(double f0, const Vec3& e)
{
  const double h = f0 * f0 / squared_length(e);
  if(h < double(std::numeric_limits<float>::max()))
    return float(h);
  return h >= double(std::numeric_limits<float>::max()) ? std::numeric_limits<float>::max() : 0.0f;
}

// n . 2A of a face with the target normal n and the edges e0 = x1 - x0 and e2 = x0 - x2: twice
// its area along n, not positive where the face is folded against n.
inline double area_along(const Vec3& n, const Vec3& e0, const Vec3& e2)
{
  return -dot(n, cross(e0, e2));
}

// Face f's record at the positions x (o: the origin of the centroids).
inline Tangential_face tangential_record(const Flat_mesh& m, const std::vector<Vec3>& normals,
                                         const std::vector<Vec3>& x, const Vec3& o, std::size_t f)
{
  const auto& t = m.faces[f];
  // the edges opposite the corners 2, 0 and 1
  const Vec3 e0 = x[t[1]] - x[t[0]], e1 = x[t[2]] - x[t[1]], e2 = x[t[0]] - x[t[2]];
  const double f0 = area_along(normals[f], e0, e2);
  Tangential_face r;
  r.c = one_third * (x[t[0]] + x[t[1]] + x[t[2]]) - o;
  if(f0 > 0)
    r.height = {squared_height(f0, e1), squared_height(f0, e2), squared_height(f0, e0)};
  else
    r.height = {HUGE_VALF, HUGE_VALF, HUGE_VALF};
  return r;
}

// Face f's record for its corner i alone, at the positions x: c_j - o, and the squared height
// of that corner (the same bits as tangential_record's), for a vertex that makes its faces'
// records itself.
struct Corner_record
{
  Vec3 c;
  float height;
};

inline Corner_record corner_record(const Flat_mesh& m, const std::vector<Vec3>& normals,
                                   const std::vector<Vec3>& x, const Vec3& o, std::size_t f, int i)
{
  const auto& t = m.faces[f];
  const Vec3 &x0 = x[t[0]], &x1 = x[t[1]], &x2 = x[t[2]];
  const double f0 = area_along(normals[f], x1 - x0, x0 - x2);
  Corner_record r;
  r.c = one_third * (x0 + x1 + x2) - o;
  r.height = f0 > 0 ? squared_height(f0, x[t[(i + 2) % 3]] - x[t[(i + 1) % 3]]) : HUGE_VALF;
  return r;
}

// height(f, i): the squared height of corner i of face f, as in its record.
template <typename Height>
inline double tangential_fraction(const Flat_mesh& m, const std::vector<Vec3>& normals,
                                  const std::vector<Vec3>& x,
                                  const std::vector<unsigned char>& corner, const Height& height,
                                  Index v, const Vec3& dt)
{
  const double dt2 = squared_length(dt);
  double t = 1.0;
  for(Index k = m.vertex_faces.begin(v), e = m.vertex_faces.end(v); k < e; ++k)
  {
    const Index f = m.vertex_faces.items[k];
    const int i = corner[k];
    // the caller's height test, for this face alone
    if(dt2 <= tangential_margin * tangential_margin * double(height(f, i)))
      continue;
    const std::array<Index, 3>& tri = m.faces[f];
    const Vec3 a = x[tri[(i + 1) % 3]] - x[v], b = x[tri[(i + 2) % 3]] - x[v];
    const double f0 = dot(normals[f], cross(a, b));
    const double f1 = dot(normals[f], cross(dt, b - a));
    if(f0 > 0 && f1 * t > tangential_margin * f0)
      t = tangential_margin * f0 / f1;
  }
  return t;
}

// The largest t in [0, 1] for which a vertex whose tangential steps so far sum to `drift` can
// take t dt and keep the sum within `bound`; 0 where the sum is at the bound or beyond it (where
// an unfolding took it). Otherwise the larger root of |drift + t dt|^2 = bound^2, a convex
// quadratic that is negative at t = 0, so [0, root] is where the sum stays within. The caller takes the cut before
// the fold cut (tangential_fraction): both scale dt, each to the largest fraction its bound
// allows, so the order gives the same step, and a step cut here first is short enough to skip
// the fold cut's loop more often (on nefertiti-100k 41% of the vertices are at their bound in
// the tangential iterations).
inline double drift_fraction(const Vec3& drift, const Vec3& dt, double bound)
{
  const double d2 = squared_length(drift);
  const double limit2 = bound * bound;
  if(!(d2 < limit2))
    return 0.0;
  if(!(squared_length(drift + dt) > limit2))
    return 1.0;
  // a t^2 + 2 b t + c with c = d2 - limit2 < 0, in the form of the root that does not cancel;
  // where the products of four lengths could leave the double range (lengths beyond 1e75 or
  // below 1e-75), in units of the longer of drift and dt
  double a = squared_length(dt), b = dot(drift, dt), c = d2 - limit2;
  const double s2 = std::max(a, d2);
  if(!(s2 < 1e150 && s2 > 1e-150))
  {
    const double s = std::sqrt(s2);
    const Vec3 p = (1.0 / s) * drift, q = (1.0 / s) * dt;
    a = squared_length(q);
    b = dot(p, q);
    c = squared_length(p) - limit2 / (s * s);
  }
  const double r = std::sqrt(std::max(0.0, b * b - a * c));
  const double t = b > 0 ? -c / (b + r) : (r - b) / a;
  return t >= 0 ? std::min(t, 1.0) : 0.0;
}

// Asks for the cache line at p ahead of its use: the iterations gather their faces' records
// through vertex_faces, an indirection the hardware does not foresee.
inline void prefetch(const void* p)
{
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}
constexpr Index prefetch_ahead = 32; // incidences ahead (measured on nefertiti-100k, with g_j in
                                     // the records: their vertex pass 25% faster, 16: 15%)

// update_vertices without the fold sweep (below). Vertex updating of Sun et al. 2007 (Eq. 8
// there): T Jacobi iterations of
// x_v <- x_v + 1/|F(v)| sum_{j in F(v)} n_j (n_j . (c_j - x_v)), with the centroids c_j of the
// current positions. Fixed vertices do not move. On the caller's constrained edges, with
// Crease_motion::along, a vertex on a crease line moves along the line only, its steps projected
// on the line's tangent (crease_tangent), and a junction does not move; with
// Crease_motion::fit, they take the normal term's step like any other vertex. With
// `prevent_inversions`, no iteration inverts a face (see limit_steps).
//
// With `repair_fold_overs`, every second iteration (and a single one) adds a tangential term that
// unfolds folded faces: mu P_v (1/|F(v)| sum_j c_j - x_v), a step of mu = tangential_step towards
// the mean of the centroids around v (an umbrella step, which moves a vertex pushed through its
// ring back into it), restricted by P_v (free_directions) to the directions that the target
// normals around v leave free: the tangent plane on a smooth part, the feature line on a crease,
// none at a corner. So it does not move the surface where the normals define it, and features
// stay put. On the caller's creases, the tangential step is along the crease line, and none at
// a junction, whatever the crease motion. The step is cut where it would fold a face
// (tangential_fraction), and its sum is bounded by u.tangential_bound but where the vertex has a
// face folded against its target (drift_fraction). The bound is 0 by default (repair_bounds): only
// the vertices of faces folded against their targets take the step.
//
// The step is evaluated as 1/|F(v)| sum_j g_j - M_v (x_v - o), with g_j = n_j (n_j . (c_j - o))
// per face and M_v = 1/|F(v)| sum_j n_j n_j^T per vertex, measured once since the normals do
// not change: each iteration then gathers one vector per incident face instead of a normal and
// a centroid (and c_j - o with the heights as well where the tangential term is taken). o is
// the centre of the bounding box (or `origin`, a point near the mesh), so that the terms stay of
// the size of the mesh, not of its distance from the origin, and cancel no more than the direct
// form.
// Returns false if cancelled.
inline bool update_vertices_once(const Flat_mesh& m, const std::vector<Vec3>& normals,
                                 const Vertex_update& u, std::vector<Vec3>& x,
                                 const Progress& progress, const Execution& exec = {},
                                 const Vec3* origin = nullptr,
                                 std::vector<Vec3>* keep_g = nullptr)
{
  const std::size_t nf = m.number_of_faces(), nv = m.number_of_vertices();
  if(u.iterations == 0 || nv == 0)
    return true;
  const bool tangential = u.repair_fold_overs;
  // the default bound on the tangential steps, 0: only the vertices of faces folded against their
  // targets take them, so the other vertices need neither the faces' records nor their free
  // directions, and take the normal term alone
  const bool unfold_only = tangential && u.tangential_bound == 0;
  const bool creases = !m.crease_line.empty(); // the caller's constrained edges
  const bool slide = creases && u.creases == Crease_motion::along;
  // with maximum_displacement, each step is projected back onto the ball around the input
  // position (the positions of this call where no input is given)
  const bool bounded = u.maximum_displacement < HUGE_VAL;
  const std::vector<Vec3> start = bounded && !u.input ? x : std::vector<Vec3>();
  const std::vector<Vec3>& input = u.input ? *u.input : start;
  const bool anchored = u.anchor && u.anchor_bound;
  const Vec3 o = origin ? *origin : bounding_box_center(x);
  // the faces that bridge a gap, whose centroids the umbrella step leaves out (gap_faces)
  Gap_faces own_gaps;
  if(tangential && !u.gaps)
    own_gaps = gap_faces(m, u.input ? *u.input : x);
  const Gap_faces& gaps = u.gaps ? *u.gaps : own_gaps;
  // per vertex: M_v as xx, xy, xz, yy, yz, zz, then 1/|F(v)| (0 for a vertex that does not move)
  std::vector<std::array<double, 7>> frame;
  std::vector<std::array<double, 6>> free; // per vertex, with the tangential term: P_v
  resize_large(frame, nv);
  const std::vector<unsigned char>& corner = m.vertex_corners; // per entry of vertex_faces
  if(tangential && !unfold_only)
    resize_large(free, nv);
  for_blocks(exec, nv, [&](std::size_t begin, std::size_t end) {
    for(std::size_t v = begin; v < end; ++v)
    {
      const Index b = m.vertex_faces.begin(v), e = m.vertex_faces.end(v);
      std::array<double, 7> a{};
      // with Crease_motion::along, a junction of the caller's creases does not move
      if(!m.is_fixed[v] && b != e && !(slide && m.crease_junction[v]))
      {
        for(Index k = b; k < e; ++k)
        {
          const Vec3& n = normals[m.vertex_faces.items[k]];
          a[0] += n.x * n.x; a[1] += n.x * n.y; a[2] += n.x * n.z;
          a[3] += n.y * n.y; a[4] += n.y * n.z; a[5] += n.z * n.z;
        }
        a[6] = 1.0 / double(e - b);
        for(int c = 0; c < 6; ++c)
          a[c] *= a[6];
      }
      frame[v] = a;
    }
    if(tangential && !unfold_only)
    {
      for(std::size_t v = begin; v < end; v += free_block)
        free_directions(frame.data() + v, std::min(free_block, end - v), free.data() + v);
      if(u.in_plane)
        for(std::size_t v = begin; v < end; ++v)
          if((*u.in_plane)[v] && frame[v][6] != 0)
            free[v] = plane_directions(m, normals, v, free[v]);
    }
  });
  // g is local (so that the compiler knows no store through x moves it) and, with `keep_g`,
  // handed over on success: the fold sweep reuses it for the faces' area normals instead of
  // fresh memory (on the machine of the benchmark pages, a page touched for the first time costs
  // about 11 microseconds: 13 MB in 37 ms)
  std::vector<Vec3> g, step;
  std::vector<Tangential_face> tf; // with the tangential term, but unfold_only
  std::vector<unsigned char> folded_face; // with unfold_only: per face, folded against its target
  // with a bound on the tangential steps: each vertex's sum of them in this call
  // (none with unfold_only: its vertices take only the steps that unfold)
  const bool tangential_bounded =
    tangential && !unfold_only && u.tangential_bound >= 0 && u.tangential_bound < HUGE_VAL;
  std::vector<Vec3> drift;
  if(tangential_bounded)
    drift.assign(nv, Vec3{});
  const Index incidences = Index(m.vertex_faces.items.size()); // for the prefetches
  // with the caller's constrained edges: per vertex, the tangent of its crease line at the start
  // of each iteration that projects on it (zero for a vertex on no crease line)
  std::vector<Vec3> tangent;
  if(creases)
    resize_large(tangent, nv);
  auto along_crease = [&](std::size_t v, const Vec3& d) {
    return m.crease_line[v][0] != no_vertex ? dot(d, tangent[v]) * tangent[v]
                                            : (m.crease_junction[v] ? Vec3{} : d);
  };
  resize_large(g, nf);
  if(tangential && !unfold_only)
    resize_large(tf, nf);
  // with unfold_only: per vertex, whether it takes the tangential step in this iteration
  std::vector<unsigned char> active;
  if(unfold_only)
  {
    resize_large(folded_face, nf);
    resize_large(active, nv);
  }
  // face f's centroid (less o) and the squared height of its corner i: from the face pass, or
  // with unfold_only from the positions
  auto record = [&](Index f, int i) {
    if(unfold_only)
      return corner_record(m, normals, x, o, f, i);
    return Corner_record{tf[f].c, tf[f].height[i]};
  };
  auto height = [&](Index f, int i) { return record(f, i).height; };
  if(u.prevent_inversions || tangential)
    resize_large(step, nv);
  // The normal term's step of vertex v from the sum s of g over its faces.
  auto normal_step = [&](std::size_t v, const Vec3& s) {
    const std::array<double, 7>& a = frame[v];
    const Vec3 p = x[v] - o;
    return Vec3{a[6] * s.x - (a[0] * p.x + a[1] * p.y + a[2] * p.z),
                a[6] * s.y - (a[1] * p.x + a[3] * p.y + a[4] * p.z),
                a[6] * s.z - (a[2] * p.x + a[4] * p.y + a[5] * p.z)};
  };
  // Vertex v's position after the step d, within the bounds (the anchor's, then the caller's,
  // which is kept where the two disagree).
  auto moved = [&](std::size_t v, const Vec3& d) {
    Vec3 y = x[v] + d;
    if(anchored)
      keep_within(y, (*u.anchor)[v], (*u.anchor_bound)[v]);
    if(bounded)
      keep_within(y, input[v], u.maximum_displacement);
    return y;
  };
  // An iteration of the normal term alone. Each vertex reads only its own position and the g of
  // this iteration, so the step can be applied in the same pass unless it is to be limited first.
  auto normal_pass = [&]() {
    for_blocks(exec, nv, [&](std::size_t begin, std::size_t end) {
      for(std::size_t v = begin; v < end; ++v)
      {
        Vec3 d;
        if(frame[v][6] != 0)
        {
          Vec3 s;
          for(Index k = m.vertex_faces.begin(v), e = m.vertex_faces.end(v); k < e; ++k)
            s += g[m.vertex_faces.items[k]];
          d = normal_step(v, s);
          if(slide)
            d = along_crease(v, d);
        }
        if(u.prevent_inversions)
          step[v] = d;
        else
          x[v] = moved(v, d);
      }
    });
  };
  // With unfold_only, the face pass of an iteration with the tangential term: g and the faces
  // folded against their targets (in a loop of its own, through plain pointers: a store of a
  // flag through the vectors makes the compiler read their addresses again for every face).
  auto g_and_folds = [&]() {
    for_blocks(exec, nf, [&](std::size_t begin, std::size_t end) {
      const std::array<Index, 3>* faces = m.faces.data();
      const Vec3* xs = x.data();
      const Vec3* ns = normals.data();
      Vec3* gs = g.data();
      unsigned char* folds = folded_face.data();
      for(std::size_t f = begin; f < end; ++f)
      {
        const std::array<Index, 3>& t = faces[f];
        const Vec3 &x0 = xs[t[0]], &x1 = xs[t[1]], &x2 = xs[t[2]], &n = ns[f];
        const Vec3 cf = one_third * (x0 + x1 + x2) - o;
        gs[f] = dot(n, cf) * n;
        folds[f] = !(area_along(n, x1 - x0, x0 - x2) > 0);
      }
    });
  };
  // With unfold_only, the first loop of the vertex pass of an iteration with the tangential
  // term over the vertices [begin, end): those with no face folded against its target take the
  // normal term's step alone; the others are marked `active`
  // and their `step` is the sum of g over their faces, for tangential_vertex.
  auto normal_or_sum = [&](std::size_t begin, std::size_t end) {
    const Index* offsets = m.vertex_faces.offsets.data();
    const Index* items = m.vertex_faces.items.data();
    const Vec3* gs = g.data();
    const unsigned char* folds = folded_face.data();
    for(std::size_t v = begin; v < end; ++v)
    {
      Vec3 d;
      unsigned char any = 0;
      if(frame[v][6] != 0)
      {
        Vec3 s;
        for(Index k = offsets[v], e = offsets[v + 1]; k < e; ++k)
        {
          const Index f = items[k];
          s += gs[f];
          any |= folds[f];
        }
        if(any)
          step[v] = s;
        else
        {
          d = normal_step(v, s);
          if(slide)
            d = along_crease(v, d);
        }
      }
      active[v] = any;
      if(!any)
        step[v] = u.prevent_inversions ? d : moved(v, d);
    }
  };
  // Vertex v's new position (or its step, where the steps are to be limited first) in an
  // iteration with the tangential term; with unfold_only, for an active vertex (normal_or_sum).
  auto tangential_vertex = [&](std::size_t v) {
    Vec3 d;
    if(frame[v][6] != 0)
    {
      Vec3 s = unfold_only ? step[v] : Vec3{}, sc;
      double lowest = HUGE_VAL; // the least squared height of the faces around v
      float highest = 0; // the greatest: +inf where a face is folded against its target
      for(Index k = m.vertex_faces.begin(v), e = m.vertex_faces.end(v); k < e; ++k)
      {
        const Index f = m.vertex_faces.items[k];
        if(!unfold_only)
        {
          if(k + prefetch_ahead < incidences)
          {
            const Index ahead = m.vertex_faces.items[k + prefetch_ahead];
            prefetch(&g[ahead]);
            prefetch(&tf[ahead]);
          }
          s += g[f];
        }
        const Corner_record r = record(f, corner[k]);
        sc += r.c;
        lowest = std::min(lowest, double(r.height));
        highest = std::max(highest, r.height);
      }
      const bool folded = highest == HUGE_VALF;
      d = normal_step(v, s);
      if(slide)
        d = along_crease(v, d);
      double share = frame[v][6]; // 1 / the number of centroids in sc
      if(!gaps.vertex.empty() && gaps.vertex[v])
      {
        if(!folded)
          return u.prevent_inversions ? d : moved(v, d);
        // the centroids of v's faces that do not bridge a gap
        sc = Vec3{};
        unsigned kept = 0;
        for(Index k = m.vertex_faces.begin(v), e = m.vertex_faces.end(v); k < e; ++k)
        {
          const Index f = m.vertex_faces.items[k];
          if(!gaps.face[f])
          {
            sc += record(f, corner[k]).c;
            ++kept;
          }
        }
        share = kept > 0 ? 1.0 / double(kept) : 0.0;
      }
      std::array<double, 6> q;
      if(unfold_only)
      {
        free_directions<1>(&frame[v], 1, &q);
        if(u.in_plane && (*u.in_plane)[v])
          q = plane_directions(m, normals, v, q);
      }
      else
        q = free[v];
      // to the mean of the centroids (none for a vertex of gap faces only)
      const Vec3 l = share > 0 ? share * sc - (x[v] - o) : Vec3{};
      Vec3 dt = tangential_step * Vec3{q[0] * l.x + q[1] * l.y + q[2] * l.z,
                                       q[1] * l.x + q[3] * l.y + q[4] * l.z,
                                       q[2] * l.x + q[4] * l.y + q[5] * l.z};
      if(creases) // along the crease line only, whatever the crease motion
        dt = along_crease(v, dt);
      // within the bound on the steps' sum, but where v unfolds a face (drift_fraction)
      if(tangential_bounded && !folded)
        dt = drift_fraction(drift[v], dt, u.tangential_bound) * dt;
      // a step within the margin times the least height folds no face; a longer one is cut to
      // what tangential_fraction allows
      if(!(squared_length(dt) <= tangential_margin * tangential_margin * lowest))
        dt = tangential_fraction(m, normals, x, corner, height, Index(v), dt) * dt;
      if(tangential_bounded)
        drift[v] += dt;
      d += dt;
    }
    return u.prevent_inversions ? d : moved(v, d);
  };
  for(unsigned it = 0; it < u.iterations; ++it)
  {
    const bool tangential_now =
      tangential && (it % tangential_every == tangential_every - 1 || u.iterations == 1);
    if(slide || (creases && tangential_now)) // the iterations that project on the tangents
      for_blocks(exec, nv, [&](std::size_t begin, std::size_t end) {
        for(std::size_t v = begin; v < end; ++v)
          if(m.crease_line[v][0] != no_vertex)
            tangent[v] = crease_tangent(m, x, v);
      });
    if(tangential_now && unfold_only)
      g_and_folds();
    else
      for_blocks(exec, nf, [&](std::size_t begin, std::size_t end) {
        for(std::size_t f = begin; f < end; ++f)
        {
          const auto& t = m.faces[f];
          const Vec3 cf = one_third * (x[t[0]] + x[t[1]] + x[t[2]]) - o;
          g[f] = dot(normals[f], cf) * normals[f];
          if(tangential_now)
            tf[f] = tangential_record(m, normals, x, o, f);
        }
      });
    if(!tangential_now)
      normal_pass();
    else
      // The tangential term reads the positions of the ring (tangential_fraction), so the new
      // positions go to `step` (the steps themselves where they are to be limited first), which
      // then trades places with x. With unfold_only, a first loop over the block gives the
      // vertices that take the normal term alone their step, and the others (`active`) the sum
      // of g over their faces; the second takes those alone (measured on nefertiti-100k: 1.5%
      // of the vertices, at about 170 ns each).
      for_blocks(exec, nv, [&](std::size_t begin, std::size_t end) {
        if(unfold_only)
          normal_or_sum(begin, end);
        for(std::size_t v = begin; v < end; ++v)
          if(!unfold_only || active[v])
            step[v] = tangential_vertex(v);
      });
    if(tangential_now && !u.prevent_inversions)
      x.swap(step);
    if(u.prevent_inversions)
    {
      limit_steps(m, x, step);
      for_blocks(exec, nv, [&](std::size_t begin, std::size_t end) {
        for(std::size_t v = begin; v < end; ++v)
          x[v] = moved(v, step[v]);
      });
    }
    if(!progress(double(it + 1) / double(u.iterations)))
      return false;
  }
  if(keep_g)
    keep_g->swap(g);
  return true;
}

// ---- The fold sweep: what the tangential term leaves folded.
//
// A cluster of two or more faces folded together keeps its fold through the iterations above:
// the bilateral filter's range weight favours the neighbour folded the same way, so the targets
// of the cluster agree with its fold, and the tangential term, which leaves faces that agree with
// their targets as they are, does not see it. The sweep finds the faces folded at the current
// positions as count_folded_faces does (the normal points away from the area-weighted mean normal
// of the faces across its edges), gives each the area-weighted mean of those faces' targets,
// and runs sweep_iterations more iterations (normal and tangential terms) in which only the
// vertices of the folded faces and of the faces around them move; up to fold_sweeps times, until
// no face is folded; a pass that leaves as many folded faces around the folds as it found is
// undone, and ends the sweep. Not with prevent_face_inversions, which forbids unfolding. Elsewhere
// nothing moves, so the sweep changes E_v little and keeps
// features in place; it runs on the part of the mesh around the folds only
// (fold_neighbourhood), so its cost follows the number of folds. Measured on the benchmark's
// cases in doc/results.md, "Fold-overs".
constexpr unsigned fold_sweeps = 3;
constexpr unsigned sweep_iterations = 4;

// The order in which the sweep visits a face's edges (face_across's k): corners 0-1, 1-2, 2-0.
constexpr int edge_order[3] = {1, 2, 0};

// Whether face f is folded (count_folded_faces' test), from the faces' area normals `area`.
inline bool folded_face(const Flat_mesh& m, const std::vector<Vec3>& area, std::size_t f)
{
  Vec3 mean;
  const std::array<Index, 3> across = across_edges(m, f);
  for(int k : edge_order)
  {
    const Index g = across[k];
    if(g != no_face && g != many_faces)
      mean += area[g];
  }
  return dot(mean, area[f]) < 0;
}

// Whether face f's area normal points away from those of at least two of the faces across its
// edges (from all of them where it has fewer): a fold beyond doubt, where folded_face may also
// read a thin fin whose face across the fin's edge outweighs the two on its side (the clean
// sharp-sphere has 69 faces of that kind). The fold sweep's noise bound spares the vertices of
// such faces.
inline bool folded_against_most(const Flat_mesh& m, const std::vector<Vec3>& area, std::size_t f)
{
  int against = 0, across = 0;
  const std::array<Index, 3> faces = across_edges(m, f);
  for(int k : edge_order)
  {
    const Index g = faces[k];
    if(g != no_face && g != many_faces)
    {
      ++across;
      against += dot(area[g], area[f]) < 0 ? 1 : 0;
    }
  }
  return against >= std::min(2, across);
}

// Whether the area normals of v's faces lie within 44 degrees of their sum, so that any two of
// them are less than 88 degrees apart. The faces across a face's edges share a vertex with it
// and are in that vertex's fan, so a face whose three vertices are flat is not folded: the fold
// tests below look up the faces across edges only for the others (measured on nefertiti-100k
// after the iterations: 12 ms for the test of every face, 3 to 4 ms with this).
inline bool flat_vertex(const Flat_mesh& m, const std::vector<Vec3>& area, std::size_t v)
{
  constexpr double cos2_44 = 0.51744; // cos^2 of 44 degrees, rounded down
  const Index b = m.vertex_faces.begin(v), e = m.vertex_faces.end(v);
  Vec3 sum;
  for(Index k = b; k < e; ++k)
    sum += area[m.vertex_faces.items[k]];
  const double s2 = squared_length(sum);
  for(Index k = b; k < e; ++k)
  {
    const Vec3& a = area[m.vertex_faces.items[k]];
    const double d = dot(a, sum);
    if(!(d > 0 && d * d > cos2_44 * squared_length(a) * s2))
      return false;
  }
  return true;
}

// folded_face for a face whose three vertices are not all flat (flat(v): flat_vertex), false
// for the others.
template <typename Flat>
inline bool folded_face(const Flat_mesh& m, const std::vector<Vec3>& area, std::size_t f,
                        const Flat& flat)
{
  const std::array<Index, 3>& t = m.faces[f];
  return !(flat(t[0]) && flat(t[1]) && flat(t[2])) && folded_face(m, area, f);
}

// Per face, 1 where it is folded at the positions x, with `area` set to every face's area normal
// there.
inline std::vector<char> folded_faces_at(const Flat_mesh& m, const std::vector<Vec3>& x,
                                         std::vector<Vec3>& area, const Execution& exec)
{
  const std::size_t nf = m.number_of_faces(), nv = m.number_of_vertices();
  resize_large(area, nf);
  for_blocks(exec, nf, [&](std::size_t begin, std::size_t end) {
    for(std::size_t f = begin; f < end; ++f)
      area[f] = area_normal(m, x, f);
  });
  std::vector<char> flat(nv), folded(nf);
  for_blocks(exec, nv, [&](std::size_t begin, std::size_t end) {
    for(std::size_t v = begin; v < end; ++v)
      flat[v] = flat_vertex(m, area, v);
  });
  for_blocks(exec, nf, [&](std::size_t begin, std::size_t end) {
    for(std::size_t f = begin; f < end; ++f)
    {
      folded[f] = folded_face(m, area, f, [&](Index v) { return flat[v] != 0; });
    }
  });
  return folded;
}

// The part of a mesh that a sweep moves: the faces around its moving vertices, the vertices of
// those faces (the others fixed), and where each came from.
struct Fold_neighbourhood
{
  Flat_mesh mesh;
  std::vector<Index> vertex, face; // its vertex or face -> the whole mesh's
};

// The faces around the vertices `vertices`, each once, in the order met; `seen` is scratch of one
// entry per face of m, 0 on entry and on return.
inline std::vector<Index> faces_around(const Flat_mesh& m, const std::vector<Index>& vertices,
                                       std::vector<char>& seen)
{
  std::vector<Index> faces;
  for(Index v : vertices)
    for(Index k = m.vertex_faces.begin(v); k < m.vertex_faces.end(v); ++k)
    {
      const Index f = m.vertex_faces.items[k];
      if(!seen[f])
      {
        seen[f] = 1;
        faces.push_back(f);
      }
    }
  for(Index f : faces)
    seen[f] = 0;
  return faces;
}

// The neighbourhood of the vertices `moving` (marked in `moves`); `at` is scratch of one entry
// per vertex of m, no_vertex on entry and on return, and `seen` that of faces_around.
inline Fold_neighbourhood fold_neighbourhood(const Flat_mesh& m, const std::vector<Vec3>& x,
                                             const std::vector<Index>& moving,
                                             const std::vector<char>& moves,
                                             std::vector<Index>& at, std::vector<char>& seen)
{
  Fold_neighbourhood n;
  n.face = faces_around(m, moving, seen);
  std::sort(n.face.begin(), n.face.end());
  for(Index f : n.face)
  {
    std::array<Index, 3> t;
    for(int k = 0; k < 3; ++k)
    {
      const Index v = m.faces[f][k];
      if(at[v] == no_vertex)
      {
        at[v] = Index(n.vertex.size());
        n.vertex.push_back(v);
      }
      t[k] = at[v];
    }
    n.mesh.faces.push_back(t);
  }
  const std::size_t sv = n.vertex.size();
  n.mesh.points.resize(sv);
  n.mesh.is_fixed.resize(sv);
  for(std::size_t i = 0; i < sv; ++i)
  {
    n.mesh.points[i] = x[n.vertex[i]];
    n.mesh.is_fixed[i] = m.is_fixed[n.vertex[i]] || !moves[n.vertex[i]];
  }
  build_vertex_faces(n.mesh); // one run: in increasing face index
  if(!m.crease_line.empty()) // the caller's creases, for the moving vertices
  {
    n.mesh.crease_line.resize(sv);
    n.mesh.crease_junction.resize(sv);
    for(std::size_t i = 0; i < sv; ++i)
    {
      const std::array<Index, 2>& e = m.crease_line[n.vertex[i]];
      for(int k = 0; k < 2; ++k)
        n.mesh.crease_line[i][k] = e[k] == no_vertex ? no_vertex : at[e[k]];
      if(n.mesh.crease_line[i][0] == no_vertex || n.mesh.crease_line[i][1] == no_vertex)
        n.mesh.crease_line[i] = {no_vertex, no_vertex};
      n.mesh.crease_junction[i] = m.crease_junction[n.vertex[i]];
    }
  }
  for(Index v : n.vertex)
    at[v] = no_vertex;
  return n;
}

// The fold sweep of update_vertices, after its iterations, with their settings `u` and origin o;
// `area` is scratch of one entry per face. Past the first fold test, the sweep's work is on the
// folds' neighbourhoods only.
inline void sweep_folds(const Flat_mesh& m, const std::vector<Vec3>& normals,
                        const Vertex_update& u, std::vector<Vec3>& x, const Execution& exec,
                        const Vec3& o, std::vector<Vec3>& area)
{
  const std::size_t nf = m.number_of_faces(), nv = m.number_of_vertices();
  // per face, whether it is folded at the current positions; `area` holds their area normals
  std::vector<char> folded = folded_faces_at(m, x, area, exec);
  std::vector<Index> list; // the folded faces (their order changes nothing: the neighbourhood
                           // is built from its faces in increasing index)
  for(std::size_t f = 0; f < nf; ++f)
    if(folded[f])
      list.push_back(Index(f));
  // per vertex: whether it moves in this pass; whether it is flat (flat_vertex) at the current
  // positions: 0 not known, 1 flat, 2 not
  std::vector<char> moves(nv, 0), flat(nv, 0);
  std::vector<Index> at(nv, no_vertex), moving, known;
  std::vector<char> seen(nf, 0); // scratch of faces_around
  // with a bound on the sweep's moves: per vertex, its slot in `anchor` (no_vertex: it has not
  // moved yet), and there its position before the sweep
  const bool anchored = u.sweep_bound >= 0 && u.sweep_bound < HUGE_VAL && !list.empty();
  std::vector<Index> slot(anchored ? nv : 0, no_vertex);
  std::vector<Vec3> anchor;
  for(unsigned sweep = 0; sweep < fold_sweeps && !list.empty(); ++sweep)
  {
    // the moving vertices: those of the folded faces and of the faces around them
    moving.clear();
    for(Index f : list)
      for(Index v : m.faces[f])
        if(!moves[v])
        {
          moves[v] = 1;
          moving.push_back(v);
        }
    const std::size_t inner = moving.size();
    for(std::size_t i = 0; i < inner; ++i)
      for(Index k = m.vertex_faces.begin(moving[i]); k < m.vertex_faces.end(moving[i]); ++k)
        for(Index v : m.faces[m.vertex_faces.items[k]])
          if(!moves[v])
          {
            moves[v] = 1;
            moving.push_back(v);
          }
    Fold_neighbourhood n = fold_neighbourhood(m, x, moving, moves, at, seen);
    for(Index v : moving)
      moves[v] = 0;
    std::vector<Vec3> targets(n.face.size()), y = n.mesh.points, input;
    for(std::size_t i = 0; i < n.face.size(); ++i)
    {
      const Index f = n.face[i];
      targets[i] = normals[f];
      if(!folded[f])
        continue;
      Vec3 mean; // the area-weighted mean target of the faces across its edges
      const std::array<Index, 3> across = across_edges(m, f);
      for(int k : edge_order)
      {
        const Index g = across[k];
        if(g != no_face && g != many_faces)
          mean += std::sqrt(squared_length(area[g])) * normals[g];
      }
      if(normalize(mean))
        targets[i] = mean;
    }
    Vertex_update v = u;
    v.iterations = sweep_iterations;
    v.tangential_bound = HUGE_VAL; // the sweep only unfolds, within its own bound
    // with the bound: where the neighbourhood's vertices were before the sweep, and their bounds
    std::vector<Vec3> from;
    std::vector<double> within;
    if(anchored)
    {
      from.resize(n.vertex.size());
      within.assign(n.vertex.size(), u.sweep_bound);
      for(std::size_t i = 0; i < n.vertex.size(); ++i)
      {
        Index& k = slot[n.vertex[i]];
        if(k == no_vertex)
        {
          k = Index(anchor.size());
          anchor.push_back(x[n.vertex[i]]);
        }
        from[i] = anchor[k];
      }
      v.anchor = &from;
      v.anchor_bound = &within;
    }
    // the vertices of the faces folded beyond doubt (folded_against_most). Where such a face is
    // folded against its own target as well, they move in the whole plane of their targets
    // (plane_directions), within the sweep's bound; the others keep their directions and are
    // free of the bound. Both conditions were measured on the 72 cases of the benchmark
    // (benchmark/accuracy --grid none): moving every such vertex in the plane, unbounded,
    // flattened trim-star's thin tips, along which the clean mesh itself has 14 folded faces
    // (Scheme II on trim-star gaussian-0.1: 1.029 times the E_v without the repair, against
    // 0.993 with no plane moves); the faces folded against their own target only, unbounded:
    // 1.001; bounded as well: 0.998, with as many faces unfolded (doc/reference.md, "The fold
    // sweep").
    std::vector<char> in_plane(n.vertex.size(), 0);
    for(std::size_t i = 0; i < n.face.size(); ++i)
    {
      const Index f = n.face[i];
      if(!(folded[f] && folded_against_most(m, area, f)))
        continue;
      const bool against_target = !(dot(area[f], normals[f]) > 0);
      for(Index w : n.mesh.faces[i])
        if(against_target)
          in_plane[w] = 1;
        else if(anchored)
          within[w] = HUGE_VAL;
    }
    v.in_plane = &in_plane;
    // the faces that bridge a gap, in the neighbourhood's numbering: the sweep's umbrella steps
    // leave their centroids out too (without that, on bunny-scan-bun000 a vertex of one was drawn
    // 15 mean edge lengths along its sliver, against at most 4 for any vertex in the update alone)
    Gap_faces gaps;
    if(u.gaps && !u.gaps->face.empty())
    {
      gaps.face.resize(n.face.size());
      for(std::size_t i = 0; i < n.face.size(); ++i)
        gaps.face[i] = u.gaps->face[n.face[i]];
      gaps.vertex.resize(n.vertex.size());
      for(std::size_t i = 0; i < n.vertex.size(); ++i)
        gaps.vertex[i] = u.gaps->vertex[n.vertex[i]];
    }
    v.gaps = &gaps;
    if(u.input)
    {
      input.resize(n.vertex.size());
      for(std::size_t i = 0; i < n.vertex.size(); ++i)
        input[i] = (*u.input)[n.vertex[i]];
      v.input = &input;
    }
    update_vertices_once(n.mesh, targets, v, y, Progress{}, Execution{}, &o);
    // The faces whose fold test the pass can change are those it moves and those across their
    // edges: `check`. Every folded face is among those it moves, and no other face's test
    // changes, so after a kept pass every folded face is in `check`.
    std::vector<Index> check = n.face;
    for(Index f : check)
      seen[f] = 1;
    for(Index f : n.face)
      for(Index g : across_edges(m, f))
        if(g != no_face && g != many_faces && !seen[g])
        {
          seen[g] = 1;
          check.push_back(g);
        }
    for(Index f : check)
      seen[f] = 0;
    // kept only if it leaves fewer folded faces there than it found (on a scanner's slivers the
    // iterations can fold faces of their own)
    std::size_t before = 0;
    for(Index f : check)
      before += folded[f] ? 1 : 0;
    for(std::size_t i = 0; i < n.vertex.size(); ++i)
      std::swap(x[n.vertex[i]], y[i]);
    for(Index f : n.face) // the faces with a vertex that moved
      area[f] = area_normal(m, x, f);
    auto flat_now = [&](Index w) {
      if(flat[w] == 0)
      {
        flat[w] = flat_vertex(m, area, w) ? 1 : 2;
        known.push_back(w);
      }
      return flat[w] == 1;
    };
    std::vector<Index> after;
    for(Index f : check)
      if(folded_face(m, area, f, flat_now))
        after.push_back(f);
    for(Index w : known)
      flat[w] = 0;
    known.clear();
    if(after.size() >= before)
    {
      for(std::size_t i = 0; i < n.vertex.size(); ++i)
        x[n.vertex[i]] = y[i];
      return;
    }
    for(Index f : check)
      folded[f] = 0;
    for(Index f : after)
      folded[f] = 1;
    list = std::move(after); // the next pass's
  }
}

// Vertex updating of Sun et al. 2007 and, with `repair_fold_overs`, the tangential term and the
// fold sweep: update_vertices_once, then sweep_folds (if u.sweep_folds). With a bound on the
// displacement and no `input`, the bound is taken from the positions x of this call.
// Returns false if cancelled.
inline bool update_vertices(const Flat_mesh& m, const std::vector<Vec3>& normals,
                            const Vertex_update& u, std::vector<Vec3>& x, const Progress& progress,
                            const Execution& exec = {}, const Vec3* origin = nullptr)
{
  if(u.iterations == 0 || m.number_of_vertices() == 0)
    return true;
  const Vec3 o = origin ? *origin : bounding_box_center(x);
  Vertex_update v = u;
  // the repair's bounds (repair_bounds), from the input and its noise level
  if(u.repair_fold_overs && (u.tangential_bound < 0 || u.sweep_bound < 0))
  {
    // only the sweep's bound needs the noise level (the tangential one is 0 whatever it is)
    const double nu = u.sweep_bound >= 0 ? -1.0
                      : u.noise_level >= 0 ? u.noise_level : estimate_noise(m, exec).level;
    const Repair_bounds b = repair_bounds(m, u.input ? *u.input : x, nu);
    if(u.tangential_bound < 0)
      v.tangential_bound = b.tangential;
    if(u.sweep_bound < 0)
      v.sweep_bound = b.sweep;
  }
  // the sweep unfolds faces, which prevent_face_inversions forbids: not with the guard
  if(!(u.repair_fold_overs && u.sweep_folds) || u.prevent_inversions)
    return update_vertices_once(m, normals, v, x, progress, exec, &o);
  // the sweep's bound is from the positions of this call too
  const bool bounded = u.maximum_displacement < HUGE_VAL;
  const std::vector<Vec3> start = bounded && !u.input ? x : std::vector<Vec3>();
  if(bounded && !u.input)
    v.input = &start;
  // the faces that bridge a gap, found once for the iterations and the sweep
  Gap_faces gaps;
  if(!v.gaps)
  {
    gaps = gap_faces(m, v.input ? *v.input : x);
    v.gaps = &gaps;
  }
  std::vector<Vec3> area; // the iterations' g, reused by the sweep
  if(!update_vertices_once(m, normals, v, x, progress, exec, &o, &area))
    return false;
  sweep_folds(m, normals, v, x, exec, o, area);
  return true;
}

} // namespace internal
} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_INTERNAL_VERTEX_UPDATE_H
