// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Vertex updating of Sun, Rosin, Martin and Langbein, "Fast and Effective Feature-Preserving Mesh
// Denoising", IEEE TVCG 13(5), 2007: moves the vertices so that the faces fit given normals.

#ifndef CGAL_MESH_DENOISING_UPDATE_VERTEX_POSITIONS_H
#define CGAL_MESH_DENOISING_UPDATE_VERTEX_POSITIONS_H

#include <CGAL/Mesh_denoising/parameters.h>
#include <CGAL/Mesh_denoising/internal/setup.h>

namespace CGAL {
namespace Mesh_denoising {

/*!
  \ingroup PkgMeshDenoisingRef

  Moves the vertices of `tm` so that its faces fit the normal field `face_normals`, with
  `number_of_vertex_iterations` Jacobi iterations of the update of Sun et al. (2007):
  \f$ x_v \leftarrow x_v + \frac{1}{|F(v)|} \sum_{j \in F(v)} n_j \big(n_j \cdot (c_j - x_v)\big) \f$,
  where \f$ F(v) \f$ are the faces around \f$ v \f$ and \f$ c_j \f$ their current centroids.
  Vertices on an open boundary do not move, nor do the vertices that `vertex_is_constrained_map`
  marks, nor isolated vertices. The connectivity does not change.

  That update is indifferent to a face folded upside down, so by default every second iteration
  also takes a tangential step that unfolds such faces (`repair_fold_overs`): each vertex moves
  towards the mean of the centroids of its faces, but only in the directions that the target
  normals of its faces leave free, \f$ P_v = (I - M_v)^{128} \f$ with
  \f$ M_v = \frac{1}{|F(v)|} \sum_{j \in F(v)} n_j n_j^T \f$: in the tangent plane on a smooth
  part, along the feature line on a crease, not at all at a corner. So the step does not move the
  surface where the normals define it, and features stay where they are. The step is cut short
  where it would fold a face that agrees with its target normal (keeping at least half of that
  face's area along the normal, the face's other corners held): on scanner meshes, whose
  triangulations bridge gaps with long slivers, the plain step would fold small faces next to
  them. For the same reason the vertices of a face that bridges a gap (an edge longer than 3
  times the root mean square edge of the mesh, and 8 times the face's height over it) take the
  step only where a face around them is folded against its target normal, and then towards the
  centroids of their other faces. Only the vertices of a face folded against its target normal
  take the tangential step, and only while it is folded; every other vertex takes the update of
  Sun et al. alone. Elsewhere the step
  would remesh the surface, sliding the vertices off the surface the target normals define, so
  a mesh with nothing folded comes out as it would without the repair. After the iterations, up
  to 3 sweeps give each face still folded the area-weighted mean of the target normals across
  its edges and run 4 more iterations that move only the vertices around such faces, each at
  most 1.5 times the noise level of `tm` as the call finds it (`estimate_noise_level()`, in mean
  edge lengths) from where the iterations left it, unless it is
  a vertex of a face folded against two of the faces across its edges (a thin fin can read as
  folded against its one large neighbour, and stays). `denoise_mesh()` does the same, with the
  steps' sums over all its rounds.

  \tparam TriangleMesh a model of `FaceListGraph`
  \tparam FaceNormalMap a model of `ReadablePropertyMap` from `face_descriptor` to a vector type
          with `x()`, `y()` and `z()`; the normals should be of unit length
  \param tm the triangle mesh, whose vertex positions are updated
  \tparam ConcurrencyTag as for `filter_face_normals_local()`
  \param face_normals the target normal of every face, e.g. from `filter_face_normals_local()`
  \param np optional named parameters, in any order:

  \cgalNamedParamsBegin
    \cgalParamNBegin{number_of_vertex_iterations}
      \cgalParamDescription{the number \f$ T \f$ of vertex iterations}
      \cgalParamType{an integer from 0 to 100000}
      \cgalParamDefault{10}
    \cgalParamNEnd
    \cgalParamNBegin{prevent_face_inversions}
      \cgalParamDescription{if `true`, no iteration inverts a face: where a step would turn a
                            face's normal by more than 90 degrees, the steps of its vertices are
                            halved (up to 8 times), then cancelled}
      \cgalParamType{`bool`}
      \cgalParamDefault{`false`}
    \cgalParamNEnd
    \cgalParamNBegin{repair_fold_overs}
      \cgalParamDescription{if `true`, the tangential step above unfolds folded faces; if
                            `false`, the update is that of Sun et al. alone, as in earlier
                            versions, to the bit}
      \cgalParamType{`bool`}
      \cgalParamDefault{`true`}
    \cgalParamNEnd
    \cgalParamNBegin{maximum_displacement}
      \cgalParamDescription{no vertex ends farther than this from its input position: each
                            iteration's step is projected back onto the ball of this radius around
                            it (the bound holds up to rounding). For metrology, where the result
                            must stay within a tolerance of the measured points}
      \cgalParamType{`double`, in mesh units, positive and finite}
      \cgalParamDefault{no bound}
    \cgalParamNEnd
    \cgalParamNBegin{edge_is_constrained_map}
      \cgalParamDescription{the caller's creases. How their vertices move is `crease_motion`'s
                            choice; either way the tangential step of the fold-over repair moves
                            them along their crease line only, and not at all where a crease
                            ends or three or more meet}
      \cgalParamType{a model of `ReadablePropertyMap` from `edge_descriptor` to `bool`}
      \cgalParamDefault{no constrained edge}
    \cgalParamNEnd
    \cgalParamNBegin{crease_motion}
      \cgalParamDescription{`Crease_motion::fit`: the vertices of constrained edges take the
                            normal term like the others. `Crease_motion::along`: a vertex on
                            exactly two constrained edges moves only along the tangent of its
                            crease line, and a vertex where a crease ends or three or more meet
                            does not move (for creases whose positions are exact)}
      \cgalParamType{`CGAL::Mesh_denoising::Crease_motion`}
      \cgalParamDefault{`Crease_motion::fit`}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_is_constrained_map}
      \cgalParamDescription{vertices that must not move, in addition to the boundary vertices}
      \cgalParamType{a model of `ReadablePropertyMap` from `vertex_descriptor` to `bool`}
      \cgalParamDefault{no vertex is constrained}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{the positions of the vertices, read and written}
      \cgalParamType{a model of `ReadWritePropertyMap` from `vertex_descriptor` to a point type
                     constructible from three `double`s}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_index_map, face_index_map}
      \cgalParamDescription{index maps, as in `filter_face_normals_local()`}
    \cgalParamNEnd
    \cgalParamNBegin{callback}
      \cgalParamDescription{called after each iteration with the progress in [0, 1]; returning
                            `false` cancels the call, and `tm` is then left unchanged}
      \cgalParamType{callable as `bool(double)`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \returns `false` if the callback cancelled the call, `true` otherwise.
  \pre `CGAL::is_triangle_mesh(tm)`; otherwise `std::invalid_argument` is thrown.
  \throws std::invalid_argument for a parameter out of range, a non-triangle face, or a
          non-finite coordinate or normal. `tm` is unchanged then.
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh,
          typename FaceNormalMap, typename NamedParameters = parameters::Default_named_parameters>
bool update_vertex_positions(TriangleMesh& tm, FaceNormalMap face_normals,
                             const NamedParameters& np = parameters::default_values())
{
  const internal::Execution exec = internal::execution_of<ConcurrencyTag>();
  const internal::Settings s = internal::read_settings(np);
  internal::Problem p = internal::read_problem(tm, s, np, false, exec);
  std::vector<internal::Vec3> normals;
  internal::read_face_normals(tm, face_normals, np, p.mesh, normals);
  std::vector<internal::Vec3> x = p.mesh.points;
  if(!internal::update_vertices(p.mesh, normals, s.vertex_update(&p.mesh.points), x,
                                internal::Progress{&p.callback}, exec))
    return false;
  internal::write_points(tm, p.mesh, x, np);
  return true;
}

} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_UPDATE_VERTEX_POSITIONS_H
