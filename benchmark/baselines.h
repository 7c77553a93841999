// Baseline denoisers for the benchmark, implemented from their papers on the package's flat mesh:
// - UNF: Sun, Rosin, Martin, Langbein, "Fast and effective feature-preserving mesh denoising",
//   IEEE TVCG 2007 (unilateral normal filtering, then the same vertex update as ours);
// - BMF: Fleishman, Drori, Cohen-Or, "Bilateral mesh denoising", SIGGRAPH 2003;
// - PMC stand-in: CGAL's Polygon_mesh_processing::smooth_shape (implicit mean curvature flow).
#ifndef MESH_DENOISING_BENCHMARK_BASELINES_H
#define MESH_DENOISING_BENCHMARK_BASELINES_H

#include <CGAL/Mesh_denoising/internal/setup.h>

#include <CGAL/Polygon_mesh_processing/smooth_shape.h>

#include <cmath>
#include <vector>

namespace baselines {

namespace MDI = CGAL::Mesh_denoising::internal;
using MDI::Index;
using MDI::Vec3;

// UNF normal filtering (Sun et al. 2007, Eq. 4-5): n_i <- normalize(sum_{j in N(i) u {i}}
// w_ij n_j) with w_ij = (n_i . n_j - T)^2 where n_i . n_j > T and 0 otherwise, the weights taken
// from the current normals at every iteration, Jacobi style.
inline std::vector<Vec3> unf_normals(const MDI::Normal_field& field, double threshold,
                                     unsigned iterations)
{
  const MDI::Csr& nb = field.neighbors;
  std::vector<Vec3> n = field.normals, next(n.size());
  auto weight = [threshold](const Vec3& a, const Vec3& b) {
    const double d = dot(a, b) - threshold;
    return dot(a, b) > threshold ? d * d : 0.0;
  };
  for(unsigned it = 0; it < iterations; ++it)
  {
    for(std::size_t i = 0; i < nb.rows(); ++i)
    {
      Vec3 sum = weight(n[i], n[i]) * n[i];
      for(Index k = nb.begin(i); k < nb.end(i); ++k)
        sum += weight(n[i], n[nb.items[k]]) * n[nb.items[k]];
      next[i] = MDI::normalize(sum) ? sum : n[i];
    }
    n.swap(next);
  }
  return n;
}

// One BMF iteration (Fleishman et al. 2003, Fig. 3), Jacobi style: each free vertex v moves
// along its normal n by sum(W_c W_s h) / sum(W_c W_s) over the vertices q within 2 sigma_c
// (found by growing rings over the edges), with t = |v - q|, h = n . (q - v),
// W_c = exp(-t^2 / 2 sigma_c^2) and W_s = exp(-h^2 / 2 sigma_s^2); sigma_s is the standard
// deviation of the offsets h of the neighbourhood, as the paper suggests.
inline void bmf_iteration(const MDI::Flat_mesh& m, const MDI::Csr& vertex_neighbors, double sigma_c,
                          std::vector<Vec3>& x)
{
  const std::size_t nv = m.number_of_vertices();
  std::vector<Vec3> normal(nv), centroids, face_normals;
  std::vector<double> areas;
  MDI::compute_face_normals_and_centroids(m, x, face_normals, centroids, &areas);
  for(std::size_t f = 0; f < m.number_of_faces(); ++f)
    for(Index v : m.faces[f])
      normal[v] += areas[f] * face_normals[f];
  for(Vec3& n : normal)
    MDI::normalize(n);

  std::vector<Vec3> out = x;
  std::vector<int> stamp(nv, -1);
  std::vector<Index> ring, next_ring, found;
  std::vector<double> h;
  const double radius2 = 4 * sigma_c * sigma_c;
  for(std::size_t v = 0; v < nv; ++v)
  {
    if(m.is_fixed[v] || squared_length(normal[v]) == 0)
      continue;
    found.clear();
    ring.assign(1, Index(v));
    stamp[v] = int(v);
    while(!ring.empty())
    {
      next_ring.clear();
      for(Index a : ring)
        for(Index k = vertex_neighbors.begin(a); k < vertex_neighbors.end(a); ++k)
        {
          const Index b = vertex_neighbors.items[k];
          if(stamp[b] == int(v))
            continue;
          stamp[b] = int(v);
          if(squared_length(x[b] - x[v]) <= radius2)
          {
            found.push_back(b);
            next_ring.push_back(b);
          }
        }
      ring.swap(next_ring);
    }
    if(found.empty())
      continue;
    h.clear();
    double mean = 0;
    for(Index q : found)
    {
      h.push_back(dot(normal[v], x[q] - x[v]));
      mean += h.back();
    }
    mean /= double(h.size());
    double var = 0;
    for(double o : h)
      var += (o - mean) * (o - mean);
    const double sigma_s = std::max(std::sqrt(var / double(h.size())), 1e-12 * sigma_c);
    double sum = 0, norm = 0;
    for(std::size_t k = 0; k < found.size(); ++k)
    {
      const double t2 = squared_length(x[found[k]] - x[v]);
      const double w = std::exp(-t2 / (2 * sigma_c * sigma_c)) *
                       std::exp(-h[k] * h[k] / (2 * sigma_s * sigma_s));
      sum += w * h[k];
      norm += w;
    }
    if(norm > 0)
      out[v] = x[v] + (sum / norm) * normal[v];
  }
  x.swap(out);
}

// Vertex -> adjacent vertices, from the faces.
inline MDI::Csr vertex_neighbors(const MDI::Flat_mesh& m)
{
  std::vector<std::vector<Index>> adj(m.number_of_vertices());
  for(const auto& f : m.faces)
    for(int a = 0; a < 3; ++a)
    {
      adj[f[a]].push_back(f[(a + 1) % 3]);
      adj[f[a]].push_back(f[(a + 2) % 3]);
    }
  MDI::Csr c;
  for(auto& a : adj)
  {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    c.items.insert(c.items.end(), a.begin(), a.end());
    c.offsets.push_back(Index(c.items.size()));
  }
  return c;
}

} // namespace baselines

#endif // MESH_DENOISING_BENCHMARK_BASELINES_H
