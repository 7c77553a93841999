// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The order in which denoise_mesh runs the normal filter and the vertex update: once each, or
// interleaved.

#ifndef CGAL_MESH_DENOISING_INTERNAL_SCHEDULE_H
#define CGAL_MESH_DENOISING_INTERNAL_SCHEDULE_H

#include <CGAL/Mesh_denoising/internal/setup.h>

#include <algorithm>
#include <vector>

namespace CGAL {
namespace Mesh_denoising {
namespace internal {

// Filters the normals of `p` (the scheme, neighbourhood, weights and guidance that `s` and `p`
// name) into `normals` and moves the vertices `x` (read from `p`) to fit them. Without
// interleaving: the filter (K local iterations, or one global solve), then T vertex iterations.
// Interleaved (Zhang et al. 2015): K rounds of one local iteration (or one global solve) and T
// vertex iterations, each round starting from the normals, centroids and areas of the moved
// mesh (the caller's areas, if given, stay); the neighbourhoods are those of the input, and fixed
// weights are those measured on the input. Where the weights are recomputed, a round measures
// them whole in one fused pass in single precision (filter_round). `normals` are the last round's
// filtered normals.
// Returns false if cancelled.
template <typename Solver>
bool denoise(Problem& p, const Settings& s, Solver& solver, std::vector<Vec3>& x,
             std::vector<Vec3>& normals, const Progress& progress, const Execution& exec)
{
  const bool local = s.scheme == Scheme::local;
  const unsigned rounds = s.interleave ? std::max(1u, s.normal_iterations) : 1u;
  const unsigned iterations = s.interleave ? std::min(1u, s.normal_iterations) : s.normal_iterations;
  const Guide guide = p.guide();
  Normal_field& field = p.field;
  x = p.mesh.points;
  std::vector<Local_weight> fixed; // measured once, on the input
  // rounds of one local iteration with recomputed weights: fused (filter_round)
  const bool fused = local && s.interleave && s.recompute_weights && iterations == 1;
  Round_arrays round;
  const Vec3 origin = bounding_box_center(x);
  if(local && !s.recompute_weights)
    fixed = local_weights(field, p.sigma_s, p.sigma_c, false, guide, exec);
  // The fused rounds measure the moved mesh themselves: the input's centroids are not read again,
  // nor its normals but for a region's outside. They go before the rounds' arrays come (some
  // 50 bytes per face off the peak).
  if(fused)
  {
    std::vector<Vec3>().swap(field.centroids);
    if(p.mesh.in_region.empty())
      std::vector<Vec3>().swap(field.normals);
  }
  // the faces that bridge a gap (gap_faces), found once on the input for every round
  const Gap_faces gaps = s.repair_fold_overs ? gap_faces(p.mesh, p.mesh.points) : Gap_faces();
  // and the repair's bounds (repair_bounds), from the input and its noise level (the tangential
  // one is 0: only the steps that unfold are taken, so nothing is summed from round to round)
  Repair_bounds bounds;
  if(s.repair_fold_overs)
  {
    if(p.noise.level < 0)
      p.noise = estimate_noise(p.mesh, exec);
    bounds = repair_bounds(p.mesh, p.mesh.points, p.noise.level);
  }
  const double normal_share = local ? 0.5 : 0.0, round_share = progress.scale / double(rounds);
  for(unsigned r = 0; r < rounds; ++r)
  {
    // the fused rounds measure the moved mesh themselves
    if(r > 0 && !fused)
      compute_face_normals_and_centroids(p.mesh, x, field.normals, field.centroids,
                                         p.given_areas ? nullptr : &field.areas, exec);
    const double start = progress.offset + double(r) * round_share;
    if(local)
    {
      const Progress filter_progress{progress.callback, start, round_share * normal_share};
      if(fused)
      {
        // one iteration, its whole weights measured on the moved mesh at once
        filter_round(p.mesh, x, field.neighbors, guide, p.sigma_s, p.sigma_c, field.spacing,
                     origin, p.given_areas ? &field.areas : nullptr, round, normals, exec);
        if(!filter_progress(1.0))
          return false;
      }
      else if(p.filtered_iterations == iterations && !p.filtered.empty())
      {
        // the automatic K's measurement ran these iterations already (filter_decay; kept by
        // resolve_automatic only where they are this filter's, once, with recomputed weights)
        normals.swap(p.filtered);
        std::vector<Vec3>().swap(p.filtered);
        if(!filter_progress(1.0))
          return false;
      }
      else
      {
        std::vector<Local_weight> spatial; // measured on the current centroids
        if(s.recompute_weights)
          spatial = spatial_weights(field, p.sigma_c, exec);
        const std::vector<Local_weight>& w = s.recompute_weights ? spatial : fixed;
        // the automatic choice's trial ran the first of these iterations (filter_decay; kept by
        // resolve_automatic, as above, only for this filter and a longer K): the filter goes on
        // from where it stopped
        const bool resume = !p.resume.empty();
        const unsigned done = resume ? filter_decay_iteration : 0;
        const bool finished =
          iterate_local(field, w, p.sigma_s, iterations - done, s.recompute_weights, guide,
                        normals, filter_progress, exec, nullptr, resume ? &p.resume : nullptr);
        std::vector<Float4>().swap(p.resume);
        if(!finished)
          return false;
      }
    }
    else
      filter_normals_global(field, p.sigma_s, p.sigma_c, s.lambda, guide, solver, normals, exec);
    keep_outside_normals(p.mesh, field.normals, normals); // the faces outside a region
    // the last round ends where the caller's share ends, exactly
    const double end = r + 1 < rounds ? -1.0
                       : (progress.end >= 0 ? progress.end : progress.offset + progress.scale);
    const Progress vertex_progress{progress.callback, start + round_share * normal_share,
                                   round_share * (1.0 - normal_share), end};
    Vertex_update update = s.vertex_update(&p.mesh.points);
    update.sweep_folds = r + 1 == rounds; // the fold sweep after the last round only
    update.gaps = &gaps;
    update.tangential_bound = bounds.tangential;
    update.sweep_bound = bounds.sweep;
    if(!update_vertices(p.mesh, normals, update, x, vertex_progress, exec, &origin))
      return false;
  }
  return true;
}

} // namespace internal
} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_INTERNAL_SCHEDULE_H
