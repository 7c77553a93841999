// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The vertex update of Sun, Rosin, Martin and Langbein (TVCG 2007): moves the vertices so that
// the faces fit given normals.

#ifndef CGAL_MESH_DENOISING_INTERNAL_VERTEX_UPDATE_H
#define CGAL_MESH_DENOISING_INTERNAL_VERTEX_UPDATE_H

#include <CGAL/Mesh_denoising/internal/Flat_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Mesh_denoising {
namespace internal {

// Scales down the steps of the vertices of faces that the step would invert (turn their normal
// by more than 90 degrees): halved, up to 8 times, then zeroed until no face inverts. A face of
// zero area before the step cannot invert.
inline void limit_steps(const Flat_mesh& m, const std::vector<Vec3>& x, std::vector<Vec3>& step)
{
  const std::size_t nv = m.number_of_vertices();
  std::vector<double> scale(nv, 1.0);
  std::vector<char> marked(nv, 0);
  auto inverted = [&](const std::array<Index, 3>& t) {
    const Vec3 before = cross(x[t[1]] - x[t[0]], x[t[2]] - x[t[0]]);
    auto moved = [&](Index v) { return x[v] + scale[v] * step[v]; };
    const Vec3 after = cross(moved(t[1]) - moved(t[0]), moved(t[2]) - moved(t[0]));
    return squared_length(before) > 0 && dot(before, after) <= 0;
  };
  for(int round = 0;; ++round)
  {
    bool any = false;
    std::fill(marked.begin(), marked.end(), 0);
    for(const auto& t : m.faces)
      if(inverted(t))
      {
        any = true;
        for(Index v : t)
          if(!marked[v])
          {
            marked[v] = 1;
            scale[v] = round < 8 ? 0.5 * scale[v] : 0.0;
          }
      }
    if(!any)
      break;
  }
  for(std::size_t v = 0; v < nv; ++v)
    step[v] = scale[v] * step[v];
}

// Vertex updating of Sun et al. 2007 (Eq. 8 there): T Jacobi iterations of
// x_v <- x_v + 1/|F(v)| sum_{j in F(v)} n_j (n_j . (c_j - x_v)), with the centroids c_j of the
// current positions. Fixed vertices do not move. With `prevent_inversions`, no iteration
// inverts a face (see limit_steps). Returns false if cancelled.
//
// The step is evaluated as 1/|F(v)| sum_j g_j - M_v (x_v - o), with g_j = n_j (n_j . (c_j - o))
// per face and M_v = 1/|F(v)| sum_j n_j n_j^T per vertex, measured once since the normals do
// not change: each iteration then gathers one vector per incident face instead of a normal and
// a centroid. o is the centre of the bounding box (or `origin`, a point near the mesh), so that
// the two terms stay of the size of the mesh, not of its distance from the origin, and cancel no
// more than the direct form.
inline bool update_vertices(const Flat_mesh& m, const std::vector<Vec3>& normals,
                            unsigned iterations, std::vector<Vec3>& x, const Progress& progress,
                            bool prevent_inversions = false, const Execution& exec = {},
                            const Vec3* origin = nullptr)
{
  const std::size_t nf = m.number_of_faces(), nv = m.number_of_vertices();
  if(iterations == 0 || nv == 0)
    return true;
  const Vec3 o = origin ? *origin : bounding_box_center(x);
  // per vertex: M_v as xx, xy, xz, yy, yz, zz, then 1/|F(v)| (0 for a vertex that does not move)
  std::vector<std::array<double, 7>> frame;
  resize_large(frame, nv);
  for_blocks(exec, nv, [&](std::size_t begin, std::size_t end) {
    for(std::size_t v = begin; v < end; ++v)
    {
      const Index b = m.vertex_faces.begin(v), e = m.vertex_faces.end(v);
      std::array<double, 7> a{};
      if(!m.is_fixed[v] && b != e)
      {
        for(Index k = b; k < e; ++k)
        {
          const Vec3& n = normals[m.vertex_faces.items[k]];
          a[0] += n.x * n.x; a[1] += n.x * n.y; a[2] += n.x * n.z;
          a[3] += n.y * n.y; a[4] += n.y * n.z; a[5] += n.z * n.z;
        }
        a[6] = 1.0 / double(e - b);
        for(int c = 0; c < 6; ++c)
          a[c] *= a[6];
      }
      frame[v] = a;
    }
  });
  std::vector<Vec3> g, step;
  resize_large(g, nf);
  if(prevent_inversions)
    resize_large(step, nv);
  for(unsigned it = 0; it < iterations; ++it)
  {
    for_blocks(exec, nf, [&](std::size_t begin, std::size_t end) {
      for(std::size_t f = begin; f < end; ++f)
      {
        const auto& t = m.faces[f];
        const Vec3 c = one_third * (x[t[0]] + x[t[1]] + x[t[2]]) - o;
        g[f] = dot(normals[f], c) * normals[f];
      }
    });
    // Each vertex reads only its own position and the g of this iteration, so the step can be
    // applied in the same pass unless it is to be limited first.
    for_blocks(exec, nv, [&](std::size_t begin, std::size_t end) {
      for(std::size_t v = begin; v < end; ++v)
      {
        const std::array<double, 7>& a = frame[v];
        Vec3 d;
        if(a[6] != 0)
        {
          Vec3 s;
          for(Index k = m.vertex_faces.begin(v); k < m.vertex_faces.end(v); ++k)
            s += g[m.vertex_faces.items[k]];
          const Vec3 p = x[v] - o;
          d = Vec3{a[6] * s.x - (a[0] * p.x + a[1] * p.y + a[2] * p.z),
                   a[6] * s.y - (a[1] * p.x + a[3] * p.y + a[4] * p.z),
                   a[6] * s.z - (a[2] * p.x + a[4] * p.y + a[5] * p.z)};
        }
        if(prevent_inversions)
          step[v] = d;
        else if(a[6] != 0)
          x[v] += d;
      }
    });
    if(prevent_inversions)
    {
      limit_steps(m, x, step);
      for_blocks(exec, nv, [&](std::size_t begin, std::size_t end) {
        for(std::size_t v = begin; v < end; ++v)
          x[v] += step[v];
      });
    }
    if(!progress(double(it + 1) / double(iterations)))
      return false;
  }
  return true;
}

} // namespace internal
} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_INTERNAL_VERTEX_UPDATE_H
