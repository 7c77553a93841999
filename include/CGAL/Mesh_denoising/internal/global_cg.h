// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Scheme II without an assembled matrix: Jacobi-preconditioned conjugate gradient on
// P = (1 - lambda) M^T A M + lambda A, M = I - W, for the three coordinates at once.

#ifndef CGAL_MESH_DENOISING_INTERNAL_GLOBAL_CG_H
#define CGAL_MESH_DENOISING_INTERNAL_GLOBAL_CG_H

#include <CGAL/Mesh_denoising/internal/arithmetic.h>
#include <CGAL/Mesh_denoising/internal/parallel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Mesh_denoising {
namespace internal {

struct Cg_settings
{
  double tolerance = 1e-6;
  int max_iterations = 0; // 0: twice the system size
};

// True for a solver whose systems the package solves itself (see Eigen_conjugate_gradient_traits).
template <typename Solver>
struct Has_matrix_free_global_solve : std::false_type
{
};

// Sums f(i) over [0, n) for the three coordinates, deterministically (see sum_over_pieces).
template <typename F>
std::array<double, 3> deterministic_sum(const Execution& exec, std::size_t n, const F& f)
{
  return sum_over_pieces(exec, n, [&](std::size_t begin, std::size_t end) {
    std::array<double, 3> s{0.0, 0.0, 0.0};
    for(std::size_t i = begin; i < end; ++i)
    {
      const std::array<double, 3> v = f(i);
      s[0] += v[0];
      s[1] += v[1];
      s[2] += v[2];
    }
    return s;
  });
}

inline double& coordinate(Vec3& v, int c) { return c == 0 ? v.x : (c == 1 ? v.y : v.z); }
inline double coordinate(const Vec3& v, int c) { return c == 0 ? v.x : (c == 1 ? v.y : v.z); }

// The operator P of the global scheme, applied without forming it. It keeps W, and W's transpose
// along the same pattern, in single precision (global_weights rounds W to floats, so that an
// assembled matrix has the same coefficients): each product streams fewer bytes.
class Global_operator
{
public:
  // W: the row-normalised weights aligned with `nb`; has_row: the faces with a smoothness
  // equation (M's other rows are zero); A: the data weights.
  Global_operator(const Csr& nb, const std::vector<double>& W, const std::vector<char>& has_row,
                  const std::vector<double>& A, double lambda, const Execution& exec)
    : m_nb(nb), m_has_row(has_row), m_A(A), m_lambda(lambda), m_exec(exec)
  {
    const std::size_t n = nb.rows();
    resize_large(m_W, nb.items.size());
    resize_large(m_Wt, nb.items.size());
    // Wt[k], k in row j pointing to i: W_ij, the weight of j in row i (rows are sorted, and the
    // pattern is symmetric)
    for_blocks(exec, n, [&](std::size_t b, std::size_t e) {
      for(std::size_t j = b; j < e; ++j)
        for(Index k = nb.begin(j); k < nb.end(j); ++k)
        {
          m_W[k] = float(W[k]);
          const Index i = nb.items[k];
          const auto first = nb.items.begin() + nb.begin(i), last = nb.items.begin() + nb.end(i);
          const auto at = std::lower_bound(first, last, Index(j));
          m_Wt[k] = (at != last && *at == Index(j))
                      ? float(W[std::size_t(at - nb.items.begin())]) : 0.0f;
        }
    });
    resize_large(m_diagonal, n);
    for_blocks(exec, n, [&](std::size_t b, std::size_t e) {
      for(std::size_t j = b; j < e; ++j)
      {
        double d = m_has_row[j] ? m_A[j] : 0.0;
        for(Index k = nb.begin(j); k < nb.end(j); ++k)
        {
          const Index i = nb.items[k];
          if(m_has_row[i])
            d += m_A[i] * double(m_Wt[k]) * double(m_Wt[k]);
        }
        m_diagonal[j] = (1.0 - lambda) * d + lambda * m_A[j];
      }
    });
    resize_large(m_t, n);
  }

  const std::vector<double>& diagonal() const { return m_diagonal; }

  // y = P x; returns the three coordinates of x . y (deterministically, see sum_over_pieces).
  std::array<double, 3> apply(const std::vector<Vec3>& x, std::vector<Vec3>& y)
  {
    const std::size_t n = m_nb.rows();
    if(y.size() != n)
      resize_large(y, n);
    for_blocks(m_exec, n, [&](std::size_t b, std::size_t e) { // t = A M x
      for(std::size_t i = b; i < e; ++i)
      {
        if(!m_has_row[i])
        {
          m_t[i] = Vec3{};
          continue;
        }
        Vec3 s = x[i];
        for(Index k = m_nb.begin(i); k < m_nb.end(i); ++k)
          s += (-double(m_W[k])) * x[m_nb.items[k]];
        m_t[i] = m_A[i] * s;
      }
    });
    const double smooth = 1.0 - m_lambda;
    // y = (1 - l) M^T t + l A x
    return sum_over_pieces(m_exec, n, [&](std::size_t b, std::size_t e) {
      std::array<double, 3> xy{0.0, 0.0, 0.0};
      for(std::size_t j = b; j < e; ++j)
      {
        Vec3 s = m_t[j];
        for(Index k = m_nb.begin(j); k < m_nb.end(j); ++k)
          s += (-double(m_Wt[k])) * m_t[m_nb.items[k]];
        const Vec3 v = smooth * s + (m_lambda * m_A[j]) * x[j];
        y[j] = v;
        xy[0] += x[j].x * v.x;
        xy[1] += x[j].y * v.y;
        xy[2] += x[j].z * v.z;
      }
      return xy;
    });
  }

private:
  const Csr& m_nb;
  const std::vector<char>& m_has_row;
  const std::vector<double>& m_A;
  double m_lambda;
  Execution m_exec;
  std::vector<float> m_W, m_Wt;
  std::vector<double> m_diagonal;
  std::vector<Vec3> m_t;
};

// Solves P X = B for the three coordinates, from the guess in X, with the stopping rule of
// Eigen::ConjugateGradient (|r|^2 < tolerance^2 |b|^2, each coordinate on its own). Returns
// false if a coordinate did not converge within the iterations allowed.
inline bool solve_with_cg(Global_operator& P, const std::vector<Vec3>& B, std::vector<Vec3>& X,
                          const Cg_settings& settings, const Execution& exec)
{
  const std::size_t n = B.size();
  const std::vector<double>& d = P.diagonal();
  const int max_iterations = settings.max_iterations > 0 ? settings.max_iterations : int(2 * n);
  auto dot3 = [&](const std::vector<Vec3>& u, const std::vector<Vec3>& v) {
    return deterministic_sum(exec, n, [&](std::size_t i) {
      return std::array<double, 3>{u[i].x * v[i].x, u[i].y * v[i].y, u[i].z * v[i].z};
    });
  };
  const std::array<double, 3> rhs2 = dot3(B, B);
  std::array<bool, 3> active{};
  std::array<double, 3> threshold{};
  for(int c = 0; c < 3; ++c)
  {
    threshold[c] = settings.tolerance * settings.tolerance * rhs2[c];
    active[c] = rhs2[c] > 0;
    if(!active[c]) // Eigen's answer to a zero right-hand side
      for(Vec3& x : X)
        coordinate(x, c) = 0;
  }
  std::vector<Vec3> r, z, p, q;
  resize_large(r, n);
  resize_large(z, n);
  resize_large(p, n);
  resize_large(q, n);
  P.apply(X, q);
  // r.r in [0, 3), r.z in [3, 6)
  const std::array<double, 6> start = sum_over_pieces(exec, n, [&](std::size_t b, std::size_t e) {
    std::array<double, 6> rr_rz{};
    for(std::size_t i = b; i < e; ++i)
    {
      r[i] = B[i] - q[i];
      z[i] = (1.0 / d[i]) * r[i];
      p[i] = z[i];
      for(int c = 0; c < 3; ++c)
      {
        rr_rz[c] += coordinate(r[i], c) * coordinate(r[i], c);
        rr_rz[3 + c] += coordinate(r[i], c) * coordinate(z[i], c);
      }
    }
    return rr_rz;
  });
  std::array<double, 3> r2{start[0], start[1], start[2]};
  std::array<double, 3> abs_new{start[3], start[4], start[5]};
  for(int c = 0; c < 3; ++c)
    if(active[c] && r2[c] < threshold[c])
      active[c] = false;
  // each pass fuses the vector updates with the dot products that follow them
  for(int it = 0; it < max_iterations && (active[0] || active[1] || active[2]); ++it)
  {
    const std::array<double, 3> pq = P.apply(p, q);
    std::array<double, 3> alpha{};
    for(int c = 0; c < 3; ++c)
      alpha[c] = active[c] ? abs_new[c] / pq[c] : 0.0;
    // r.r in [0, 3), r.z in [3, 6)
    const std::array<double, 6> sums = sum_over_pieces(exec, n, [&](std::size_t b, std::size_t e) {
      std::array<double, 6> rr_rz{};
      for(std::size_t i = b; i < e; ++i)
        for(int c = 0; c < 3; ++c)
          if(active[c])
          {
            coordinate(X[i], c) += alpha[c] * coordinate(p[i], c);
            const double ri = coordinate(r[i], c) - alpha[c] * coordinate(q[i], c);
            const double zi = ri / d[i];
            coordinate(r[i], c) = ri;
            coordinate(z[i], c) = zi;
            rr_rz[c] += ri * ri;
            rr_rz[3 + c] += ri * zi;
          }
      return rr_rz;
    });
    const std::array<double, 3> rz{sums[3], sums[4], sums[5]};
    r2 = {sums[0], sums[1], sums[2]};
    std::array<double, 3> beta{};
    for(int c = 0; c < 3; ++c)
    {
      if(active[c] && r2[c] < threshold[c])
        active[c] = false;
      beta[c] = active[c] ? rz[c] / abs_new[c] : 0.0;
      abs_new[c] = rz[c];
    }
    for_blocks(exec, n, [&](std::size_t b, std::size_t e) {
      for(std::size_t i = b; i < e; ++i)
        for(int c = 0; c < 3; ++c)
          if(active[c])
            coordinate(p[i], c) = coordinate(z[i], c) + beta[c] * coordinate(p[i], c);
    });
  }
  return !(active[0] || active[1] || active[2]);
}

} // namespace internal
} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_INTERNAL_GLOBAL_CG_H
