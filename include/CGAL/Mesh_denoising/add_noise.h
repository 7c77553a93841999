// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Seeded synthetic noise, reproducible on every platform, for tests and benchmarks.

#ifndef CGAL_MESH_DENOISING_ADD_NOISE_H
#define CGAL_MESH_DENOISING_ADD_NOISE_H

#include <CGAL/Mesh_denoising/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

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

/// \ingroup PkgMeshDenoisingRef
/// The kinds of synthetic noise of `add_noise()`.
enum class Noise {
  gaussian,        ///< every vertex moves by a Gaussian length in a uniformly random direction
  gaussian_normal, ///< every vertex moves by a Gaussian length along its vertex normal
  impulsive        ///< a fraction of the vertices moves by a Gaussian length along the normal
};

/*!
  \ingroup PkgMeshDenoisingRef
  Perturbs the vertices of `tm` with seeded synthetic noise (Zheng et al. 2011, Section 5).
  The displacement lengths are zero-mean Gaussian with standard deviation
  `level * mean_edge_length(tm)`, so that `level` is the root-mean-square displacement as a
  fraction of the mean edge length (for `Noise::impulsive`, over the moved vertices).
  - `Noise::gaussian`: every vertex, in a uniformly random direction;
  - `Noise::gaussian_normal`: every vertex, along its area-weighted vertex normal;
  - `Noise::impulsive`: each vertex with probability `fraction`, along its vertex normal.

  The vertex normals are those of the input mesh. The same `seed` gives the same mesh on every
  platform: the engine is `std::mt19937_64`, whose sequence the C++ standard fixes, and the
  conversions to uniform and normal variates are the package's own (the distributions of
  `<random>` differ between standard libraries). Vertices are visited in the order of
  `vertices(tm)`.

  \param tm the triangle mesh, perturbed in place
  \param noise the kind of noise
  \param level the noise level as a fraction of the mean edge length, finite and >= 0
  \param seed the seed of the random engine
  \param fraction for `Noise::impulsive`, the probability that a vertex moves, in [0, 1]
  \param np `vertex_point_map` (default `boost::get(CGAL::vertex_point, tm)`)
  \throws std::invalid_argument if `level` or `fraction` is out of range
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
void add_noise(TriangleMesh& tm, Noise noise, double level, std::uint64_t seed,
               double fraction = 0.1, const NamedParameters& np = parameters::default_values())
{
  if(!(level >= 0) || !std::isfinite(level))
    throw std::invalid_argument("Mesh_denoising: the noise level must be finite and >= 0");
  if(!(fraction >= 0 && fraction <= 1))
    throw std::invalid_argument("Mesh_denoising: the impulsive fraction must be in [0, 1]");
  const auto vpm = CGAL::parameters::choose_parameter(
    CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
    get_property_map(CGAL::vertex_point, tm));
  using Point = typename boost::property_traits<std::remove_const_t<decltype(vpm)>>::value_type;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  const double sigma = level * mean_edge_length(tm, np);
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);

  // area-weighted vertex normals of the input, before any vertex moves
  std::vector<std::array<double, 3>> normal;
  if(noise != Noise::gaussian)
  {
    normal.assign(num_vertices(tm), {0, 0, 0});
    std::vector<std::array<double, 3>> p;
    std::vector<vertex_descriptor> around;
    for(auto f : faces(tm))
    {
      p.clear();
      around.clear();
      for(auto w : vertices_around_face(halfedge(f, tm), tm))
      {
        const auto& q = get(vpm, w);
        p.push_back({CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())});
        around.push_back(w);
      }
      double n[3] = {0, 0, 0}; // twice the vector area, summed over a fan of the polygon
      for(std::size_t k = 1; k + 1 < p.size(); ++k)
      {
        const double a[3] = {p[k][0] - p[0][0], p[k][1] - p[0][1], p[k][2] - p[0][2]};
        const double b[3] = {p[k + 1][0] - p[0][0], p[k + 1][1] - p[0][1], p[k + 1][2] - p[0][2]};
        n[0] += a[1] * b[2] - a[2] * b[1];
        n[1] += a[2] * b[0] - a[0] * b[2];
        n[2] += a[0] * b[1] - a[1] * b[0];
      }
      for(vertex_descriptor w : around)
        for(int c = 0; c < 3; ++c)
          normal[get(vim, w)][c] += n[c];
    }
    for(auto& n : normal)
    {
      const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for(double& c : n)
        c = l > 0 ? c / l : 0.0;
    }
  }

  internal::Portable_normal gauss(seed);
  for(auto v : vertices(tm))
  {
    double d[3] = {0, 0, 0};
    if(noise == Noise::gaussian)
    {
      // a normalised standard normal vector is uniform on the sphere; then a Gaussian length
      const double g[3] = {gauss(), gauss(), gauss()};
      const double l = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      const double s = l > 0 ? sigma * gauss() / l : 0.0;
      for(int c = 0; c < 3; ++c)
        d[c] = s * g[c];
    }
    else
    {
      // both draws are made for every vertex, so that vertex k's noise depends on k alone
      const double s = sigma * gauss();
      const bool moves = gauss.uniform() < fraction || noise == Noise::gaussian_normal;
      const auto& n = normal[get(vim, v)];
      for(int c = 0; c < 3; ++c)
        d[c] = moves ? s * n[c] : 0.0;
    }
    const auto& p = get(vpm, v);
    put(vpm, v, Point(CGAL::to_double(p.x()) + d[0], CGAL::to_double(p.y()) + d[1],
                      CGAL::to_double(p.z()) + d[2]));
  }
}

/*!
  \ingroup PkgMeshDenoisingRef
  Shorthand for `add_noise(tm, Noise::gaussian, level, seed)`: Gaussian noise in random
  directions with RMS length `level * mean_edge_length(tm)`.
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
void add_gaussian_noise(TriangleMesh& tm, double level, std::uint64_t seed,
                        const NamedParameters& np = parameters::default_values())
{
  add_noise(tm, Noise::gaussian, level, seed, 0.0, np);
}

} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_ADD_NOISE_H
