// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Error measures of a denoised mesh against its ground truth (Zheng et al. 2011, Section 5).

#ifndef CGAL_MESH_DENOISING_METRICS_H
#define CGAL_MESH_DENOISING_METRICS_H

#include <CGAL/Mesh_denoising/folded_faces.h>
#include <CGAL/Mesh_denoising/parameters.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Polygon_mesh_processing/distance.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Mesh_denoising {

/*!
  \ingroup PkgMeshDenoisingRef
  A ground-truth surface prepared for repeated vertex-error queries (an AABB tree of its faces).

  \tparam Kernel a CGAL kernel, e.g. `Exact_predicates_inexact_constructions_kernel`
  \tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
*/
template <typename Kernel, typename TriangleMesh>
class Ground_truth
{
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<TriangleMesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

public:
  /// Keeps a reference to `truth`, which must outlive this object.
  /// \throws std::invalid_argument if `truth` has no face.
  explicit Ground_truth(const TriangleMesh& truth)
  {
    if(num_faces(truth) == 0)
      throw std::invalid_argument("Mesh_denoising: a ground truth needs faces");
    m_tree.insert(faces(truth).first, faces(truth).second, truth);
    m_tree.accelerate_distance_queries();
  }

  /// The vertex error \f$ E_v \f$ of Sun et al. 2007 (Eq. 29):
  /// \f$ E_v = \sqrt{\frac{1}{3 \sum_k S_k} \sum_v \big(\sum_{j \in F(v)} S_j\big)\, d(x_v, T)^2} \f$,
  /// where the areas \f$ S \f$ are those of `denoised` and \f$ d(x_v, T) \f$ is the distance
  /// from a vertex of `denoised` to the nearest point of the ground-truth surface (on any
  /// triangle, not the nearest vertex). In the units of the meshes. Isolated vertices and a mesh
  /// of zero area contribute nothing.
  double vertex_error(const TriangleMesh& denoised) const
  {
    const auto vpm = get(CGAL::vertex_point, denoised);
    auto area = [&](typename boost::graph_traits<TriangleMesh>::face_descriptor f) {
      const auto h = halfedge(f, denoised);
      return std::sqrt(CGAL::to_double(CGAL::squared_area(
        get(vpm, source(h, denoised)), get(vpm, target(h, denoised)),
        get(vpm, target(next(h, denoised), denoised)))));
    };
    double total_area = 0, sum = 0;
    for(auto f : faces(denoised))
      total_area += area(f);
    for(auto v : vertices(denoised))
    {
      if(halfedge(v, denoised) == boost::graph_traits<TriangleMesh>::null_halfedge())
        continue;
      double ring_area = 0;
      for(auto f : faces_around_target(halfedge(v, denoised), denoised))
        if(f != boost::graph_traits<TriangleMesh>::null_face())
          ring_area += area(f);
      if(ring_area > 0)
        sum += ring_area * CGAL::to_double(m_tree.squared_distance(get(vpm, v)));
    }
    return total_area > 0 ? std::sqrt(sum / (3.0 * total_area)) : 0.0;
  }

private:
  Tree m_tree;
};

/*!
  \ingroup PkgMeshDenoisingRef
  The vertex error \f$ E_v \f$ of `denoised` against the surface `truth`; see
  `Ground_truth::vertex_error()`. Divide by the mean edge length of `truth` to compare models.
  The meshes need not share their connectivity.
  \throws std::invalid_argument if `truth` has no face.
*/
template <typename Kernel, typename TriangleMesh>
double vertex_error(const TriangleMesh& denoised, const TriangleMesh& truth)
{
  return Ground_truth<Kernel, TriangleMesh>(truth).vertex_error(denoised);
}

/// \ingroup PkgMeshDenoisingRef
/// Normal errors of a mesh against a ground truth with the same faces in the same order.
struct Normal_error
{
  double msae = 0;          ///< mean over faces of the squared angle, in radians squared
  double mean_angle = 0;    ///< mean angle, in degrees
  std::size_t flipped = 0;  ///< faces whose normal points away from the ground truth's
};

/*!
  \ingroup PkgMeshDenoisingRef
  Compares the face normals of `mesh` with those of `truth`, face by face in the order of
  `faces()`. A degenerate face, in either mesh, counts as an angle of 90 degrees.
  \throws std::invalid_argument if the meshes have different numbers of faces.
*/
template <typename Kernel, typename TriangleMesh>
Normal_error normal_error(const TriangleMesh& mesh, const TriangleMesh& truth)
{
  if(num_faces(mesh) != num_faces(truth))
    throw std::invalid_argument("Mesh_denoising: normal_error needs meshes with the same faces");
  auto normal = [](const TriangleMesh& tm, typename boost::graph_traits<TriangleMesh>::face_descriptor f) {
    const auto vpm = get(CGAL::vertex_point, tm);
    const auto h = halfedge(f, tm);
    const auto n = CGAL::normal(get(vpm, source(h, tm)), get(vpm, target(h, tm)),
                                get(vpm, target(next(h, tm), tm)));
    const double l = std::sqrt(CGAL::to_double(n.squared_length()));
    return std::vector<double>{CGAL::to_double(n.x()) / l, CGAL::to_double(n.y()) / l,
                               CGAL::to_double(n.z()) / l};
  };
  Normal_error e;
  auto fa = faces(mesh).first;
  auto fb = faces(truth).first;
  const std::size_t n = num_faces(mesh);
  for(std::size_t i = 0; i < n; ++i, ++fa, ++fb)
  {
    const std::vector<double> a = normal(mesh, *fa), b = normal(truth, *fb);
    double c = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    if(!std::isfinite(c))
      c = 0;
    c = std::max(-1.0, std::min(1.0, c));
    const double angle = std::acos(c);
    e.msae += angle * angle;
    e.mean_angle += angle;
    if(c < 0)
      ++e.flipped;
  }
  if(n > 0)
  {
    e.msae /= double(n);
    e.mean_angle *= 180.0 / (3.14159265358979323846 * double(n));
  }
  return e;
}

/*!
  \ingroup PkgMeshDenoisingRef
  An approximation of the symmetric Hausdorff distance between the surfaces `a` and `b`: the
  largest distance from a sample point of one surface to the other surface, both ways, through
  `CGAL::Polygon_mesh_processing::approximate_symmetric_Hausdorff_distance()`. Each surface is
  sampled at its vertices and at `points_per_face * num_faces()` random points (seeded, so the
  result repeats) spread uniformly over its area.
  \pre both meshes are non-empty triangle meshes.
*/
template <typename TriangleMesh>
double Hausdorff_distance(const TriangleMesh& a, const TriangleMesh& b, unsigned points_per_face = 10)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  auto sampling = [&](const TriangleMesh& tm) {
    return CGAL::parameters::use_random_uniform_sampling(true)
      .number_of_points_on_faces(std::size_t(points_per_face) * num_faces(tm))
      .do_sample_edges(false)
      .random_seed(1);
  };
  return (std::max)(PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(a, b, sampling(a)),
                    PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(b, a, sampling(b)));
}

} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_METRICS_H
