// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Kernels of bilateral normal filtering (Zheng, Fu, Au, Tai, TVCG 2011) on flat arrays.

#ifndef CGAL_MESH_DENOISING_INTERNAL_BILATERAL_FILTER_IMPL_H
#define CGAL_MESH_DENOISING_INTERNAL_BILATERAL_FILTER_IMPL_H

#include <CGAL/Mesh_denoising/internal/Flat_mesh.h>
#include <CGAL/Mesh_denoising/internal/global_cg.h>

#include <cmath>
#include <functional>
#include <algorithm>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Mesh_denoising {
namespace internal {

// The input of a normal filter: the faces of the mesh with their neighbourhoods.
struct Normal_field
{
  Csr neighbors;              // N_I or N_II
  std::vector<Vec3> normals;  // input unit normals (zero for a degenerate face)
  std::vector<Vec3> centroids;
  std::vector<double> areas;  // sampling weights zeta_ij = S_j
};

// Progress reporting: the callback sees `offset + scale * fraction`; false from it cancels.
struct Progress
{
  const std::function<bool(double)>* callback = nullptr;
  double offset = 0, scale = 1;

  bool operator()(double fraction) const
  {
    return callback == nullptr || !(*callback) || (*callback)(offset + scale * fraction);
  }
};

// Means over the pairs of edge-adjacent faces of the input mesh.
struct Edge_adjacent_statistics
{
  double mean_centroid_distance = 0; // sigma_c when the caller gives none (Section 3)
  double mean_normal_difference = 0; // mean |n_i - n_j|, a measure of the noise
};

// The means, from the per-face sums (added in face order, so that the result does not depend on
// the number of threads).
inline Edge_adjacent_statistics edge_adjacent_statistics(const Edge_sums& sums)
{
  double distance = 0, difference = 0;
  std::size_t count = 0;
  for(std::size_t i = 0; i < sums.count.size(); ++i)
  {
    distance += sums.centroid_distance[i];
    difference += sums.normal_difference[i];
    count += sums.count[i];
  }
  Edge_adjacent_statistics e;
  if(count > 0)
  {
    e.mean_centroid_distance = distance / double(count);
    e.mean_normal_difference = difference / double(count);
  }
  return e;
}

inline Edge_adjacent_statistics edge_adjacent_statistics(const Flat_mesh& m,
                                                         const std::vector<Vec3>& centroids,
                                                         const std::vector<Vec3>& normals,
                                                         const Execution& exec = {})
{
  Edge_sums sums;
  face_neighbors(m, false, exec, &sums, &centroids, &normals);
  return edge_adjacent_statistics(sums);
}

// sigma_s when the caller gives none: it grows with the noise, measured as the mean normal
// difference d of edge-adjacent faces, sigma_s = clamp(0.8 d + 0.1, 0.2, 0.6). The rule and its
// constants come from the benchmark suite (doc/results.md); [0.2, 0.6] is the paper's range.
inline double automatic_sigma_s(const Edge_adjacent_statistics& e)
{
  return std::min(0.6, std::max(0.2, 0.8 * e.mean_normal_difference + 0.1));
}

// The local scheme keeps its weights in single precision, as precise as the exponentials they come
// from, so that an iteration streams fewer bytes.
using Local_weight = float;

// The factor the weights of row i are scaled by: 1 / S_i, or 1 / the largest S_j of the row for
// a face of zero area (1 if that is zero too). It changes no normal, since each is normalised,
// but keeps the weights near 1 whatever the model's scale (1e-8 or 1e8), far from the limits of
// single precision, and depends on the row alone, so that a component is filtered the same with
// or without the others.
inline double row_area_scale(const Normal_field& field, std::size_t i)
{
  const Csr& nb = field.neighbors;
  double a = field.areas[i];
  if(!(a > 0))
    for(Index k = nb.begin(i); k < nb.end(i); ++k)
      a = std::max(a, field.areas[nb.items[k]]);
  return a > 0 && std::isfinite(1.0 / a) ? 1.0 / a : 1.0;
}

// w_ij = row_area_scale(i) * S_j * e^exponent(i, j) for every neighbour pair, kept in precision T.
template <typename T, typename Exponent>
std::vector<T> area_weighted_exponentials(const Normal_field& field, const Exponent& exponent,
                                          const Execution& exec)
{
  const Csr& nb = field.neighbors;
  std::vector<T> w;
  resize_large(w, nb.items.size());
  for_blocks(exec, nb.rows(), [&](std::size_t begin, std::size_t end) {
    std::vector<float> e;
    for_rows_with_exponentials(nb, begin, end, e, exponent, [&](std::size_t i, const float* ei) {
      const double scale = row_area_scale(field, i);
      for(Index k = nb.begin(i); k < nb.end(i); ++k)
        w[k] = T(scale * field.areas[nb.items[k]] * double(ei[k - nb.begin(i)]));
    });
  });
  return w;
}

// The parts of omega_ij that do not change with the normals: S_j * W_c (Eq. 3 and 5).
inline std::vector<Local_weight> spatial_weights(const Normal_field& field, double sigma_c,
                                                 const Execution& exec = {})
{
  const double inv = 1.0 / (2.0 * sigma_c * sigma_c);
  return area_weighted_exponentials<Local_weight>(
    field,
    [&](std::size_t i, Index j) {
      return -squared_length(field.centroids[i] - field.centroids[j]) * inv;
    },
    exec);
}

// omega_ij = S_j * W_c * W_s measured on the input normals, with one exponential:
// W_c W_s = exp(-(|c_i - c_j|^2 / 2 sigma_c^2 + |n_i - n_j|^2 / 2 sigma_s^2)); T is the precision
// they are kept in.
template <typename T>
std::vector<T> input_weights(const Normal_field& field, double sigma_s, double sigma_c,
                             const Execution& exec = {})
{
  const double inv_c = 1.0 / (2.0 * sigma_c * sigma_c), inv_s = 1.0 / (2.0 * sigma_s * sigma_s);
  return area_weighted_exponentials<T>(
    field,
    [&](std::size_t i, Index j) {
      return -(squared_length(field.centroids[i] - field.centroids[j]) * inv_c +
               squared_length(field.normals[i] - field.normals[j]) * inv_s);
    },
    exec);
}

// Scheme I, Eq. 6: Jacobi iterations n_i <- normalize(sum_j omega_ij n_j) from the input normals.
// With fixed weights, `w` holds omega measured on the input normals (input_weights). With
// `recompute_weights`, `w` holds the spatial parts S_j W_c (spatial_weights) and the range term is
// measured on the current normals inside each iteration, fused with each row's sum four
// neighbours at a time (fused_range_sum; where 1/2 sigma_s^2 leaves the float range, or without
// SSE2, a piece of rows at a time through for_rows_with_exponentials), so that the weights are
// never stored (this measured faster than a separate pass over all the weights, and than
// evaluating the symmetric range term once per pair). The iterations run in single
// precision, on normals padded to 16 bytes (fewer bytes and instructions per gathered neighbour);
// the results are normalised again in double precision. A face whose weights sum to zero keeps
// its normal. Returns false if cancelled.
inline bool iterate_local(const Normal_field& field, const std::vector<Local_weight>& w,
                          double sigma_s, unsigned iterations, bool recompute_weights,
                          std::vector<Vec3>& out, const Progress& progress,
                          const Execution& exec = {})
{
  const Csr& nb = field.neighbors;
  const std::size_t n = nb.rows();
  std::vector<Float4> cur, next;
  resize_large(cur, n);
  resize_large(next, n);
  for_blocks(exec, n, [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i)
      cur[i] = to_float4(field.normals[i]);
  });
  const double inv = 1.0 / (2.0 * sigma_s * sigma_s); // may exceed the float range
  // where it does not, the range term is measured in single precision, fused with the sum
  const bool fused = inv < 1e30;
  [[maybe_unused]] const float scale = fused ? -float(inv) : 0.0f;
  auto finish_row = [&](std::size_t i, const Float4& sum) {
    const float l2 = squared_length3(sum);
    if(l2 > 1e-30f && l2 < 1e30f) // the weights are near 1 (row_area_scale): nearly always
    {
      next[i] = (1.0f / std::sqrt(l2)) * sum;
      return;
    }
    Vec3 v = to_vec3(sum); // in double, where l2 cannot underflow
    next[i] = normalize(v) ? to_float4(v) : cur[i];
  };
  for(unsigned it = 0; it < iterations; ++it)
  {
    for_blocks(exec, n, [&](std::size_t begin, std::size_t end) {
#if defined(CGAL_MESH_DENOISING_FUSED_RANGE_ROWS)
      if(recompute_weights && fused)
      {
        for(std::size_t i = begin; i < end; ++i)
          finish_row(i, fused_range_sum(cur.data(), nb.items.data(), w.data(), w.size(),
                                        nb.begin(i), nb.end(i), i, scale));
        return;
      }
#endif
      if(recompute_weights)
      {
        std::vector<float> e;
        for_rows_with_exponentials(
          nb, begin, end, e,
          [&](std::size_t i, Index j) { return -double(squared_length3(cur[i] - cur[j])) * inv; },
          [&](std::size_t i, const float* ei) {
            Float4 sum{};
            for(Index k = nb.begin(i); k < nb.end(i); ++k)
              sum += (w[k] * ei[k - nb.begin(i)]) * cur[nb.items[k]];
            finish_row(i, sum);
          });
        return;
      }
      for(std::size_t i = begin; i < end; ++i)
      {
        Float4 sum{};
        for(Index k = nb.begin(i); k < nb.end(i); ++k)
          sum += w[k] * cur[nb.items[k]];
        finish_row(i, sum);
      }
    });
    cur.swap(next);
    if(!progress(double(it + 1) / double(iterations)))
      return false;
  }
  resize_large(out, n);
  for_blocks(exec, n, [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i)
    {
      Vec3 v = to_vec3(cur[i]);
      out[i] = normalize(v) ? v : Vec3{};
    }
  });
  return true;
}

// The weights iterate_local starts from: the spatial parts if the range part is to be measured
// again in each iteration, the whole weights measured on the input normals if not.
inline std::vector<Local_weight> local_weights(const Normal_field& field, double sigma_s,
                                               double sigma_c, bool recompute_weights,
                                               const Execution& exec = {})
{
  return recompute_weights ? spatial_weights(field, sigma_c, exec)
                           : input_weights<Local_weight>(field, sigma_s, sigma_c, exec);
}

inline bool filter_normals_local(const Normal_field& field, double sigma_s, double sigma_c,
                                 unsigned iterations, bool recompute_weights,
                                 std::vector<Vec3>& out, const Progress& progress,
                                 const Execution& exec = {})
{
  return iterate_local(field, local_weights(field, sigma_s, sigma_c, recompute_weights, exec),
                       sigma_s, iterations, recompute_weights, out, progress, exec);
}

// The weights of Scheme II: W, the bilateral weights row-normalised (a row without weight gets
// no smoothness term), and A_i = S_i / mean S.
struct Global_weights
{
  std::vector<double> W;      // aligned with the neighbour CSR
  std::vector<char> has_row;  // the face has a smoothness equation
  std::vector<double> A;
};

inline Global_weights global_weights(const Normal_field& field, double sigma_s, double sigma_c,
                                     const Execution& exec = {})
{
  const Csr& nb = field.neighbors;
  const std::size_t n = nb.rows();
  Global_weights g;
  g.W = input_weights<double>(field, sigma_s, sigma_c, exec);
  g.has_row.assign(n, 0);
  for_blocks(exec, n, [&](std::size_t begin, std::size_t end) {
  for(std::size_t i = begin; i < end; ++i)
  {
    double s = 0;
    for(Index k = nb.begin(i); k < nb.end(i); ++k)
      s += g.W[k];
    if(s > 0)
    {
      g.has_row[i] = 1;
      // rounded to floats, which the matrix-free operator keeps (global_cg.h), so that every
      // solver sees the same coefficients
      for(Index k = nb.begin(i); k < nb.end(i); ++k)
        g.W[k] = double(float(g.W[k] / s));
    }
  }
  });
  double mean_area = 0;
  for(double a : field.areas)
    mean_area += a;
  mean_area /= double(n);
  // a zero-area face keeps a tiny weight so that the system stays definite
  g.A.resize(n);
  for(std::size_t i = 0; i < n; ++i)
    g.A[i] = mean_area > 0 ? std::max(field.areas[i] / mean_area, 1e-12) : 1.0;
  return g;
}

// Fills P = (1 - lambda) M^T A M + lambda A, with M = I - W (Eq. 10), through add_coef, both
// triangles. Row j of M^T A M sums, over the rows i of M that hold column j (i = j or i in N(j),
// N being symmetric), A_i M_ij M_i; it is accumulated densely over the touched columns.
template <typename Matrix>
void assemble_global_matrix(const Csr& nb, const Global_weights& g, double lambda, Matrix& P)
{
  using NT = typename Matrix::NT;
  const std::size_t n = nb.rows();
  std::vector<double> acc(n, 0.0);
  std::vector<char> touched(n, 0);
  std::vector<Index> cols;
  auto m_entry = [&](std::size_t i, std::size_t j) -> double { // M_ij for j in {i} u N(i)
    if(i == j)
      return 1.0;
    for(Index k = nb.begin(i); k < nb.end(i); ++k)
      if(nb.items[k] == j)
        return -g.W[k];
    return 0.0;
  };
  auto add = [&](Index col, double v) {
    if(!touched[col]) { touched[col] = 1; cols.push_back(col); }
    acc[col] += v;
  };
  for(std::size_t j = 0; j < n; ++j)
  {
    cols.clear();
    auto row_contribution = [&](std::size_t i) {
      if(!g.has_row[i])
        return;
      const double aij = (1.0 - lambda) * g.A[i] * m_entry(i, j);
      add(static_cast<Index>(i), aij);
      for(Index k = nb.begin(i); k < nb.end(i); ++k)
        add(nb.items[k], -aij * g.W[k]);
    };
    row_contribution(j);
    for(Index k = nb.begin(j); k < nb.end(j); ++k)
      row_contribution(nb.items[k]);
    add(static_cast<Index>(j), lambda * g.A[j]);
    for(Index col : cols)
    {
      P.add_coef(j, col, NT(acc[col]));
      acc[col] = 0;
      touched[col] = 0;
    }
  }
}

// Normalises each solved normal; one that cannot be normalised keeps the input normal.
inline void normalize_or_keep_input(const std::vector<Vec3>& input, std::vector<Vec3>& out,
                                    const Execution& exec = {})
{
  for_blocks(exec, out.size(), [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i)
      if(!normalize(out[i]) || !std::isfinite(out[i].x + out[i].y + out[i].z))
        out[i] = input[i];
  });
}

// Solves P N = lambda A N0 for the three coordinates, starting from N0, and normalises the rows
// (a row that cannot be normalised keeps the input normal). Throws std::runtime_error if the
// solver fails. `P` must outlive the solves, as `factor()` may keep a pointer to it.
template <typename Solver, typename Matrix>
void solve_global(const Normal_field& field, const Global_weights& g, double lambda,
                  Solver& solver, const Matrix& P, std::vector<Vec3>& out)
{
  using NT = typename Solver::NT;
  using Vector = typename Solver::Vector;
  const std::size_t n = field.normals.size();
  NT D;
  if(!solver.factor(P, D))
    throw std::runtime_error("Mesh_denoising: the sparse solver failed to factor the global system");
  out.assign(n, Vec3{});
  for(int c = 0; c < 3; ++c)
  {
    Vector B(static_cast<int>(n)), X(static_cast<int>(n));
    for(std::size_t i = 0; i < n; ++i)
    {
      const Vec3& n0 = field.normals[i];
      const double v = c == 0 ? n0.x : (c == 1 ? n0.y : n0.z);
      B[i] = NT(lambda * g.A[i] * v);
      X[i] = NT(v); // warm start for iterative solvers
    }
    if(!solver.linear_solver(B, X))
      throw std::runtime_error("Mesh_denoising: the sparse solver failed on the global system");
    for(std::size_t i = 0; i < n; ++i)
    {
      const double v = CGAL::to_double(X[i] / D);
      (c == 0 ? out[i].x : (c == 1 ? out[i].y : out[i].z)) = v;
    }
  }
  normalize_or_keep_input(field.normals, out);
}

// solve_global's work for the default solver: P N = lambda A N0 by matrix-free conjugate
// gradient from N0, then the rows normalised. Throws std::runtime_error if it does not converge.
inline void solve_global_matrix_free(const Normal_field& field, const Global_weights& g,
                                     double lambda, Global_operator& P,
                                     const Cg_settings& settings, std::vector<Vec3>& out,
                                     const Execution& exec = {})
{
  const std::size_t n = field.normals.size();
  std::vector<Vec3> B(n);
  for_blocks(exec, n, [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i)
      B[i] = (lambda * g.A[i]) * field.normals[i];
  });
  out = field.normals; // the warm start
  if(!solve_with_cg(P, B, out, settings, exec))
    throw std::runtime_error("Mesh_denoising: the sparse solver failed on the global system");
  normalize_or_keep_input(field.normals, out, exec);
}

// Scheme II, Eq. 7-10: solve [(1 - lambda) M^T A M + lambda A] N = lambda A N0, then normalise.
// `Solver` models CGAL's SparseLinearAlgebraWithFactorTraits_d.
// The default solver (Eigen_conjugate_gradient_traits) is run here, matrix-free (global_cg.h);
// any other goes through its traits with the assembled matrix.
template <typename Solver>
void filter_normals_global(const Normal_field& field, double sigma_s, double sigma_c, double lambda,
                           Solver& solver, std::vector<Vec3>& out, const Execution& exec = {})
{
  out.clear();
  if(field.normals.empty()) // no system to solve (and a solver's matrix may not be empty)
    return;
  const Global_weights g = global_weights(field, sigma_s, sigma_c, exec);
  if constexpr(Has_matrix_free_global_solve<Solver>::value)
  {
    Global_operator P(field.neighbors, g.W, g.has_row, g.A, lambda, exec);
    solve_global_matrix_free(field, g, lambda, P,
                             Has_matrix_free_global_solve<Solver>::settings(solver), out, exec);
  }
  else
  {
    typename Solver::Matrix P(static_cast<int>(field.normals.size()));
    assemble_global_matrix(field.neighbors, g, lambda, P);
    solve_global(field, g, lambda, solver, P, out);
  }
}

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

// Vertex updating of Sun et al. 2007 (Eq. 8 there): T Jacobi iterations of
// x_v <- x_v + 1/|F(v)| sum_{j in F(v)} n_j (n_j . (c_j - x_v)), with the centroids c_j of the
// current positions. Fixed vertices do not move. With `prevent_inversions`, no iteration
// inverts a face (see limit_steps). Returns false if cancelled.
//
// The step is evaluated as 1/|F(v)| sum_j g_j - M_v (x_v - o), with g_j = n_j (n_j . (c_j - o))
// per face and M_v = 1/|F(v)| sum_j n_j n_j^T per vertex, measured once since the normals do
// not change: each iteration then gathers one vector per incident face instead of a normal and
// a centroid. o is the centre of the bounding box, so that the two terms stay of the size of
// the mesh, not of its distance from the origin, and cancel no more than the direct form.
inline bool update_vertices(const Flat_mesh& m, const std::vector<Vec3>& normals,
                            unsigned iterations, std::vector<Vec3>& x, const Progress& progress,
                            bool prevent_inversions = false, const Execution& exec = {})
{
  const std::size_t nf = m.number_of_faces(), nv = m.number_of_vertices();
  if(iterations == 0 || nv == 0)
    return true;
  Vec3 lo = x[0], hi = x[0];
  for(const Vec3& p : x)
  {
    lo = Vec3{std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = Vec3{std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const Vec3 o = 0.5 * (lo + hi);
  // per vertex: M_v as xx, xy, xz, yy, yz, zz, then 1/|F(v)| (0 for a vertex that does not move)
  std::vector<std::array<double, 7>> frame;
  resize_large(frame, nv);
  for_blocks(exec, nv, [&](std::size_t begin, std::size_t end) {
    for(std::size_t v = begin; v < end; ++v)
    {
      const Index b = m.vertex_faces.begin(v), e = m.vertex_faces.end(v);
      std::array<double, 7> a{};
      if(!m.is_fixed[v] && b != e)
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
  });
  std::vector<Vec3> g, step;
  resize_large(g, nf);
  if(prevent_inversions)
    resize_large(step, nv);
  for(unsigned it = 0; it < iterations; ++it)
  {
    for_blocks(exec, nf, [&](std::size_t begin, std::size_t end) {
      for(std::size_t f = begin; f < end; ++f)
      {
        const auto& t = m.faces[f];
        const Vec3 c = one_third * (x[t[0]] + x[t[1]] + x[t[2]]) - o;
        g[f] = dot(normals[f], c) * normals[f];
      }
    });
    // Each vertex reads only its own position and the g of this iteration, so the step can be
    // applied in the same pass unless it is to be limited first.
    for_blocks(exec, nv, [&](std::size_t begin, std::size_t end) {
      for(std::size_t v = begin; v < end; ++v)
      {
        const std::array<double, 7>& a = frame[v];
        Vec3 d;
        if(a[6] != 0)
        {
          Vec3 s;
          for(Index k = m.vertex_faces.begin(v); k < m.vertex_faces.end(v); ++k)
            s += g[m.vertex_faces.items[k]];
          const Vec3 p = x[v] - o;
          d = Vec3{a[6] * s.x - (a[0] * p.x + a[1] * p.y + a[2] * p.z),
                   a[6] * s.y - (a[1] * p.x + a[3] * p.y + a[4] * p.z),
                   a[6] * s.z - (a[2] * p.x + a[4] * p.y + a[5] * p.z)};
        }
        if(prevent_inversions)
          step[v] = d;
        else if(a[6] != 0)
          x[v] += d;
      }
    });
    if(prevent_inversions)
    {
      limit_steps(m, x, step);
      for_blocks(exec, nv, [&](std::size_t begin, std::size_t end) {
        for(std::size_t v = begin; v < end; ++v)
          x[v] += step[v];
      });
    }
    if(!progress(double(it + 1) / double(iterations)))
      return false;
  }
  return true;
}

} // namespace internal
} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_INTERNAL_BILATERAL_FILTER_IMPL_H
