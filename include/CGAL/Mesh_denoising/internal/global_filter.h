// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The global scheme, Scheme II (Zheng et al. 2011, Eq. 7-10): one sparse symmetric positive
// definite least-squares solve for the normals.

#ifndef CGAL_MESH_DENOISING_INTERNAL_GLOBAL_FILTER_H
#define CGAL_MESH_DENOISING_INTERNAL_GLOBAL_FILTER_H

#include <CGAL/Mesh_denoising/internal/global_cg.h>
#include <CGAL/Mesh_denoising/internal/normal_filter.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Mesh_denoising {
namespace internal {

// The weights of Scheme II: W, the bilateral weights row-normalised (a row without weight gets
// no smoothness term), and A_i = S_i / mean S.
struct Global_weights
{
  std::vector<double> W;      // aligned with the neighbour CSR
  std::vector<char> has_row;  // the face has a smoothness equation
  std::vector<double> A;
};

inline Global_weights global_weights(const Normal_field& field, const std::vector<Vec3>& range,
                                     double sigma_s, double sigma_c, const Execution& exec = {})
{
  const Csr& nb = field.neighbors;
  const std::size_t n = nb.rows();
  Global_weights g;
  g.W = input_weights<double>(field, range, sigma_s, sigma_c, exec);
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

// Scheme II, Eq. 7-10: solve [(1 - lambda) M^T A M + lambda A] N = lambda A N0, then normalise,
// with the range term of the weights measured on the guidance `guide` of the input (Zhang et al.
// 2015; the input normals themselves for the plain filter). `Solver` models CGAL's
// SparseLinearAlgebraWithFactorTraits_d. The default solver (Eigen_conjugate_gradient_traits) is
// run here, matrix-free (global_cg.h); any other goes through its traits with the assembled
// matrix. The neighbourhood must be symmetric and leave out the face itself.
template <typename Solver>
void filter_normals_global(const Normal_field& field, double sigma_s, double sigma_c, double lambda,
                           const Guide& guide, Solver& solver, std::vector<Vec3>& out,
                           const Execution& exec = {})
{
  out.clear();
  if(field.normals.empty()) // no system to solve (and a solver's matrix may not be empty)
    return;
  const Global_weights g =
    guide.kind == Guide_kind::normals
      ? global_weights(field, field.normals, sigma_s, sigma_c, exec)
      : global_weights(field, guidance_vectors(guide, field.normals, field.areas, exec), sigma_s,
                       sigma_c, exec);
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

} // namespace internal
} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_INTERNAL_GLOBAL_FILTER_H
