// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// An estimate of the noise of a mesh from its vertices alone, and the amount of smoothing the
// defaults choose from it.

#ifndef CGAL_MESH_DENOISING_INTERNAL_NOISE_LEVEL_H
#define CGAL_MESH_DENOISING_INTERNAL_NOISE_LEVEL_H

#include <CGAL/Mesh_denoising/internal/Flat_mesh.h>
#include <CGAL/Mesh_denoising/internal/parallel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_denoising {
namespace internal {

// Solves the symmetric positive definite 6 x 6 system A c = b in place (Cholesky, lower half of
// A used). Returns false if A is not positive definite to working precision.
inline bool solve_spd6(std::array<double, 36>& A, std::array<double, 6>& b)
{
  double largest = 0;
  for(int i = 0; i < 6; ++i)
    largest = std::max(largest, A[7 * i]);
  const double floor = 1e-10 * largest;
  for(int j = 0; j < 6; ++j)
  {
    double d = A[7 * j];
    for(int k = 0; k < j; ++k)
      d -= A[6 * j + k] * A[6 * j + k];
    if(!(d > floor))
      return false;
    d = std::sqrt(d);
    A[7 * j] = d;
    for(int i = j + 1; i < 6; ++i)
    {
      double s = A[6 * i + j];
      for(int k = 0; k < j; ++k)
        s -= A[6 * i + k] * A[6 * j + k];
      A[6 * i + j] = s / d;
    }
  }
  for(int i = 0; i < 6; ++i) // L y = b
  {
    double s = b[i];
    for(int k = 0; k < i; ++k)
      s -= A[6 * i + k] * b[k];
    b[i] = s / A[7 * i];
  }
  for(int i = 5; i >= 0; --i) // L^T c = y
  {
    double s = b[i];
    for(int k = i + 1; k < 6; ++k)
      s -= A[6 * k + i] * b[k];
    b[i] = s / A[7 * i];
  }
  return true;
}

// What the defaults measure of the noise of a mesh (estimate_noise).
struct Noise_estimate
{
  double level = -1;   // nu, in mean edge lengths; -1: not measured
  double tail = 1;     // tau: the residuals' 90th-percentile scale over their median scale
  double isolated = 0; // the share of the vertices that are isolated outliers
};

// How far the free vertex v of `m` lies off the quadric height field h = a u^2 + b uv + c v^2 +
// d u + e v + f fitted by least squares to the other vertices of its 2-ring, in the frame of
// v's area-weighted normal: |f|, in units of `mel`. NaN where no fit can be made (a fixed
// vertex, fewer than 9 neighbours, a degenerate normal or system). `ring` and `met` are scratch:
// met holds, per vertex, the stamp of the last call whose ring met it; `stamp` must differ from
// every stamp in it.
inline double quadric_residual(const Flat_mesh& m, Index v, double mel, std::vector<Index>& ring,
                               std::vector<Index>& met, Index stamp)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if(m.is_fixed[v])
    return nan;
  ring.clear();
  met[v] = stamp;
  const auto add = [&ring, &met, stamp](Index u) {
    if(met[u] != stamp)
    {
      met[u] = stamp;
      ring.push_back(u);
    }
  };
  Vec3 n{};
  for(Index k = m.vertex_faces.begin(v); k < m.vertex_faces.end(v); ++k)
  {
    const auto& t = m.faces[m.vertex_faces.items[k]];
    n += cross(m.points[t[1]] - m.points[t[0]], m.points[t[2]] - m.points[t[0]]);
    for(Index u : t)
      add(u);
  }
  const std::size_t one_ring = ring.size();
  for(std::size_t q = 0; q < one_ring; ++q)
    for(Index k = m.vertex_faces.begin(ring[q]); k < m.vertex_faces.end(ring[q]); ++k)
      for(Index u : m.faces[m.vertex_faces.items[k]])
        add(u);
  if(ring.size() < 9 || !normalize(n))
    return nan;
  Vec3 e1 = cross(n, std::abs(n.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0});
  normalize(e1);
  const Vec3 e2 = cross(n, e1);
  std::array<double, 36> A{};
  std::array<double, 6> b{};
  for(Index u : ring)
  {
    const Vec3 d = (1.0 / mel) * (m.points[u] - m.points[v]);
    const double x = dot(d, e1), y = dot(d, e2), h = dot(d, n);
    const double phi[6] = {x * x, x * y, y * y, x, y, 1.0};
    for(int i = 0; i < 6; ++i)
    {
      for(int j = 0; j <= i; ++j)
        A[6 * i + j] += phi[i] * phi[j];
      b[i] += phi[i] * h;
    }
  }
  return solve_spd6(A, b) && std::isfinite(b[5]) ? std::abs(b[5]) : nan;
}

// The noise of `m` from its vertices alone. At each free vertex v (not on an open boundary, not
// constrained), the residual r_v = quadric_residual: how far v lies off the surface its
// neighbours describe. A quadric follows curvature, which a plane would count as noise.
// - level: the median residual over 0.6745 (for Gaussian residuals, the standard deviation);
//   the median ignores the few vertices at sharp edges and corners, where no quadric fits;
// - tail: the 90th-percentile residual over 1.645, divided by the level; 1 for Gaussian
//   residuals, more where some vertices lie far off (impulses, or sharp features);
// - isolated: the share of the measured vertices whose residual is at least 3 times the
//   median while their 1-ring neighbours' residuals average under 0.35 times theirs. An impulse
//   moves one vertex and leaves its neighbours near their surface; a sharp edge or corner
//   raises the residuals of its neighbours along it as well, so it does not count.
// At most `samples` vertices are measured, evenly spaced in the order of `m` (spatial:
// Flat_mesh), and the neighbours of those that are outliers. The same for any number of
// threads, and invariant to scale. level 0 if no vertex can be measured.
inline Noise_estimate estimate_noise(const Flat_mesh& m, const Execution& exec = {},
                                     std::size_t samples = 20000)
{
  Noise_estimate e;
  e.level = 0;
  const std::size_t nv = m.number_of_vertices();
  if(nv == 0 || m.number_of_faces() == 0)
    return e;
  const double mel = mean_edge_length(m, m.points);
  if(!(mel > 0) || !std::isfinite(1.0 / mel))
    return e;
  const std::size_t count = std::min(nv, std::max<std::size_t>(samples, 1));
  const auto sample = [count, nv](std::size_t s) { return Index(count == nv ? s : (s * nv) / count); };
  std::vector<double> residual(count);
  for_blocks(exec, count, [&](std::size_t begin, std::size_t end) {
    std::vector<Index> ring;
    std::vector<Index> met(nv, 0);
    for(std::size_t s = begin; s < end; ++s)
      residual[s] = quadric_residual(m, sample(s), mel, ring, met, Index(s + 1));
  });
  std::vector<double> valid;
  valid.reserve(count);
  for(double r : residual)
    if(!std::isnan(r))
      valid.push_back(r);
  if(valid.empty())
    return e;
  auto mid = valid.begin() + valid.size() / 2;
  std::nth_element(valid.begin(), mid, valid.end());
  const double median = *mid;
  e.level = median / 0.6745;
  if(!(median > 0))
    return e;
  auto high = valid.begin() + std::size_t(0.9 * double(valid.size()));
  std::nth_element(valid.begin(), high, valid.end());
  e.tail = (*high / 1.645) / e.level;
  // the isolated outliers, counted per piece of the samples (the same for any thread count)
  const auto isolated = sum_over_pieces(exec, count, [&](std::size_t begin, std::size_t end) {
    std::array<double, 1> found{};
    std::vector<Index> ring;
    std::vector<Index> met(count == nv ? 0 : nv, 0);
    Index stamp = 0; // one per neighbour measured: far from wrapping in a piece of samples
    std::vector<std::pair<Index, double>> known; // the fan's neighbours measured so far
    for(std::size_t s = begin; s < end; ++s)
    {
      const double r = residual[s];
      if(std::isnan(r) || r < 3 * median)
        continue;
      const Index v = sample(s);
      // the neighbours over the faces of v's fan, each as often as it appears there (twice
      // inside the mesh); measured once each where they were not sampled
      double ratio = 0;
      int n = 0;
      known.clear();
      for(Index k = m.vertex_faces.begin(v); k < m.vertex_faces.end(v); ++k)
        for(Index u : m.faces[m.vertex_faces.items[k]])
        {
          if(u == v)
            continue;
          double ru;
          if(count == nv)
            ru = residual[u];
          else
          {
            auto it = std::find_if(known.begin(), known.end(),
                                   [u](const std::pair<Index, double>& x) { return x.first == u; });
            if(it == known.end())
            {
              known.emplace_back(u, quadric_residual(m, u, mel, ring, met, ++stamp));
              it = known.end() - 1;
            }
            ru = it->second;
          }
          if(!std::isnan(ru))
          {
            ratio += ru / r;
            ++n;
          }
        }
      if(n > 0 && ratio < 0.35 * n)
        found[0] += 1;
    }
    return found;
  });
  e.isolated = isolated[0] / double(valid.size());
  return e;
}

// The noise level of `m`, in mean edge lengths (estimate_noise).
inline double estimate_noise_level(const Flat_mesh& m, const Execution& exec = {})
{
  return estimate_noise(m, exec).level;
}

// The amount of smoothing the defaults choose from the noise level `nu` (estimate_noise_level)
// and the caller's `strength`, fitted with the benchmark suite on the models that are not held
// out (doc/results.md, "Automatic parameters").
constexpr unsigned iteration_ladder[] = {1, 2, 3, 5, 7, 10, 14, 20, 30, 40};

// sigma_s of the plain filter, when the caller gives none: 0.4, or 0.6 from nu = 0.5 on.
inline double automatic_sigma_s(double nu) { return nu < 0.5 ? 0.4 : 0.6; }

// The value of the ladder nearest (in ratio) to `k`.
inline unsigned nearest_on_ladder(double k)
{
  const double want = std::log(std::max(k, 0.5));
  const auto off = [want](unsigned l) { return std::abs(std::log(double(l)) - want); };
  unsigned best = iteration_ladder[0];
  for(unsigned l : iteration_ladder)
    if(off(l) < off(best))
      best = l;
  return best;
}

// The plain filter's decay (filter_decay) scales K at low noise: by (decay / 0.055)^(-0.5 w),
// within [1/3, 3], where the weight w is 1 up to nu = 0.09 and falls linearly to 0 at nu = 0.11.
// At low noise the level alone cannot tell fine organic detail, which wants K 1, from a CAD
// model, which wants K 2-3; above it, the level is what the best K follows.
constexpr double decay_reference = 0.055, decay_exponent = 0.5;
constexpr double decay_full_below = 0.09, decay_none_above = 0.11;

// w, of the level nu: where it is 0, the decay need not be measured.
inline double decay_weight(double nu)
{
  return std::min(1.0, std::max(0.0, (decay_none_above - nu) / (decay_none_above - decay_full_below)));
}

// Scheme I, plain filter: the value of the ladder nearest (in ratio) to
// strength * 34 nu^1.2 tau^(2 min(1, isolated / 0.06)) * the decay's factor, tau within
// [0.5, 4]. The tail counts as far as the outliers are isolated ones (impulses), not sharp
// features, which want fewer iterations at the same level. `decay` is filter_decay's, or
// negative where it was not measured (no factor).
constexpr double tail_exponent = 2.0, isolated_gate = 0.06;
inline unsigned automatic_normal_iterations(const Noise_estimate& n, double strength,
                                            double decay = -1)
{
  const double tau = std::min(4.0, std::max(0.5, n.tail));
  const double gate = std::min(1.0, std::max(0.0, n.isolated) / isolated_gate);
  const double w = decay_weight(n.level);
  const double factor =
    decay > 0 && w > 0
      ? std::min(3.0, std::max(1.0 / 3.0, std::pow(decay / decay_reference, -decay_exponent * w)))
      : 1.0;
  return nearest_on_ladder(strength * 34.0 * std::pow(std::max(n.level, 0.0), 1.2) *
                           std::pow(tau, tail_exponent * gate) * factor);
}

// The guided method (patch guidance), Scheme I: the value of the ladder nearest (in ratio) to
// strength * max(3, 30 (nu / 0.28)^2) rounds. Piecewise flat models want many rounds at any noise
// level and organic ones few at low noise; nu = 0.28 is where the sharp public pairs need the 30
// rounds of the fixed default, and organic models at nu < 0.2 lose 20-150% with 30 rounds
// (doc/results.md, "Guided rounds").
inline unsigned automatic_guided_rounds(double nu, double strength)
{
  const double r = std::max(nu, 0.0) / 0.28;
  return nearest_on_ladder(strength * std::max(3.0, 30.0 * r * r));
}

// Scheme II: lambda = 0.0003 / (strength nu^2), within [0.0003, 0.1] (the smaller lambda, the
// smoother).
inline double automatic_lambda(double nu, double strength)
{
  const double l = 0.0003 / std::max(strength * nu * nu, 1e-12);
  return std::min(0.1, std::max(0.0003, l));
}

} // namespace internal
} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_INTERNAL_NOISE_LEVEL_H
