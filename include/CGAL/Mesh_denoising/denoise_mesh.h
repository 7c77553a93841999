// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_MESH_DENOISING_DENOISE_MESH_H
#define CGAL_MESH_DENOISING_DENOISE_MESH_H

#include <CGAL/Mesh_denoising/automatic_parameters.h>
#include <CGAL/Mesh_denoising/filter_face_normals.h>
#include <CGAL/Mesh_denoising/update_vertex_positions.h>
#include <CGAL/Mesh_denoising/internal/schedule.h>

namespace CGAL {
namespace Mesh_denoising {

namespace internal {

// denoise_mesh with the guidance resolved; `read`, if set, is the mesh resolve_guidance read.
template <typename TriangleMesh, typename NamedParameters>
bool denoise_mesh_with(TriangleMesh& tm, const NamedParameters& np, const Execution& exec,
                       std::optional<Problem> read)
{
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  auto [s, p] = read_resolved(tm, np, exec, std::move(read));
  if constexpr(!is_default_parameter<NamedParameters, internal_np::chosen_parameters_t>::value)
    if(Automatic_parameters* chosen = get_parameter(np, internal_np::chosen_parameters))
      *chosen = parameters_used(s, p, exec);
  auto solver = internal::choose_solver(np);
  std::vector<internal::Vec3> x, normals;
  if(!internal::denoise(p, s, solver, x, normals, internal::Progress{&p.callback}, exec))
    return false;
  // the normals are checked before the points are written, so that a refusal changes nothing
  if constexpr(!is_default_parameter<NamedParameters, CGAL::internal_np::face_normal_t>::value)
    internal::require_finite(normals, "filtered normals");
  internal::write_points(tm, p.mesh, x, np);
  if constexpr(!is_default_parameter<NamedParameters, CGAL::internal_np::face_normal_t>::value)
    internal::write_face_normals(tm, CGAL::get_initialized_face_index_map(tm, np), p.mesh, normals,
                                 get_parameter(np, CGAL::internal_np::face_normal));
  return true;
}

} // namespace internal

/*!
  \ingroup PkgMeshDenoisingRef

  Denoises `tm` by bilateral normal filtering (Zheng et al. 2011): filters the face normals with
  the local scheme (`filter_face_normals_local()`) or the global scheme
  (`filter_face_normals_global()`), then moves the vertices to fit them
  (`update_vertex_positions()`), or interleaves the two. The connectivity does not change;
  open-boundary vertices and constrained vertices do not move.

  `denoise_mesh(tm, parameters::guidance(Guidance::patch))` alone runs guided mesh normal
  filtering (Zhang et al. 2015) with its own defaults, measured on the benchmark's public pairs:
  rounds of one guided normal iteration and 5 vertex iterations, as many as the noise level
  asks (`automatic_parameters()`), `sigma_s` 0.28, a radius neighbourhood of twice the mean
  centroid distance. With `scheme(Scheme::global)` it is one guided solve (`lambda` 0.01), then
  10 vertex iterations. By default (`Guidance::automatic`), the local scheme runs the guided
  method on inputs whose noise level is at least 0.28 mean edge lengths, and on piecewise
  planar inputs with the planar defaults (60 rounds of 20 vertex iterations, `sigma_s` 0.12;
  `automatic_parameters()`), and the plain filter on the others; `guidance(Guidance::none)`
  always runs the plain filter.

  \tparam ConcurrencyTag as for `filter_face_normals_local()`
  \tparam TriangleMesh a model of `FaceListGraph` whose vertex point map is writable
  \param tm the triangle mesh, denoised in place
  \param np optional named parameters, in any order: all those of `filter_face_normals_local()`,
         `filter_face_normals_global()` and `update_vertex_positions()`, and:

  \cgalNamedParamsBegin
    \cgalParamNBegin{scheme}
      \cgalParamDescription{which normal filter to run}
      \cgalParamType{`CGAL::Mesh_denoising::Scheme`}
      \cgalParamDefault{`Scheme::local`}
    \cgalParamNEnd
    \cgalParamNBegin{interleave_vertex_updates}
      \cgalParamDescription{if `true`, each normal iteration (local scheme) or solve (global
                            scheme), `number_of_iterations` of them, is followed by
                            `number_of_vertex_iterations` vertex iterations, and the next one
                            starts from the normals, centroids, areas and guidance of the moved
                            mesh (Zhang et al. 2015); the neighbourhoods are those of the input.
                            If `false`, the filter runs, then the vertex update.}
      \cgalParamType{`bool`}
      \cgalParamDefault{`false`; with guidance in the local scheme, `true` (and 5 vertex
                        iterations per round)}
    \cgalParamNEnd
    \cgalParamNBegin{face_normal_map}
      \cgalParamDescription{if given, receives the filtered face normals}
      \cgalParamType{a model of `WritablePropertyMap` from `face_descriptor` to a vector type}
      \cgalParamDefault{none}
    \cgalParamNEnd
    \cgalParamNBegin{chosen_parameters}
      \cgalParamDescription{if not null, receives every parameter the call runs with, as
                            `automatic_parameters()` returns them, before the denoising starts:
                            a caller that reports the automatic choices need not pay for them
                            twice}
      \cgalParamType{`Automatic_parameters*`}
      \cgalParamDefault{`nullptr`}
    \cgalParamNEnd
    \cgalParamNBegin{callback}
      \cgalParamDescription{progress in [0, 1] over both stages; returning `false` cancels, and
                            `tm` is then left unchanged}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  The parameters whose defaults depend on the method or on the mesh (`sigma_s`, `sigma_c`,
  `adaptive_sigma_c`, `lambda`, `number_of_iterations`, `number_of_vertex_iterations`,
  `face_neighborhood`, `neighborhood_radius`, `interleave_vertex_updates`,
  `maximum_displacement`) also take a
  `std::optional` of their type; an empty one counts as not given. A tool that forwards settings
  its user may or may not have given then needs a single call (the command-line tool does this).

  \returns `false` if the callback cancelled the call, `true` otherwise.
  \pre `CGAL::is_triangle_mesh(tm)`; otherwise `std::invalid_argument` is thrown.
  \throws std::invalid_argument as the functions it calls do; `tm` is unchanged then.
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh,
          typename NamedParameters = parameters::Default_named_parameters>
#ifdef DOXYGEN_RUNNING
bool
#else
std::enable_if_t<internal::is_named_parameters<NamedParameters>::value, bool>
#endif
denoise_mesh(TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  const internal::Execution exec = internal::execution_of<ConcurrencyTag>();
  std::optional<internal::Problem> read;
  const Guidance guidance = internal::resolve_guidance(tm, np, exec, read);
  return internal::denoise_mesh_with(tm, internal::with_guidance(np, guidance), exec,
                                     std::move(read));
}

/*!
  \ingroup PkgMeshDenoisingRef

  Denoises the region `faces` of `tm`, as `denoise_mesh(tm, np)` does the whole mesh: only the
  faces of the range are filtered, and only the vertices whose faces are all in the range move.
  The vertices on the region's border, and everything outside it, stay as they were, to the bit.
  The neighbourhoods stop at the region's border: no face inside averages the normal of a face
  outside, which would pull the region towards the noise it is to lose (measured in
  doc/reference.md, "Regions"). The automatic parameters are measured on the region's vertices.
  The cost is that of the whole mesh.

  \tparam FaceRange a range of `face_descriptor` of `tm`
  \throws std::invalid_argument for a face whose index is not one of `tm`'s, and as
          `denoise_mesh(tm, np)`; `tm` is unchanged then.
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename FaceRange, typename TriangleMesh,
          typename NamedParameters = parameters::Default_named_parameters>
#ifdef DOXYGEN_RUNNING
bool
#else
std::enable_if_t<!internal::is_named_parameters<TriangleMesh>::value, bool>
#endif
denoise_mesh(const FaceRange& faces, TriangleMesh& tm,
             const NamedParameters& np = parameters::default_values())
{
  const std::vector<char> mask =
    internal::region_mask(faces, tm, CGAL::get_initialized_face_index_map(tm, np));
  return denoise_mesh<ConcurrencyTag>(tm, internal::with_region(np, &mask));
}

} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_DENOISE_MESH_H
