// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Named parameters of the Mesh_denoising package.

#ifndef CGAL_MESH_DENOISING_PARAMETERS_H
#define CGAL_MESH_DENOISING_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Mesh_denoising {

/// \ingroup PkgMeshDenoisingRef
/// The face neighbourhood \f$ N(i) \f$ over which the bilateral filter averages normals.
enum class Face_neighborhood {
  edge,   ///< \f$ N_I \f$: the faces that share an edge with \f$ f_i \f$.
  vertex, ///< \f$ N_{II} \f$: the faces that share at least one vertex with \f$ f_i \f$.
  radius  ///< \f$ f_i \f$ and the faces reachable from it across shared vertices through faces
          ///< whose centroids lie within `neighborhood_radius` of \f$ c_i \f$ (Zhang et al. 2015).
};

/// \ingroup PkgMeshDenoisingRef
/// The field that the range Gaussian of the filter is evaluated on. The filter is then a joint
/// (guided) bilateral filter: \f$ W_s(\|g_i - g_j\|) \f$ in place of \f$ W_s(\|n_i - n_j\|) \f$.
/// A field given by the caller (`guidance_normal_map`) is a third choice.
enum class Guidance {
  none, ///< \f$ g = n \f$: the bilateral filter of Zheng et al. (2011).
  patch, ///< the patch guidance of Zhang et al., "Guided Mesh Normal Filtering" (2015): each face
         ///< takes the mean normal of the most consistent patch around it, measured again from
         ///< the current normals at every iteration.
  automatic ///< the default: `patch` in the local scheme where the noise level of the input
            ///< (`estimate_noise_level()`) is at least 0.28 mean edge lengths or the input is
            ///< piecewise planar (`automatic_parameters()`), `none` otherwise (and in the
            ///< global scheme). `denoise_mesh()` and `automatic_parameters()`
            ///< choose; the functions that only filter normals take it as `none`.
};

/// \ingroup PkgMeshDenoisingRef
/// The normal filtering scheme of Zheng et al. (2011).
enum class Scheme {
  local, ///< Scheme I: \f$ K \f$ explicit iterations of the bilateral filter (Eq. 6).
  global ///< Scheme II: one sparse least-squares solve (Eq. 7-10).
};

/// \ingroup PkgMeshDenoisingRef
/// How the vertices of the edges in `edge_is_constrained_map` move. Either way, the constrained
/// edges are barriers of every face neighbourhood, and the tangential step of the fold-over
/// repair moves such a vertex along its crease only.
enum class Crease_motion {
  fit,  ///< the default: the vertices of constrained edges move as the others do, to fit the
        ///< filtered normals of their faces, which the barriers keep apart on the two sides of a
        ///< crease. For creases whose vertices carry the noise of the rest: a scan, creases
        ///< detected on it or carried over from a CAD model.
  along ///< a vertex on exactly two constrained edges moves only along the tangent of its crease
        ///< line; a vertex where a crease ends, or where three or more meet, does not move. The
        ///< positions of the creases are kept: for creases that are exact, as on a model made
        ///< from CAD data with noise elsewhere. On noisy creases it keeps their noise.
};

namespace internal_np {
// Tags of the parameters this package adds to CGAL's list. One enum per tag, as CGAL does.
#define CGAL_MESH_DENOISING_PARAMETER_LIST(X)                                  \
  X(sigma_s_t, sigma_s, sigma_s)                                               \
  X(sigma_c_t, sigma_c, sigma_c)                                               \
  X(adaptive_sigma_c_t, adaptive_sigma_c, adaptive_sigma_c)                    \
  X(lambda_t, lambda, lambda)                                                  \
  X(face_neighborhood_t, face_neighborhood, face_neighborhood)                 \
  X(number_of_vertex_iterations_t, number_of_vertex_iterations,                \
    number_of_vertex_iterations)                                               \
  X(recompute_weights_t, recompute_weights, recompute_weights)                 \
  X(face_area_t, face_area, face_area_map)                                     \
  X(scheme_t, scheme, scheme)                                                  \
  X(prevent_face_inversions_t, prevent_face_inversions, prevent_face_inversions) \
  X(guidance_t, guidance, guidance)                                            \
  X(guidance_normal_t, guidance_normal, guidance_normal_map)                   \
  X(neighborhood_radius_t, neighborhood_radius, neighborhood_radius)           \
  X(interleave_vertex_updates_t, interleave_vertex_updates,                    \
    interleave_vertex_updates)                                                 \
  X(repair_fold_overs_t, repair_fold_overs, repair_fold_overs)                 \
  X(strength_t, strength, strength)                                            \
  X(maximum_displacement_t, maximum_displacement, maximum_displacement)       \
  X(crease_motion_t, crease_motion, crease_motion)                             \
  X(folded_face_t, folded_face, folded_face_map)                              \
  X(chosen_parameters_t, chosen_parameters, chosen_parameters)

#define CGAL_MESH_DENOISING_DECLARE_TAG(X, Y, Z) enum X { Y };
CGAL_MESH_DENOISING_PARAMETER_LIST(CGAL_MESH_DENOISING_DECLARE_TAG)
#undef CGAL_MESH_DENOISING_DECLARE_TAG
} // namespace internal_np

/// \ingroup PkgMeshDenoisingRef
/// A named parameter pack that knows both CGAL's parameters and this package's, so that they can
/// be chained in any order, e.g. `sigma_s(0.3).number_of_iterations(5).face_neighborhood(...)`.
/// It derives from `CGAL::Named_function_parameters` and can be passed wherever CGAL expects one.
/// Users do not name this type: they start a chain with a function of
/// `CGAL::Mesh_denoising::parameters`.
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  /// \cond SKIP_IN_MANUAL
  using Cgal_parameters = CGAL::Named_function_parameters<T, Tag, Base>;
  using self = Named_parameters<T, Tag, Base>;

  Named_parameters() = default;
  explicit Named_parameters(const T& v) : Cgal_parameters(v) {}
  Named_parameters(const T& v, const Base& b) : Cgal_parameters(v, b) {}

  // CGAL's own parameters, regenerated so that they return this type and the chain goes on.
#define CGAL_add_named_parameter(X, Y, Z)                                      \
  template <typename K>                                                        \
  Named_parameters<K, CGAL::internal_np::X, self> Z(const K& k) const          \
  {                                                                            \
    return Named_parameters<K, CGAL::internal_np::X, self>(k, *this);          \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

#define CGAL_MESH_DENOISING_MEMBER(X, Y, Z)                                    \
  template <typename K>                                                        \
  Named_parameters<K, internal_np::X, self> Z(const K& k) const                \
  {                                                                            \
    return Named_parameters<K, internal_np::X, self>(k, *this);                \
  }
  CGAL_MESH_DENOISING_PARAMETER_LIST(CGAL_MESH_DENOISING_MEMBER)
#undef CGAL_MESH_DENOISING_MEMBER
  /// \endcond
};

/// Free functions that start a parameter chain: `CGAL::Mesh_denoising::parameters::sigma_s(0.3)`.
/// Every CGAL parameter is available here as well.
namespace parameters {

/// The type of the empty pack, `default_values()`.
using Default_named_parameters = Named_parameters<bool, CGAL::internal_np::all_default_t>;

/// The empty pack.
inline Default_named_parameters default_values() { return Default_named_parameters(); }

/// \cond SKIP_IN_MANUAL
#define CGAL_add_named_parameter(X, Y, Z)                                      \
  template <typename K>                                                        \
  Named_parameters<K, CGAL::internal_np::X> Z(const K& k)                      \
  {                                                                            \
    return Named_parameters<K, CGAL::internal_np::X>(k);                       \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

#define CGAL_MESH_DENOISING_FREE_FUNCTION(X, Y, Z)                             \
  template <typename K>                                                        \
  Named_parameters<K, internal_np::X> Z(const K& k)                            \
  {                                                                            \
    return Named_parameters<K, internal_np::X>(k);                             \
  }
CGAL_MESH_DENOISING_PARAMETER_LIST(CGAL_MESH_DENOISING_FREE_FUNCTION)
#undef CGAL_MESH_DENOISING_FREE_FUNCTION
/// \endcond

} // namespace parameters
} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_PARAMETERS_H
