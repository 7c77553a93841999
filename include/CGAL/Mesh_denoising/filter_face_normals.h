// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Bilateral filtering of face normals: the local scheme (Scheme I) and the global scheme
// (Scheme II) of Zheng, Fu, Au and Tai, "Bilateral Normal Filtering for Mesh Denoising",
// IEEE TVCG 17(10), 2011.

#ifndef CGAL_MESH_DENOISING_FILTER_FACE_NORMALS_H
#define CGAL_MESH_DENOISING_FILTER_FACE_NORMALS_H

#include <CGAL/Mesh_denoising/parameters.h>
#include <CGAL/Mesh_denoising/internal/setup.h>

#if defined(CGAL_EIGEN3_ENABLED)
#include <CGAL/Mesh_denoising/Eigen_conjugate_gradient_traits.h>
#endif

namespace CGAL {
namespace Mesh_denoising {
namespace internal {

// The `sparse_linear_solver` of `np`, or the default one.
template <typename NamedParameters>
auto choose_solver(const NamedParameters& np)
{
#if defined(CGAL_EIGEN3_ENABLED)
  using Default_solver = Eigen_conjugate_gradient_traits;
#else
  using Default_solver = void;
#endif
  using Solver = typename CGAL::internal_np::Lookup_named_param_def<
    CGAL::internal_np::sparse_linear_solver_t, NamedParameters, Default_solver>::type;
  static_assert(!std::is_same<Solver, void>::value,
                "the global scheme needs Eigen (CGAL_EIGEN3_ENABLED) or a sparse_linear_solver");
  return CGAL::parameters::choose_parameter<Solver>(
    CGAL::parameters::get_parameter(np, CGAL::internal_np::sparse_linear_solver));
}

} // namespace internal

/// \ingroup PkgMeshDenoisingRef
/// The widths that the filters use when none is given, measured on the input mesh.
struct Automatic_sigmas
{
  /// \f$ \sigma_s \f$: 0.4, or 0.6 where the noise level of the input
  /// (`estimate_noise_level()`) is 0.5 mean edge lengths or more. Chosen with the benchmark
  /// suite (doc/results.md, "Automatic parameters"). The local scheme, where the number of
  /// iterations is automatic too, replaces it by 0.3 on a mostly planar input
  /// (`Automatic_parameters::mostly_planar`, which `automatic_parameters()` measures).
  double sigma_s = 0;
  /// \f$ \sigma_c \f$: the mean distance between the centroids of the pairs of faces sharing
  /// an edge (Zheng et al., Sec. 3); 0 if no two faces share an edge. With `adaptive_sigma_c`,
  /// each face's width is this times its local face spacing.
  double sigma_c = 0;
};

/*!
  \ingroup PkgMeshDenoisingRef

  Returns the \f$ \sigma_s \f$ and \f$ \sigma_c \f$ that `filter_face_normals_local()`,
  `filter_face_normals_global()` and `denoise_mesh()` use for `tm` when the caller gives none,
  but for a mostly planar input in the local scheme (`Automatic_sigmas::sigma_s`).

  \tparam TriangleMesh a model of `FaceListGraph`
  \param tm the mesh
  \param np `vertex_point_map`, `vertex_index_map`, `face_index_map`, as for
         `filter_face_normals_local()`.
  \pre `CGAL::is_triangle_mesh(tm)`; otherwise `std::invalid_argument` is thrown.
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh,
          typename NamedParameters = parameters::Default_named_parameters>
Automatic_sigmas automatic_sigmas(const TriangleMesh& tm,
                                  const NamedParameters& np = parameters::default_values())
{
  const internal::Execution exec = internal::execution_of<ConcurrencyTag>();
  internal::Problem p = internal::read_problem(tm, internal::Settings(), np, false, exec);
  std::vector<internal::Vec3> normals, centroids;
  internal::compute_face_normals_and_centroids(p.mesh, p.mesh.points, normals, centroids, nullptr,
                                               exec);
  const internal::Edge_adjacent_statistics e =
    internal::edge_adjacent_statistics(p.mesh, centroids, exec);
  return {internal::automatic_sigma_s(internal::estimate_noise_level(p.mesh, exec)),
          e.mean_centroid_distance};
}

/*!
  \ingroup PkgMeshDenoisingRef

  Filters the face normals of `tm` with the local, iterative scheme (Scheme I) of Zheng et al.:
  `number_of_iterations` Jacobi iterations of Eq. 6,
  \f$ n_i \leftarrow \mathrm{normalize}\big(\sum_{j \in N(i)} S_j\, W_c(\|c_i-c_j\|)\, W_s(\|g_i-g_j\|)\, n_j\big) \f$,
  with Gaussian weights \f$ W_c \f$ of width \f$ \sigma_c \f$ and \f$ W_s \f$ of width \f$ \sigma_s \f$,
  where the guidance \f$ g \f$ is the normals themselves (\f$ g = n \f$, the default), a patch
  guidance (Zhang et al., "Guided Mesh Normal Filtering", 2015) or a field the caller gives.
  The mesh is not modified; call `update_vertex_positions()` to move the vertices, or
  `denoise_mesh()`, which can also interleave the two.

  A face whose weights sum to zero keeps its normal. A degenerate face (zero area) has the zero
  vector as its input normal and takes the filtered normal of its neighbours, if it has any.

  Cost: linear in the number of faces times the neighbourhood size, per iteration.

  \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default), `CGAL::Parallel_tag` (needs TBB:
          `CGAL_LINKED_WITH_TBB`) or `CGAL::Parallel_if_available_tag`. The result is the same,
          to the last bit, whatever the tag and the number of threads.
  \tparam TriangleMesh a model of `FaceListGraph`
  \tparam FaceNormalMap a model of `WritablePropertyMap` with
          `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and a vector type
          constructible from three `double`s (e.g. `Kernel::Vector_3`) as value type
  \tparam NamedParameters a sequence of named parameters, built with the functions of
          `CGAL::Mesh_denoising::parameters` (a plain `CGAL::parameters` pack is also accepted)

  \param tm the triangle mesh
  \param face_normals receives the filtered unit normal of every face
  \param np optional named parameters, in any order:

  \cgalNamedParamsBegin
    \cgalParamNBegin{sigma_s}
      \cgalParamDescription{width \f$ \sigma_s \f$ of the range Gaussian on \f$ \|n_i - n_j\| \f$
                            (Eq. 4): the main control. Larger values smooth more and keep fewer
                            features. Typical range 0.2 to 0.6.}
      \cgalParamType{`double`, positive}
      \cgalParamDefault{`automatic_sigmas(tm).sigma_s` (0.4, or 0.6 on strong noise); with
                        guidance, 0.28}
    \cgalParamNEnd
    \cgalParamNBegin{sigma_c}
      \cgalParamDescription{width \f$ \sigma_c \f$ of the spatial Gaussian on the centroid distance
                            (Eq. 5), in the units of the mesh}
      \cgalParamType{`double`, positive}
      \cgalParamDefault{`automatic_sigmas(tm).sigma_c`}
    \cgalParamNEnd
    \cgalParamNBegin{adaptive_sigma_c}
      \cgalParamDescription{if `true`, the spatial width of face \f$ i \f$ is \f$ \sigma_c \f$ times
                            its local face spacing: the mean distance from its centroid to those of
                            its neighbours, over the mean of that over all faces, averaged over the
                            face and its neighbours. It is near 1 on an evenly sampled mesh. On a
                            mesh whose faces differ much in size, one width smooths the small faces
                            far more than the large ones. If `false`, one width for every face, as
                            in the paper. A radius neighbourhood keeps one width.}
      \cgalParamType{Boolean, or a `std::optional` of it (empty: not given)}
      \cgalParamDefault{chosen from the mesh where `sigma_c` is not given either: `true` if at
                        least half of the area lies in faces spaced more than twice the mean
                        centroid distance (a face's spacing taken as that of two equilateral
                        faces of its area), `false` otherwise; `false` with a `sigma_c` given}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_iterations}
      \cgalParamDescription{number \f$ K \f$ of normal iterations}
      \cgalParamType{an integer from 0 to 100000}
      \cgalParamDefault{chosen from the noise level of the input, times `strength`
                        (`automatic_parameters()`); with patch guidance, from 3 to 40, also
                        chosen from the noise level; with a guidance field, 30 (times
                        `strength`)}
    \cgalParamNEnd
    \cgalParamNBegin{face_neighborhood}
      \cgalParamDescription{the neighbourhood \f$ N(i) \f$: faces sharing an edge
                            (`Face_neighborhood::edge`, \f$ N_I \f$) or a vertex
                            (`Face_neighborhood::vertex`, \f$ N_{II} \f$) with \f$ f_i \f$, or
                            \f$ f_i \f$ and the faces reachable from it across shared vertices
                            through faces whose centroids lie within `neighborhood_radius` of
                            \f$ c_i \f$ (`Face_neighborhood::radius`, Zhang et al. 2015; the
                            global scheme leaves \f$ f_i \f$ out and makes it symmetric)}
      \cgalParamType{`CGAL::Mesh_denoising::Face_neighborhood`}
      \cgalParamDefault{`Face_neighborhood::vertex`; with guidance, `Face_neighborhood::radius`}
    \cgalParamNEnd
    \cgalParamNBegin{neighborhood_radius}
      \cgalParamDescription{the radius of `Face_neighborhood::radius`, in the units of the mesh;
                            given with another neighbourhood, it is an error}
      \cgalParamType{`double`, positive and finite}
      \cgalParamDefault{twice the mean distance between the centroids of edge-adjacent faces}
    \cgalParamNEnd
    \cgalParamNBegin{guidance}
      \cgalParamDescription{what the range Gaussian is evaluated on: the normals themselves
                            (`Guidance::none`, the filter of Zheng et al.), or the patch guidance
                            of Zhang et al. 2015 (`Guidance::patch`), measured again from the
                            current normals before every iteration. Guidance separates the two
                            sides of sharp edges far better than noisy normals do: use it for CAD
                            models and strong noise. Given alone, it brings the guided method's
                            own defaults for the parameters not given: `sigma_s` 0.28, the
                            radius neighbourhood, as many iterations as the noise level asks
                            (local scheme), and in `denoise_mesh()` interleaved vertex updates,
                            5 per iteration. `Guidance::automatic` lets `denoise_mesh()` choose
                            (the patch guidance in the local scheme from a noise level of 0.28
                            on); the filters alone take it as `Guidance::none`.}
      \cgalParamType{`CGAL::Mesh_denoising::Guidance`}
      \cgalParamDefault{`Guidance::automatic`}
    \cgalParamNEnd
    \cgalParamNBegin{guidance_normal_map}
      \cgalParamDescription{a guidance field of the caller's (joint filtering): normals from a
                            cleaner scan of the same part, its CAD model, or a learned predictor,
                            kept through the iterations. Each vector is normalised. Brings the
                            guided method's defaults, as `guidance`; cannot be given with
                            `guidance(Guidance::patch)`.}
      \cgalParamType{a model of `ReadablePropertyMap` from `face_descriptor` to a vector type with
                     `x()`, `y()` and `z()`; no vector may be zero or have a NaN or infinite
                     coordinate}
      \cgalParamDefault{none}
    \cgalParamNEnd
    \cgalParamNBegin{strength}
      \cgalParamDescription{scales the automatic amount of smoothing: the number of iterations
                            (local scheme) is \f$ s \f$ times what the noise level asks for, to
                            the nearest value of the ladder of `automatic_parameters()`, and
                            \f$ \lambda \f$ (global scheme) is divided by \f$ s \f$; no effect
                            on a value given. 2 smooths more, 0.5 less (doc/results.md gives
                            what they measure).}
      \cgalParamType{`double`, in (0, 100]}
      \cgalParamDefault{1}
    \cgalParamNEnd
    \cgalParamNBegin{recompute_weights}
      \cgalParamDescription{if `true`, the range weights are measured on the current normals at
                            every iteration; if `false`, once on the input normals (the paper's
                            choice). Recomputing preserves features better, most of all at high
                            noise, for the same cost per iteration.}
      \cgalParamType{`bool`}
      \cgalParamDefault{`true`}
    \cgalParamNEnd
    \cgalParamNBegin{edge_is_constrained_map}
      \cgalParamDescription{the caller's creases, barriers of every neighbourhood: the
                            neighbourhood of a face holds only the faces of its usual one (edge,
                            vertex or radius; and the patches of the guidance) that can be
                            reached from it without crossing a constrained edge. In the global
                            scheme, the pairs in each other's neighbourhood.}
      \cgalParamType{a model of `ReadablePropertyMap` from `edge_descriptor` to `bool`}
      \cgalParamDefault{no constrained edge}
    \cgalParamNEnd
    \cgalParamNBegin{face_area_map}
      \cgalParamDescription{the sampling weights \f$ S_j \f$}
      \cgalParamType{a model of `ReadablePropertyMap` from `face_descriptor` to a number}
      \cgalParamDefault{the triangle areas of `tm`}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{the positions of the vertices}
      \cgalParamType{a model of `ReadablePropertyMap` from `vertex_descriptor` to a point type}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_index_map}
      \cgalParamDescription{an index map of the vertices, from 0 to `num_vertices(tm) - 1`}
      \cgalParamDefault{an automatically indexed internal map}
    \cgalParamNEnd
    \cgalParamNBegin{face_index_map}
      \cgalParamDescription{an index map of the faces, from 0 to `num_faces(tm) - 1`}
      \cgalParamDefault{an automatically indexed internal map}
    \cgalParamNEnd
    \cgalParamNBegin{callback}
      \cgalParamDescription{called after each iteration with the progress in [0, 1]; returning
                            `false` cancels the call, and `face_normals` is then left unchanged}
      \cgalParamType{callable as `bool(double)`}
      \cgalParamDefault{none}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \returns `false` if the callback cancelled the call, `true` otherwise.
  \pre `CGAL::is_triangle_mesh(tm)`; otherwise `std::invalid_argument` is thrown.
  \throws std::invalid_argument for a parameter out of range, a non-triangle face, a
          non-finite coordinate, or a guidance vector that is zero or not finite. Nothing is
          written then.
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh,
          typename FaceNormalMap, typename NamedParameters = parameters::Default_named_parameters>
#ifdef DOXYGEN_RUNNING
bool
#else
std::enable_if_t<internal::is_named_parameters<NamedParameters>::value, bool>
#endif
filter_face_normals_local(const TriangleMesh& tm, FaceNormalMap face_normals,
                               const NamedParameters& np = parameters::default_values())
{
  const internal::Execution exec = internal::execution_of<ConcurrencyTag>();
  internal::Settings s = internal::read_settings(np);
  s.scheme = Scheme::local;
  internal::Problem p = internal::read_problem(tm, s, np, true, exec);
  internal::resolve_automatic(p, s, exec);
  std::vector<internal::Vec3> normals;
  internal::Progress progress{&p.callback};
  if(!internal::filter_normals_local(p.field, p.sigma_s, p.sigma_c, s.normal_iterations,
                                     s.recompute_weights, p.guide(), normals, progress, exec))
    return false;
  internal::keep_outside_normals(p.mesh, p.field.normals, normals);
  internal::write_face_normals(tm, CGAL::get_initialized_face_index_map(tm, np), p.mesh, normals,
                               face_normals);
  return true;
}

/*!
  \ingroup PkgMeshDenoisingRef

  Filters the face normals of `tm` with the global, non-iterative scheme (Scheme II) of
  Zheng et al.: the normals minimising \f$ (1-\lambda) E_s + \lambda E_d \f$ (Eq. 7-10), where
  \f$ E_s = \sum_i A_i \|n'_i - \sum_j W_{ij} n'_j\|^2 \f$ with the row-normalised bilateral
  weights \f$ W \f$, \f$ E_d = \sum_i A_i \|n'_i - n_i\|^2 \f$ and \f$ A_i = S_i / \bar S \f$.
  That is one sparse symmetric positive definite system,
  \f$ [(1-\lambda) M^T A M + \lambda A]\, N = \lambda A N^0 \f$ with \f$ M = I - W \f$, solved for
  three right-hand sides; each row of the solution is then normalised. The mesh is not modified.

  The weights are those of `filter_face_normals_local()`, measured on the input normals or, with
  guidance, on the guidance of the input.

  \tparam SparseLinearSolver (through `sparse_linear_solver`) a model of
          `SparseLinearAlgebraWithFactorTraits_d`: `Matrix(n)` with `add_coef(i, j, v)`, `Vector(n)`
          with `operator[]`, `factor(A, D)` and `linear_solver(B, X)`. Every coefficient of the
          symmetric matrix is passed to `add_coef`, both above and below the diagonal, so a
          symmetric matrix type may keep one triangle. `X` holds the input normals on entry to
          `linear_solver`, so an iterative solver can start from them.

  The other template parameters and all named parameters of `filter_face_normals_local()` apply,
  except `number_of_iterations` and `recompute_weights`, which are ignored (in `denoise_mesh()`,
  with `interleave_vertex_updates`, `number_of_iterations` counts the solves). In addition:

  \cgalNamedParamsBegin
    \cgalParamNBegin{lambda}
      \cgalParamDescription{the weight \f$ \lambda \f$ of the data term. Smaller values smooth
                            more; the paper uses 0.0001 to 0.15.}
      \cgalParamType{`double` in (0, 1]}
      \cgalParamDefault{chosen from the noise level of the input, divided by `strength`
                        (`automatic_parameters()`); with guidance, 0.01 (divided by `strength`)}
    \cgalParamNEnd
    \cgalParamNBegin{sparse_linear_solver}
      \cgalParamDescription{the solver of the symmetric positive definite system}
      \cgalParamType{a model of `SparseLinearAlgebraWithFactorTraits_d`}
      \cgalParamDefault{`CGAL::Mesh_denoising::Eigen_conjugate_gradient_traits()`, which needs
                        Eigen (`CGAL_EIGEN3_ENABLED`)}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  The callback, if any, is called once, with 1, after the solve.

  \returns `false` if the callback cancelled the call (`face_normals` is then unchanged).
  \throws std::invalid_argument as `filter_face_normals_local()` does, and for \f$ \lambda \f$
          outside (0, 1]; std::runtime_error if the solver fails. Nothing is written then.
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh,
          typename FaceNormalMap, typename NamedParameters = parameters::Default_named_parameters>
#ifdef DOXYGEN_RUNNING
bool
#else
std::enable_if_t<internal::is_named_parameters<NamedParameters>::value, bool>
#endif
filter_face_normals_global(const TriangleMesh& tm, FaceNormalMap face_normals,
                                const NamedParameters& np = parameters::default_values())
{
  const internal::Execution exec = internal::execution_of<ConcurrencyTag>();
  internal::Settings s = internal::read_settings(np);
  s.scheme = Scheme::global;
  internal::Problem p = internal::read_problem(tm, s, np, true, exec);
  internal::resolve_automatic(p, s, exec);
  auto solver = internal::choose_solver(np);
  std::vector<internal::Vec3> normals;
  internal::filter_normals_global(p.field, p.sigma_s, p.sigma_c, s.lambda, p.guide(), solver,
                                  normals, exec);
  internal::keep_outside_normals(p.mesh, p.field.normals, normals);
  if(!internal::Progress{&p.callback}(1.0))
    return false;
  internal::write_face_normals(tm, CGAL::get_initialized_face_index_map(tm, np), p.mesh, normals,
                               face_normals);
  return true;
}

/*!
  \ingroup PkgMeshDenoisingRef

  Filters the normals of the region `faces` of `tm` only, with the local scheme: the
  neighbourhoods stop at the region's border, and the faces outside keep their normals.
  `face_normals` receives every face's normal (those outside unchanged).

  \tparam FaceRange a range of `face_descriptor` of `tm`
  \throws std::invalid_argument for a face whose index is not one of `tm`'s, and as the
          overload without a range.
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename FaceRange, typename TriangleMesh,
          typename FaceNormalMap, typename NamedParameters = parameters::Default_named_parameters>
#ifdef DOXYGEN_RUNNING
bool
#else
std::enable_if_t<!internal::is_named_parameters<FaceNormalMap>::value, bool>
#endif
filter_face_normals_local(const FaceRange& faces, const TriangleMesh& tm, FaceNormalMap face_normals,
                          const NamedParameters& np = parameters::default_values())
{
  const std::vector<char> mask =
    internal::region_mask(faces, tm, CGAL::get_initialized_face_index_map(tm, np));
  return filter_face_normals_local<ConcurrencyTag>(tm, face_normals, internal::with_region(np, &mask));
}

/*!
  \ingroup PkgMeshDenoisingRef

  Filters the normals of the region `faces` of `tm` only, with the global scheme: the
  neighbourhoods stop at the region's border, and the faces outside keep their normals.
  `face_normals` receives every face's normal.

  \tparam FaceRange a range of `face_descriptor` of `tm`
  \throws std::invalid_argument for a face whose index is not one of `tm`'s, and as the
          overload without a range.
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename FaceRange, typename TriangleMesh,
          typename FaceNormalMap, typename NamedParameters = parameters::Default_named_parameters>
#ifdef DOXYGEN_RUNNING
bool
#else
std::enable_if_t<!internal::is_named_parameters<FaceNormalMap>::value, bool>
#endif
filter_face_normals_global(const FaceRange& faces, const TriangleMesh& tm, FaceNormalMap face_normals,
                           const NamedParameters& np = parameters::default_values())
{
  const std::vector<char> mask =
    internal::region_mask(faces, tm, CGAL::get_initialized_face_index_map(tm, np));
  return filter_face_normals_global<ConcurrencyTag>(tm, face_normals, internal::with_region(np, &mask));
}

} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_FILTER_FACE_NORMALS_H
