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

#include <CGAL/barycenter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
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

namespace internal {

// The points at which Hausdorff_distance samples the surface tm: its vertices, then `count`
// points spread uniformly over its area, each in a face chosen with probability proportional to
// its area and at uniform barycentric coordinates there, from a Mersenne twister of the given
// seed, so that the same mesh gives the same points on every call and every platform. (CGAL's
// own random sampling, through approximate_Hausdorff_distance's random_seed, seeds the choice of
// the faces but places the points in them from CGAL's default random generator, which is seeded
// from the clock: the benchmark's Hausdorff column changed by up to 3% between two runs of the
// same binary.)
template <typename TriangleMesh>
std::vector<typename boost::property_traits<
  typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type>
hausdorff_samples(const TriangleMesh& tm, std::size_t count, std::uint64_t seed)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type;
  const auto vpm = get(CGAL::vertex_point, tm);
  std::vector<Point> points;
  points.reserve(num_vertices(tm) + count);
  for(auto v : vertices(tm))
    points.push_back(get(vpm, v));
  std::vector<std::array<Point, 3>> triangles;
  std::vector<double> cumulative; // the faces' areas summed in face order
  double total = 0;
  for(auto f : faces(tm))
  {
    const auto h = halfedge(f, tm);
    const std::array<Point, 3> t{get(vpm, source(h, tm)), get(vpm, target(h, tm)),
                                 get(vpm, target(next(h, tm), tm))};
    const double a = std::sqrt(CGAL::to_double(CGAL::squared_area(t[0], t[1], t[2])));
    if(!(a > 0))
      continue;
    total += a;
    triangles.push_back(t);
    cumulative.push_back(total);
  }
  if(triangles.empty())
    return points;
  std::mt19937_64 random(seed);
  auto uniform = [&random] { return double(random() >> 11) * 0x1.0p-53; }; // in [0, 1)
  for(std::size_t i = 0; i < count; ++i)
  {
    const std::size_t k = std::min<std::size_t>(
      std::size_t(std::upper_bound(cumulative.begin(), cumulative.end(), uniform() * total) -
                  cumulative.begin()),
      triangles.size() - 1);
    // uniform over the triangle: a + s (1 - r) (b - a) + s r (c - a), s the root of a uniform
    const double s = std::sqrt(uniform()), r = uniform();
    const std::array<Point, 3>& t = triangles[k];
    points.push_back(CGAL::barycenter(t[0], 1 - s, t[1], s * (1 - r), t[2], s * r));
  }
  return points;
}

} // namespace internal

/*!
  \ingroup PkgMeshDenoisingRef
  An approximation of the symmetric Hausdorff distance between the surfaces `a` and `b`: the
  largest distance from a sample point of one surface to the other surface, both ways
  (`CGAL::Polygon_mesh_processing::max_distance_to_triangle_mesh()`). Each surface is sampled at
  its vertices and at `points_per_face * num_faces()` points spread uniformly over its area, from
  a random generator of a fixed seed, so that the same meshes give the same distance on every
  call.
  \pre both meshes are non-empty triangle meshes.
*/
template <typename TriangleMesh>
double Hausdorff_distance(const TriangleMesh& a, const TriangleMesh& b, unsigned points_per_face = 10)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  auto one_way = [&](const TriangleMesh& from, const TriangleMesh& to) {
    const auto points =
      internal::hausdorff_samples(from, std::size_t(points_per_face) * num_faces(from), 1);
    return PMP::max_distance_to_triangle_mesh<CGAL::Sequential_tag>(points, to);
  };
  return (std::max)(one_way(a, b), one_way(b, a));
}

} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_METRICS_H
