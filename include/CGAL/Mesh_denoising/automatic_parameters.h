// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What denoise_mesh chooses for a mesh when the caller leaves a parameter to its default, and
// the noise estimate those choices come from.

#ifndef CGAL_MESH_DENOISING_AUTOMATIC_PARAMETERS_H
#define CGAL_MESH_DENOISING_AUTOMATIC_PARAMETERS_H

#include <CGAL/Mesh_denoising/filter_face_normals.h>

namespace CGAL {
namespace Mesh_denoising {

/// \ingroup PkgMeshDenoisingRef
/// Every parameter `denoise_mesh()` uses for a mesh, the caller's where given, otherwise the
/// default chosen for this mesh.
struct Automatic_parameters
{
  /// the noise estimate the automatic amount of smoothing comes from, in mean edge lengths
  /// (`estimate_noise_level()`)
  double noise_level = 0;
  /// the tail of the same residuals: their 90th-percentile scale over their median scale, 1 for
  /// Gaussian noise, more with impulses or sharp features (`estimate_noise_level()`)
  double noise_tail = 1;
  /// the share of the measured vertices that are isolated outliers: far off the surface their
  /// neighbours describe while those neighbours are not (impulses, not sharp features)
  double isolated_outliers = 0;
  /// Scheme I, plain filter: how quickly the filter settles, the area-weighted mean angle the
  /// normals turn in its fifth iteration over that of its first (recomputed weights), which
  /// scales the automatic number of iterations under a noise level of 0.11; measured where
  /// `number_of_iterations` is automatic and the noise level under 0.28 (with the guidance
  /// automatic, or with `sigma_s` automatic: the trial of the shares below), or under 0.45 with
  /// the guidance automatic where under 5% of the faces are folded (`folded_share`), or under
  /// 0.11; -1 where it was not measured
  double filter_decay = -1;
  /// The share of the area whose normals, after the same five iterations, lie within
  /// \f$ 4° + 10° \nu \f$ of one of 12 directions (where `filter_decay` was measured with
  /// `Guidance::automatic` or an automatic `sigma_s`); -1 where it was not measured
  double planar_share = -1;
  /// The share of the area that is smoothly curved, on the same normals: faces whose neighbours
  /// across their edges turn evenly around them, as on a cylinder; measured where `planar_share`
  /// is at least 0.78, -1 elsewhere
  double curved_share = -1;
  /// The share of the area along sharp edges, on the same normals: faces across one of whose
  /// edges the normal turns by more than 30°; measured where `planar_share` is at least 0.4,
  /// -1 elsewhere. Under 0.09 (with `sigma_s` automatic, an even spacing and a noise level of
  /// at least 0.03), the plain filter's automatic number of iterations is scaled up
  /// (`sparse_creases`)
  double crease_share = -1;
  /// The share of the input's faces that are folded (`count_folded_faces()`), measured where the
  /// guidance is automatic, the number of iterations too and the noise level from 0.28 to 0.45
  /// (local scheme), where it chooses between the guided method and the plain filter; -1 elsewhere
  double folded_share = -1;
  /// whether the plain filter's automatic number of iterations was scaled up for sharp edges
  /// few for the resolution (`crease_share` under 0.09; `automatic_parameters()`)
  bool sparse_creases = false;
  /// whether `planar_share` is at least 0.78 and `curved_share` under 0.02: the input is taken as
  /// piecewise planar and denoised with the guided method and the planar defaults
  /// (`automatic_parameters()`)
  bool piecewise_planar = false;
  /// whether the input is taken as mostly planar: not piecewise planar, a `planar_share` of at
  /// least 0.5, and `isolated_outliers` under 0.035; the plain filter then runs at `sigma_s` 0.3
  /// with more iterations (`automatic_parameters()`)
  bool mostly_planar = false;
  Scheme scheme = Scheme::local; ///< the normal filter: Scheme I or Scheme II
  Guidance guidance = Guidance::none; ///< `Guidance::none` also with a `guidance_normal_map`
  Face_neighborhood face_neighborhood = Face_neighborhood::vertex; ///< the faces a face is filtered with
  double neighborhood_radius = 0; ///< of `Face_neighborhood::radius`; 0 for the others
  double sigma_s = 0; ///< the range width, on normal (or guidance) differences
  double sigma_c = 0; ///< the spatial width, in mesh units: its mean over the faces if adaptive
  /// whether the spatial width of each face is `sigma_c` scaled by the local face spacing
  /// (`adaptive_sigma_c`): not with a radius neighbourhood, which is one size everywhere
  bool adaptive_sigma_c = false;
  unsigned number_of_iterations = 0; ///< Scheme I: normal iterations, or rounds if interleaved
  double lambda = 0;                 ///< Scheme II: the weight of the data term
  unsigned number_of_vertex_iterations = 0; ///< vertex iterations (per round, if interleaved)
  bool interleave_vertex_updates = false; ///< whether vertex iterations follow each normal iteration
  bool recompute_weights = false; ///< Scheme I: range weights measured again at each iteration
  bool repair_fold_overs = false; ///< whether the vertex update runs the fold-over repair
  double strength = 1; ///< the caller's `strength`, which scaled the amount of smoothing
};

namespace internal {

// What automatic_parameters reports, from the settings and the problem read_resolved made (the
// noise is measured here if no automatic choice needed it).
inline Automatic_parameters parameters_used(const Settings& s, const Problem& p, const Execution& exec)
{
  Automatic_parameters a;
  const Noise_estimate n = p.noise.level >= 0 ? p.noise : estimate_noise(p.mesh, exec);
  a.noise_level = n.level;
  a.noise_tail = n.tail;
  a.isolated_outliers = n.isolated;
  a.filter_decay = p.decay;
  a.planar_share = p.planar_share;
  a.curved_share = p.curved_share;
  a.crease_share = p.crease_share;
  a.folded_share = p.folded_share;
  a.sparse_creases = p.sparse_creases;
  a.mostly_planar = p.mostly_planar;
  a.piecewise_planar = p.piecewise_planar;
  a.scheme = s.scheme;
  a.guidance = s.guide == Guide_kind::patch ? Guidance::patch : Guidance::none;
  a.face_neighborhood = s.neighborhood;
  a.neighborhood_radius = s.neighborhood == Face_neighborhood::radius ? p.radius : 0.0;
  a.sigma_s = p.sigma_s;
  a.sigma_c = p.sigma_c;
  a.adaptive_sigma_c = !p.field.spacing.empty();
  a.number_of_iterations = s.normal_iterations;
  a.lambda = s.lambda;
  a.number_of_vertex_iterations = s.vertex_iterations;
  a.interleave_vertex_updates = s.interleave;
  a.recompute_weights = s.recompute_weights;
  a.repair_fold_overs = s.repair_fold_overs;
  a.strength = s.strength;
  return a;
}

} // namespace internal

/*!
  \ingroup PkgMeshDenoisingRef

  Estimates the noise of `tm` from its vertices alone, in units of the mean edge length: at
  each vertex that is free to move (not on an open boundary, not constrained), a quadric height
  field is fitted by least squares to the other vertices of its 2-ring, in the frame of the
  vertex normal, and the level is the median distance of the vertices from their fitted
  quadrics, divided by 0.6745 (the standard deviation, for Gaussian residuals). A quadric
  follows curvature, which a plane would count as noise; the median ignores the few vertices on
  sharp edges and corners. At most 20000 vertices are measured, evenly spaced along a Morton
  curve through the mesh (the order the package works in).
  On the benchmark's clean models it reads under 0.03; with Gaussian noise of level k in random
  directions (`add_noise()`), 0.5 k to 1.0 k, depending on the model (doc/results.md).

  Deterministic, the same for any number of threads, and invariant to scale. 0 if no vertex can
  be measured.

  \param tm the triangle mesh
  \param np `vertex_point_map`, `vertex_index_map`, `face_index_map`, `vertex_is_constrained_map`
  \pre `CGAL::is_triangle_mesh(tm)`; otherwise `std::invalid_argument` is thrown.
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh,
          typename NamedParameters = parameters::Default_named_parameters>
double estimate_noise_level(const TriangleMesh& tm,
                            const NamedParameters& np = parameters::default_values())
{
  const internal::Execution exec = internal::execution_of<ConcurrencyTag>();
  internal::Problem p = internal::read_problem(tm, internal::Settings(), np, false, exec);
  return internal::estimate_noise_level(p.mesh, exec);
}

/*!
  \ingroup PkgMeshDenoisingRef

  Returns every parameter that `denoise_mesh(tm, np)` would use: those `np` gives, and for the
  others the defaults, some of which `denoise_mesh()` chooses from the mesh. From the noise
  level \f$ \nu \f$ (`estimate_noise_level()`), the tail \f$ \tau \f$ and the share of
  isolated outliers \f$ i \f$ of the same measurement (`noise_tail`, `isolated_outliers`), and
  the `strength` \f$ s \f$ (default 1):
  - plain filter: `sigma_s` is 0.4, or 0.6 from \f$ \nu = 0.5 \f$ on;
  - plain filter, Scheme I: `number_of_iterations` is the value of the ladder 1, 2, 3, 5, 7,
    10, 14, 20, 30, 40 nearest in ratio to
    \f$ 34\, s\, \nu^{1.2}\, \tau^{2 \min(1,\, i / 0.06)}\, f \f$ (\f$ \tau \f$ within
    [0.5, 4]): more iterations where the noise has impulses, not where sharp features make the
    tail. At low noise, \f$ f = (d / 0.055)^{-0.5 w} \f$ within [1/3, 3], with \f$ d \f$
    the filter's decay (`filter_decay`) and \f$ w \f$ 1 up to \f$ \nu = 0.09 \f$, falling
    linearly to 0 at \f$ \nu = 0.11 \f$ (\f$ f = 1 \f$ from there on): fine organic detail,
    which the filter keeps eroding, gets fewer iterations than a piecewise smooth model at the
    same noise level, on which the filter soon settles;
  - plain filter, Scheme II: \f$ \lambda = 0.0003 / (s \nu^2) \f$, within [0.0003, 0.1];
  - guidance (`Guidance::automatic`, the default): `Guidance::patch` in the local scheme where
    \f$ \nu \ge 0.28 \f$, except, where `number_of_iterations` is automatic too and
    \f$ \nu < 0.45 \f$, on an organic shape with its noise along the normals: under 5% of its
    faces folded (`folded_share`) and, after the plain filter's first five iterations (those
    `filter_decay` measures, and its run goes on from), a planar share (below) under 0.2, where
    the plain filter follows the curved surface better; below \f$ \nu = 0.28 \f$, where
    `number_of_iterations` is automatic, the same five iterations tell whether the input is
    piecewise planar: `Guidance::patch` if at least 78% of the area has
    its normal within \f$ 4° + 10° \nu \f$ of one of 12 directions (`planar_share`) and under
    2% is smoothly curved (`curved_share`: the planar defaults would cut a boss or a hole into
    facets), `Guidance::none` otherwise;
  - a mostly planar input (found so by the same trial: not piecewise planar, a planar share of
    at least 0.5, and \f$ i < 0.035 \f$, so that the tail of the residuals comes from features,
    not impulses), plain filter: `sigma_s` 0.3, and `number_of_iterations` the ladder value
    nearest to the rule's K times \f$ \min(2, \max(1, 1 + 5 (\nu - 0.06))) \f$: a narrower
    range keeps a CAD model's edges and needs more iterations;
  - an input with sparse creases (where `sigma_s` is automatic too and \f$ \nu \ge 0.03 \f$: a
    planar share of at least 0.4, evenly spaced faces, and under 9% of the area along sharp
    edges, `crease_share` \f$ c \f$), plain filter, Scheme I: `number_of_iterations` the ladder value nearest to the
    K above times \f$ \min(4, (0.09 / c)^{2.4}) \f$: planes and cylinders many faces wide
    flatten further with more iterations before the few faces along their edges round off;
    and from \f$ c \ge 0.02 \f$ on, `number_of_vertex_iterations` 20;
  - patch guidance, Scheme I: the value of the ladder nearest in ratio to
    \f$ s \max(3, 30 (\nu / 0.28)^2) \f$ rounds; a guidance field: \f$ 30 s \f$ rounds;
    guided Scheme II: \f$ \lambda = 0.01 / s \f$;
  - a piecewise planar input: \f$ 60 s \f$ rounds of 20 vertex iterations each, `sigma_s`
    0.12: on planes, more smoothing only flattens them further, and the narrow range keeps
    concave edges next to convex ones.

  The rule was fitted with the benchmark suite on 9 of its 13 clean models; doc/results.md
  ("Automatic parameters") gives its results against the best-tuned ones, the 4 held-out models
  apart, and ("Piecewise planar inputs") how the planar test and its settings were chosen. Any
  parameter given in `np` is returned as given.

  \param tm the triangle mesh
  \param np as for `denoise_mesh()`
  \pre `CGAL::is_triangle_mesh(tm)`; otherwise `std::invalid_argument` is thrown.
  \throws std::invalid_argument for a parameter out of range, as `denoise_mesh()`.
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh,
          typename NamedParameters = parameters::Default_named_parameters>
Automatic_parameters automatic_parameters(const TriangleMesh& tm,
                                          const NamedParameters& np = parameters::default_values())
{
  const internal::Execution exec = internal::execution_of<ConcurrencyTag>();
  std::optional<internal::Problem> read;
  const Guidance guidance = internal::resolve_guidance(tm, np, exec, read);
  const auto [s, p] =
    internal::read_resolved(tm, internal::with_guidance(np, guidance), exec, std::move(read));
  return internal::parameters_used(s, p, exec);
}

} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_AUTOMATIC_PARAMETERS_H
