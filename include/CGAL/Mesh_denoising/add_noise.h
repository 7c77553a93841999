// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Seeded synthetic noise, reproducible on every platform, for tests and benchmarks.

#ifndef CGAL_MESH_DENOISING_ADD_NOISE_H
#define CGAL_MESH_DENOISING_ADD_NOISE_H

#include <CGAL/Mesh_denoising/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>

namespace CGAL {
namespace Mesh_denoising {
namespace internal {

// std::mt19937_64's output sequence is fixed by the standard; the distributions of <random> are
// not, so the conversions to uniform and normal variates are done here.
class Portable_normal
{
public:
  explicit Portable_normal(std::uint64_t seed) : m_engine(seed) {}

  double uniform() // in (0, 1)
  {
    return (double(m_engine() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  }

  double operator()() // standard normal, Box-Muller
  {
    if(m_has_spare)
    {
      m_has_spare = false;
      return m_spare;
    }
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    const double t = 6.283185307179586476925286766559 * uniform();
    m_spare = r * std::sin(t);
    m_has_spare = true;
    return r * std::cos(t);
  }

private:
  std::mt19937_64 m_engine;
  double m_spare = 0;
  bool m_has_spare = false;
};

} // namespace internal

/*!
  \ingroup PkgMeshDenoisingRef
  Returns the mean length of the edges of `tm` (0 for a mesh without edges).
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
double mean_edge_length(const TriangleMesh& tm,
                        const NamedParameters& np = parameters::default_values())
{
  const auto vpm = CGAL::parameters::choose_parameter(
    CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
    get_const_property_map(CGAL::vertex_point, tm));
  double sum = 0;
  std::size_t n = 0;
  for(auto e : edges(tm))
  {
    const auto& p = get(vpm, source(e, tm));
    const auto& q = get(vpm, target(e, tm));
    const double dx = CGAL::to_double(p.x()) - CGAL::to_double(q.x());
    const double dy = CGAL::to_double(p.y()) - CGAL::to_double(q.y());
    const double dz = CGAL::to_double(p.z()) - CGAL::to_double(q.z());
    sum += std::sqrt(dx * dx + dy * dy + dz * dz);
    ++n;
  }
  return n == 0 ? 0.0 : sum / double(n);
}

/*!
  \ingroup PkgMeshDenoisingRef
  Moves every vertex of `tm` by a zero-mean Gaussian displacement in a uniformly random direction,
  with root-mean-square length `level * mean_edge_length(tm)`. The same `seed` gives the same
  mesh on every platform (the engine is `std::mt19937_64`, the conversions are the package's own).
  Vertices are visited in the order of `vertices(tm)`.

  \param tm the mesh, perturbed in place
  \param level the noise level, as a fraction of the mean edge length; must be finite and >= 0
  \param seed the seed of the random engine
  \param np `vertex_point_map` (default `boost::get(CGAL::vertex_point, tm)`)
  \throws std::invalid_argument if `level` is negative or not finite
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
void add_gaussian_noise(TriangleMesh& tm, double level, std::uint64_t seed,
                        const NamedParameters& np = parameters::default_values())
{
  if(!(level >= 0) || !std::isfinite(level))
    throw std::invalid_argument("Mesh_denoising: the noise level must be finite and >= 0");
  const auto vpm = CGAL::parameters::choose_parameter(
    CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
    get_property_map(CGAL::vertex_point, tm));
  using Point = typename boost::property_traits<std::remove_const_t<decltype(vpm)>>::value_type;
  const double sigma = level * mean_edge_length(tm, np);
  internal::Portable_normal normal(seed);
  for(auto v : vertices(tm))
  {
    // direction: a normalised standard normal vector is uniform on the sphere
    double d[3] = {normal(), normal(), normal()};
    const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double s = l > 0 ? sigma * normal() / l : 0.0;
    const auto& p = get(vpm, v);
    put(vpm, v, Point(CGAL::to_double(p.x()) + s * d[0], CGAL::to_double(p.y()) + s * d[1],
                      CGAL::to_double(p.z()) + s * d[2]));
  }
}

} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_ADD_NOISE_H
