// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// A count of folded faces, a measure of a mesh that needs no ground truth.

#ifndef CGAL_MESH_DENOISING_FOLDED_FACES_H
#define CGAL_MESH_DENOISING_FOLDED_FACES_H

#include <CGAL/Mesh_denoising/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cstddef>
#include <stdexcept>

namespace CGAL {
namespace Mesh_denoising {

/*!
  \ingroup PkgMeshDenoisingRef
  The number of folded faces of `tm`, a measure that needs no ground truth: a face is folded
  when its normal points away from the area-weighted mean normal of the faces that share an
  edge with it (the sum of their area vectors \f$ \frac{1}{2} (q - p) \times (r - p) \f$ has a
  negative dot product with its own). A face of zero area, and a face whose neighbours' area
  vectors cancel or that has none, is not counted.

  \tparam TriangleMesh a model of `FaceListGraph`
  \param tm the triangle mesh
  \param np optional named parameters, among those below:

  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{the positions of the vertices, as in `denoise_mesh()`}
      \cgalParamType{a model of `ReadablePropertyMap` from `vertex_descriptor` to a point type}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
    \cgalParamNBegin{folded_face_map}
      \cgalParamDescription{if given, receives for every face whether it is folded, to show
                            or to select them}
      \cgalParamType{a model of `WritablePropertyMap` from `face_descriptor` to `bool`}
      \cgalParamDefault{none}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \pre `CGAL::is_triangle_mesh(tm)`; otherwise `std::invalid_argument` is thrown.
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
std::size_t count_folded_faces(const TriangleMesh& tm,
                               const NamedParameters& np = parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  if(!CGAL::is_triangle_mesh(tm))
    throw std::invalid_argument("Mesh_denoising: count_folded_faces needs a triangle mesh");
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  // twice the area vector of a face
  auto area_vector = [&](face_descriptor f) {
    const auto h = halfedge(f, tm);
    const auto& p = get(vpm, source(h, tm));
    const auto& q = get(vpm, target(h, tm));
    const auto& r = get(vpm, target(next(h, tm), tm));
    const double ux = CGAL::to_double(q.x()) - CGAL::to_double(p.x());
    const double uy = CGAL::to_double(q.y()) - CGAL::to_double(p.y());
    const double uz = CGAL::to_double(q.z()) - CGAL::to_double(p.z());
    const double vx = CGAL::to_double(r.x()) - CGAL::to_double(p.x());
    const double vy = CGAL::to_double(r.y()) - CGAL::to_double(p.y());
    const double vz = CGAL::to_double(r.z()) - CGAL::to_double(p.z());
    return std::array<double, 3>{uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
  };
  std::size_t folded = 0;
  for(face_descriptor f : faces(tm))
  {
    const std::array<double, 3> a = area_vector(f);
    std::array<double, 3> s{0, 0, 0};
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
    {
      const auto o = opposite(h, tm);
      if(is_border(o, tm))
        continue;
      const std::array<double, 3> b = area_vector(face(o, tm));
      for(int k = 0; k < 3; ++k)
        s[k] += b[k];
    }
    const bool is_folded = a[0] * s[0] + a[1] * s[1] + a[2] * s[2] < 0;
    folded += is_folded ? 1 : 0;
    if constexpr(!is_default_parameter<NamedParameters, internal_np::folded_face_t>::value)
      put(get_parameter(np, internal_np::folded_face), f, is_folded);
  }
  return folded;
}

} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_FOLDED_FACES_H
