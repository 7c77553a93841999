// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The bilateral filter on face normals (Zheng, Fu, Au, Tai, TVCG 2011): its weights (Eq. 2-5)
// and the local scheme, Scheme I (Eq. 6), plain or guided (Zhang et al. 2015): the plain filter
// is the guided one with the normals as their own guidance.

#ifndef CGAL_MESH_DENOISING_INTERNAL_NORMAL_FILTER_H
#define CGAL_MESH_DENOISING_INTERNAL_NORMAL_FILTER_H

#include <CGAL/Mesh_denoising/internal/guidance.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <cmath>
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
  // With adaptive_sigma_c, the spatial width follows the local face spacing: row i's width is
  // sigma_c * spacing[i] (local_spacing); empty: sigma_c in every row.
  std::vector<double> spacing;
};

// 1 / (2 sigma_c^2) of row i, from the global 1 / (2 sigma_c^2) and the rows' spacing
// (Normal_field::spacing; empty: the same in every row), kept below 1e30 (a zero distance keeps
// its weight 1).
inline double row_spatial_scale(const std::vector<double>& spacing, std::size_t i, double inv)
{
  if(spacing.empty())
    return inv;
  const double s = spacing[i];
  return std::min(1e30, inv / (s * s));
}

// The local face spacing of each face against the mesh's: the mean centroid distance from the face
// to its neighbours in `rows`, over the mean of that over the faces that have neighbours, then
// averaged over the face and its neighbours, so that one face's neighbourhood does not
// change it alone. Near 1 on an even mesh; 1 for a face without neighbours, or where every
// distance is zero. The mean is summed in face order, so that it does not depend on the number
// of threads.
inline std::vector<double> local_spacing(const Csr& rows, const std::vector<Vec3>& centroids,
                                         const Execution& exec = {})
{
  const std::size_t n = rows.rows();
  std::vector<double> mean_distance(n, 0.0), spacing(n, 1.0);
  for_blocks(exec, n, [&](std::size_t begin, std::size_t end) {
    for(std::size_t i = begin; i < end; ++i)
    {
      double d = 0;
      for(Index k = rows.begin(i); k < rows.end(i); ++k)
        d += std::sqrt(squared_length(centroids[i] - centroids[rows.items[k]]));
      if(rows.end(i) > rows.begin(i))
        mean_distance[i] = d / double(rows.end(i) - rows.begin(i));
    }
  });
  double total = 0;
  std::size_t counted = 0;
  for(std::size_t i = 0; i < n; ++i)
    if(rows.end(i) > rows.begin(i))
    {
      total += mean_distance[i];
      ++counted;
    }
  if(!(total > 0) || !std::isfinite(total))
    return spacing;
  const double mean = total / double(counted);
  std::vector<double> ratio(n, 1.0);
  for_blocks(exec, n, [&](std::size_t begin, std::size_t end) {
    for(std::size_t i = begin; i < end; ++i)
      if(mean_distance[i] > 0)
        ratio[i] = mean_distance[i] / mean;
  });
  for_blocks(exec, n, [&](std::size_t begin, std::size_t end) {
    for(std::size_t i = begin; i < end; ++i)
    {
      double sum = ratio[i];
      for(Index k = rows.begin(i); k < rows.end(i); ++k)
        sum += ratio[rows.items[k]];
      spacing[i] = sum / double(1 + rows.end(i) - rows.begin(i));
    }
  });
  return spacing;
}

// The automatic choice of adaptive_sigma_c: whether at least half of the area of the faces that
// have neighbours in `rows` lies in faces spaced more than twice the mesh's mean centroid
// distance `mean_distance` (the width sigma_c of the paper), a face's spacing taken as the
// centroid distance between two equilateral faces of its area, sqrt(4 A / (3 sqrt 3)): a face
// is wide if A > 3 sqrt(3) mean_distance^2. The one width is then set by a minority of small
// faces, and the faces that make most of the surface have their neighbours several widths away,
// so they are barely smoothed (a locally refined mesh, a CAD tessellation). The two constants
// say what the test means and were not fitted: on the benchmark's models the share is 0.91-0.93
// on the locally refined cylinder and at most 0.15 on the others, raw scans and large meshes
// included (doc/results.md, "Adaptive σ_c"). One pass over the areas, summed in face order.
constexpr double uneven_spacing_ratio = 2.0, uneven_spacing_share = 0.5;
inline bool uneven_spacing(const Csr& rows, const std::vector<double>& areas, double mean_distance)
{
  const double wide_area = 3.0 * std::sqrt(3.0) * uneven_spacing_ratio * uneven_spacing_ratio / 4.0 *
                           mean_distance * mean_distance;
  double wide = 0, total = 0;
  for(std::size_t i = 0; i < rows.rows(); ++i)
    if(rows.end(i) > rows.begin(i) && areas[i] > 0)
    {
      total += areas[i];
      if(areas[i] > wide_area)
        wide += areas[i];
    }
  return total > 0 && wide >= uneven_spacing_share * total;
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
      return -squared_length(field.centroids[i] - field.centroids[j]) *
             row_spatial_scale(field.spacing, i, inv);
    },
    exec);
}

// omega_ij = S_j * W_c * W_s with the range term measured on `range` (the input normals, or a
// guidance field: W_s(|g_i - g_j|)), with one exponential:
// W_c W_s = exp(-(|c_i - c_j|^2 / 2 sigma_c^2 + |g_i - g_j|^2 / 2 sigma_s^2)); T is the precision
// they are kept in.
template <typename T>
std::vector<T> input_weights(const Normal_field& field, const std::vector<Vec3>& range,
                             double sigma_s, double sigma_c, const Execution& exec = {})
{
  const double inv_c = 1.0 / (2.0 * sigma_c * sigma_c), inv_s = 1.0 / (2.0 * sigma_s * sigma_s);
  return area_weighted_exponentials<T>(
    field,
    [&](std::size_t i, Index j) {
      return -(squared_length(field.centroids[i] - field.centroids[j]) *
                 row_spatial_scale(field.spacing, i, inv_c) +
               squared_length(range[i] - range[j]) * inv_s);
    },
    exec);
}

// The iterations' single-precision normals, normalised again in double precision (zero where
// they vanish): what iterate_local returns.
inline void normalized_vec3s(const std::vector<Float4>& in, std::vector<Vec3>& out,
                             const Execution& exec = {})
{
  resize_large(out, in.size());
  for_blocks(exec, in.size(), [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i)
    {
      Vec3 v = to_vec3(in[i]);
      out[i] = normalize(v) ? v : Vec3{};
    }
  });
}

// Scheme I, Eq. 6: Jacobi iterations n_i <- normalize(sum_j omega_ij n_j) from the input normals,
// with the range term of omega measured on the guidance `guide` (Zhang et al. 2015): the current
// normals themselves for the plain filter of Zheng et al. (g = n), a patch guidance measured
// again from the current normals before each iteration, or a field the caller gives.
// With fixed weights, `w` holds omega measured once, on the input (input_weights). With
// `recompute_weights`, `w` holds the spatial parts S_j W_c (spatial_weights) and the range term is
// measured on the current guidance inside each iteration, fused with each row's sum four
// neighbours at a time (fused_range_sum; where 1/2 sigma_s^2 leaves the float range, or without
// SSE2, a piece of rows at a time through for_rows_with_exponentials), so that the weights are
// never stored (this measured faster than a separate pass over all the weights, and than
// evaluating the symmetric range term once per pair). The iterations run in single
// precision, on normals padded to 16 bytes (fewer bytes and instructions per gathered neighbour);
// the results are normalised again in double precision. A face whose weights sum to zero keeps
// its normal. Returns false if cancelled.
// `after`, if set, is called after each iteration with its number (from 1) and the normals
// before and after it, in the precision the iterations run in. `start`, if set, holds the
// normals to start from in that precision, as `after` received them after some iteration of the
// same filter: the iterations then go on from there, bit for bit as one run would.
using Iteration_observer =
  std::function<void(unsigned, const std::vector<Float4>&, const std::vector<Float4>&)>;

inline bool iterate_local(const Normal_field& field, const std::vector<Local_weight>& w,
                          double sigma_s, unsigned iterations, bool recompute_weights,
                          const Guide& guide, std::vector<Vec3>& out, const Progress& progress,
                          const Execution& exec = {}, const Iteration_observer* after = nullptr,
                          const std::vector<Float4>* start = nullptr)
{
  const Csr& nb = field.neighbors;
  const std::size_t n = nb.rows();
  std::vector<Float4> cur, next, g;
  if(start)
    cur = *start;
  else
    to_float4s(field.normals, cur, exec);
  resize_large(next, n);
  // the guidance, where it is not the current normals and the range term is measured here
  const bool guided = recompute_weights && guide.kind != Guide_kind::normals;
  if(guided && guide.kind == Guide_kind::field)
    to_float4s(*guide.field, g, exec);
  Patch_scratch scratch;
  const std::vector<float> areas =
    guided && guide.kind == Guide_kind::patch ? relative_areas(field.areas, exec) : std::vector<float>();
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
    if(guided && guide.kind == Guide_kind::patch)
      patch_guidance(*guide.patches, cur, areas, g, scratch, exec);
    const std::vector<Float4>& range = guided ? g : cur;
    for_blocks(exec, n, [&](std::size_t begin, std::size_t end) {
#if defined(CGAL_MESH_DENOISING_FUSED_RANGE_ROWS)
      if(recompute_weights && fused)
      {
        if(guided)
          for(std::size_t i = begin; i < end; ++i)
            finish_row(i, fused_range_sum<true>(g.data(), cur.data(), nb.items.data(), w.data(),
                                                w.size(), nb.begin(i), nb.end(i), i, scale));
        else
          for(std::size_t i = begin; i < end; ++i)
            finish_row(i, fused_range_sum(nullptr, cur.data(), nb.items.data(), w.data(),
                                          w.size(), nb.begin(i), nb.end(i), i, scale));
        return;
      }
#endif
      if(recompute_weights)
      {
        std::vector<float> e;
        for_rows_with_exponentials(
          nb, begin, end, e,
          [&](std::size_t i, Index j) {
            return -double(squared_length3(range[i] - range[j])) * inv;
          },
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
    if(after)
      (*after)(it + 1, next, cur);
    if(!progress(double(it + 1) / double(iterations)))
      return false;
  }
  normalized_vec3s(cur, out, exec);
  return true;
}

// The arrays of one round of the interleaved schedule, kept from round to round.
struct Round_arrays
{
  std::vector<Float4> normals, centroids, guide, given;
  std::vector<double> triangle_areas;
  std::vector<float> areas; // relative to their mean
  Patch_scratch scratch;
};

// One iteration of the filter on the mesh with positions `x`, for a round of the interleaved
// schedule: the normals, centroids and areas (the caller's `given_areas` if not null) of the
// moved mesh, its guidance, then n_i <- normalize(sum_j S_j W_c W_s(|g_i - g_j|) n_j) with the
// whole weights measured on the spot (fused_bilateral_sum), all in single precision (W_c of width
// sigma_c * spacing[i] in row i, sigma_c in every row if `spacing` is empty); the
// centroids as offsets from `origin`. A face whose weights sum to zero keeps its normal. The
// result, normalised again in double precision, goes to `out`.
inline void filter_round(const Flat_mesh& m, const std::vector<Vec3>& x, const Csr& nb,
                         const Guide& guide, double sigma_s, double sigma_c,
                         const std::vector<double>& spacing, const Vec3& origin,
                         const std::vector<double>* given_areas, Round_arrays& r,
                         std::vector<Vec3>& out, const Execution& exec)
{
  const std::size_t nf = m.number_of_faces();
  if(r.normals.size() != nf)
  {
    resize_large(r.normals, nf);
    resize_large(r.centroids, nf);
    resize_large(r.triangle_areas, nf);
  }
  std::vector<double>& areas = r.triangle_areas;
  for_blocks(exec, nf, [&](std::size_t begin, std::size_t end) {
    for(std::size_t f = begin; f < end; ++f)
    {
      const Face_geometry g = face_geometry(m, x, f);
      areas[f] = g.area;
      r.normals[f] = to_float4(g.normal);
      r.centroids[f] = to_float4(g.centroid - origin);
    }
  });
  if(!given_areas || r.areas.size() != nf) // the caller's stay
    r.areas = relative_areas(given_areas ? *given_areas : areas, exec);
  const std::vector<Float4>* g = &r.normals;
  if(guide.kind == Guide_kind::patch)
  {
    patch_guidance(*guide.patches, r.normals, r.areas, r.guide, r.scratch, exec);
    g = &r.guide;
  }
  else if(guide.kind == Guide_kind::field)
  {
    if(r.given.size() != nf) // it stays through the rounds
      to_float4s(*guide.field, r.given, exec);
    g = &r.given;
  }
  // where 1 / 2 sigma^2 leaves the float range, any weight but that of an equal vector vanishes
  const double inv_c = std::min(1e30, 1.0 / (2.0 * sigma_c * sigma_c));
  const float scale_s = float(-std::min(1e30, 1.0 / (2.0 * sigma_s * sigma_s)));
  if(out.size() != nf)
    resize_large(out, nf);
  for_blocks(exec, nf, [&](std::size_t begin, std::size_t end) {
    for(std::size_t i = begin; i < end; ++i)
    {
      const float row_scale_c = float(-row_spatial_scale(spacing, i, inv_c));
      const Float4 sum = fused_bilateral_sum(r.centroids.data(), g->data(), r.normals.data(),
                                             r.areas.data(), nb.items.data(), nb.begin(i),
                                             nb.end(i), i, row_scale_c, scale_s);
      Vec3 v = to_vec3(sum);
      if(!normalize(v))
      {
        v = to_vec3(r.normals[i]);
        if(!normalize(v))
          v = Vec3{};
      }
      out[i] = v;
    }
  });
}

// The weights iterate_local starts from: the spatial parts if the range part is to be measured
// again in each iteration, the whole weights measured once on the input's guidance if not.
inline std::vector<Local_weight> local_weights(const Normal_field& field, double sigma_s,
                                               double sigma_c, bool recompute_weights,
                                               const Guide& guide, const Execution& exec = {})
{
  if(recompute_weights)
    return spatial_weights(field, sigma_c, exec);
  if(guide.kind == Guide_kind::normals)
    return input_weights<Local_weight>(field, field.normals, sigma_s, sigma_c, exec);
  return input_weights<Local_weight>(
    field, guidance_vectors(guide, field.normals, field.areas, exec), sigma_s, sigma_c, exec);
}

inline bool filter_normals_local(const Normal_field& field, double sigma_s, double sigma_c,
                                 unsigned iterations, bool recompute_weights, const Guide& guide,
                                 std::vector<Vec3>& out, const Progress& progress,
                                 const Execution& exec = {})
{
  return iterate_local(field,
                       local_weights(field, sigma_s, sigma_c, recompute_weights, guide, exec),
                       sigma_s, iterations, recompute_weights, guide, out, progress, exec);
}

// How quickly the plain filter settles on `field`: the area-weighted mean angle by which the
// normals turn in iteration filter_decay_iteration over the mean angle they turn in the first,
// with recomputed weights and the normals as their own guidance (the defaults' filter), over the
// faces of `in_region` (all if empty). Noise on a piecewise smooth surface is gone in a few
// iterations and the filter then nearly stops (0.03-0.045 at low noise on the benchmark's CAD
// models); on fine organic detail it keeps eroding the detail (0.08-0.11), which wants fewer
// iterations at the same noise level (automatic_normal_iterations). -1 where the first iteration
// turns nothing. Deterministic and the same for any number of threads: the rows are independent
// and the sums run in face order.
// These iterations are the first ones of a run of the same filter, bit for bit: the result keeps
// the normals after each iteration of the ladder up to filter_decay_iteration (1, 2, 3 and 5),
// from which normals_after gives them as iterate_local would return them, and the state after
// the last, from which a longer run goes on (iterate_local's `start`), so that such a run need
// not filter again.
constexpr unsigned filter_decay_iteration = 5;

struct Filter_decay
{
  double decay = -1;
  std::array<std::vector<Float4>, 3> early; // after iterations 1, 2 and 3
  std::vector<Vec3> last;                   // after filter_decay_iteration, as iterate_local returns them
  std::vector<Float4> state;                // the same, in the precision the iterations run in
  // iterate_local's result after `k` iterations, if kept (k in 1, 2, 3, 5); else empty
  std::vector<Vec3> normals_after(unsigned k, const Execution& exec = {}) const
  {
    std::vector<Vec3> out;
    if(k == filter_decay_iteration)
      out = last;
    else if(k >= 1 && k <= early.size() && !early[k - 1].empty())
      normalized_vec3s(early[k - 1], out, exec);
    return out;
  }
};

inline Filter_decay filter_decay(const Normal_field& field, const std::vector<char>& in_region,
                                 double sigma_s, double sigma_c, const Execution& exec = {})
{
  Filter_decay d;
  const std::vector<Local_weight> w = spatial_weights(field, sigma_c, exec);
  double first = 0, fifth = 0;
  const Iteration_observer after = [&](unsigned k, const std::vector<Float4>& before,
                                       const std::vector<Float4>& now) {
    if(k <= d.early.size())
      d.early[k - 1] = now;
    if(k == filter_decay_iteration)
      d.state = now;
    if(k != 1 && k != filter_decay_iteration)
      return;
    double sum = 0, area = 0;
    for(std::size_t i = 0; i < now.size(); ++i)
    {
      if(!in_region.empty() && !in_region[i])
        continue;
      const Vec3 a = to_vec3(before[i]), b = to_vec3(now[i]);
      sum += field.areas[i] * std::atan2(std::sqrt(squared_length(cross(a, b))), dot(a, b));
      area += field.areas[i];
    }
    (k == 1 ? first : fifth) = area > 0 ? sum / area : 0.0;
  };
  iterate_local(field, w, sigma_s, filter_decay_iteration, true, Guide{}, d.last, Progress{}, exec,
                &after);
  d.decay = first > 0 ? fifth / first : -1.0;
  return d;
}

// The step between the faces planar_share and curved_share measure: every face up to `samples`
// faces, then evenly spaced so that at most `samples` are.
inline std::size_t sample_stride(std::size_t n, std::size_t samples)
{
  return std::max<std::size_t>(1, (n + samples - 1) / std::max<std::size_t>(1, samples));
}

// The share of the area of a piecewise planar surface: how much of the area of the faces of
// `in_region` (all if empty) has its normal within `tolerance` (radians) of one of `planes`
// directions, found one after the other: each is the densest cell of a grid on the faces of the
// cube around the unit sphere (cells `tolerance` wide at the cube's face centres), among the
// normals no direction has taken yet, moved twice to the area-weighted mean of those within
// `tolerance` of it; it then takes them. On a surface made of a few planes, the filtered normals
// gather at the planes' normals and the share nears 1; a curved surface spreads them over
// directions no handful of cells can cover. The defaults measure it on the normals of the trial
// iterations of filter_decay (planar_share_threshold in setup.h). At most `samples` faces are
// measured, evenly spaced in the order of the faces (spatial: Flat_mesh), which keeps it at a
// few milliseconds on large meshes (measured on nefertiti-100k: 19 ms for all 100k faces).
// Deterministic (one thread, sums in face order, ties to the first cell in the grid's order)
// and invariant to scale.
inline double planar_share(const std::vector<Vec3>& normals, const std::vector<double>& areas,
                           const std::vector<char>& in_region, unsigned planes, double tolerance,
                           std::size_t samples = 20000)
{
  const std::size_t n = normals.size();
  const std::size_t stride = sample_stride(n, samples);
  const double cos_tolerance = std::cos(tolerance), cell = std::tan(tolerance);
  // each face's cell: the cube face its normal points through (the axis of its largest
  // component and that component's sign), then the two other components over it, in cells
  std::vector<std::pair<std::uint64_t, Index>> cells;
  cells.reserve(n / stride + 1);
  double total = 0;
  for(std::size_t i = 0; i < n; i += stride)
  {
    if(!in_region.empty() && !in_region[i])
      continue;
    const Vec3& v = normals[i];
    const double c[3] = {v.x, v.y, v.z};
    int axis = 0;
    for(int k = 1; k < 3; ++k)
      if(std::abs(c[k]) > std::abs(c[axis]))
        axis = k;
    if(!(std::abs(c[axis]) > 0) || !(areas[i] > 0))
      continue;
    auto at = [&](int k) { // 1 / cell < 2^20: the index fits in 21 bits
      return std::uint64_t(std::int64_t(std::floor(c[k] / std::abs(c[axis]) / cell)) + (1 << 20));
    };
    const std::uint64_t side = std::uint64_t(2 * axis + (c[axis] > 0 ? 1 : 0));
    cells.emplace_back((side << 42) | (at((axis + 1) % 3) << 21) | at((axis + 2) % 3), Index(i));
    total += areas[i];
  }
  if(!(total > 0))
    return 0;
  std::sort(cells.begin(), cells.end());
  // the normals and areas in the cells' order, so that every pass below reads them in a row
  const std::size_t m = cells.size();
  std::vector<Vec3> un(m);
  std::vector<double> ua(m);
  for(std::size_t k = 0; k < m; ++k)
  {
    un[k] = normals[cells[k].second];
    ua[k] = areas[cells[k].second];
  }
  std::vector<char> taken(m, 0);
  double share = 0;
  for(unsigned plane = 0; plane < planes; ++plane)
  {
    // the densest cell among the normals not taken yet
    double densest = 0;
    std::size_t from = 0, to = 0;
    for(std::size_t b = 0; b < m;)
    {
      std::size_t e = b;
      double a = 0;
      for(; e < m && cells[e].first == cells[b].first; ++e)
        if(!taken[e])
          a += ua[e];
      if(a > densest)
      {
        densest = a;
        from = b;
        to = e;
      }
      b = e;
    }
    if(!(densest > 0))
      break;
    Vec3 d;
    for(std::size_t k = from; k < to; ++k)
      if(!taken[k])
        d += ua[k] * un[k];
    if(!normalize(d))
      break;
    for(int move = 0; move < 2; ++move)
    {
      Vec3 mean;
      for(std::size_t k = 0; k < m; ++k)
        if(!taken[k] && dot(un[k], d) >= cos_tolerance)
          mean += ua[k] * un[k];
      if(!normalize(mean))
        break;
      d = mean;
    }
    for(std::size_t k = 0; k < m; ++k)
      if(!taken[k] && dot(un[k], d) >= cos_tolerance)
      {
        taken[k] = 1;
        share += ua[k];
      }
  }
  return share / total;
}

// The share of the area that is smoothly curved, measured on the same normals as planar_share:
// the faces (of `in_region`, all if empty) whose normal turns by more than half `tolerance`
// against one of the faces across its edges, by less than 0.5 radians against each (a crease
// turns more), and whose neighbours' mean normal lies within curved_evenness of that largest turn
// of its own. On a cylinder or a sphere the neighbours turn evenly around the face, so their mean
// stays close to it; a face left tilted by noise, or one beside a crease, differs from that mean
// about as much as from its most different neighbour. A surface of planes whose filtered normals
// gather at a few directions can still have curved parts (the bosses and holes of a machined
// part) that the guided method at the planar defaults would cut into facets; this measures them
// (curved_share_below in setup.h). Faces on a border or on an edge of three or more faces do
// not count. Every stride-th face is measured, as in planar_share; deterministic and invariant
// to scale.
constexpr double curved_evenness = 0.05;
inline double curved_share(const Flat_mesh& m, const std::vector<Vec3>& normals,
                           const std::vector<double>& areas, const std::vector<char>& in_region,
                           double tolerance, std::size_t samples = 20000)
{
  const std::size_t n = normals.size();
  const std::size_t stride = sample_stride(n, samples);
  const double least_turn = 0.5 * tolerance, most_turn = 0.5;
  double total = 0, curved = 0;
  for(std::size_t f = 0; f < n; f += stride)
  {
    if(!in_region.empty() && !in_region[f])
      continue;
    if(!(areas[f] > 0))
      continue;
    total += areas[f];
    Vec3 mean;
    double turn = 0;
    bool inner = true;
    for(int k = 0; k < 3 && inner; ++k)
    {
      const Index g = face_across(m, f, k);
      if(g == no_face || g == many_faces)
        inner = false;
      else
      {
        mean += normals[g];
        turn = std::max(turn, std::acos(std::min(1.0, std::max(-1.0, dot(normals[g], normals[f])))));
      }
    }
    if(!inner || !(turn > least_turn) || !(turn < most_turn) || !normalize(mean))
      continue;
    if(std::acos(std::min(1.0, dot(mean, normals[f]))) < curved_evenness * turn)
      curved += areas[f];
  }
  return total > 0 ? curved / total : 0.0;
}

// The share of the area along sharp edges, measured on the same normals as planar_share: the
// faces (of `in_region`, all if empty) across one of whose edges the normal turns by more than
// crease_turn. On a CAD model, about the width of a face on either side of each sharp edge: a
// tenth of the area on the benchmark's fandisk and block (0.104-0.124 at 0.1-0.3 mean edge
// lengths of noise, the clean meshes 0.11), a twentieth on remeshed parts whose planes and
// cylinders are many faces wide (0.035-0.066). It follows the resolution of the mesh against its features, not
// the noise: the turns at a CAD model's edges are far above the filtered noise. At most
// `samples` faces are measured, evenly spaced in the order of the faces (spatial: Flat_mesh).
// Deterministic and invariant to scale.
constexpr double crease_turn = 0.5235987755982988; // 30 degrees, in radians
inline double crease_share(const Flat_mesh& m, const std::vector<Vec3>& normals,
                           const std::vector<double>& areas, const std::vector<char>& in_region,
                           std::size_t samples = 5000)
{
  const std::size_t n = normals.size();
  const std::size_t stride = sample_stride(n, samples);
  const double cos_turn = std::cos(crease_turn);
  double total = 0, crease = 0;
  for(std::size_t f = 0; f < n; f += stride)
  {
    if((!in_region.empty() && !in_region[f]) || !(areas[f] > 0))
      continue;
    total += areas[f];
    for(int k = 0; k < 3; ++k)
    {
      const Index g = face_across(m, f, k);
      if(g != no_face && g != many_faces && dot(normals[g], normals[f]) < cos_turn)
      {
        crease += areas[f];
        break;
      }
    }
  }
  return total > 0 ? crease / total : 0.0;
}

} // namespace internal
} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_INTERNAL_NORMAL_FILTER_H
