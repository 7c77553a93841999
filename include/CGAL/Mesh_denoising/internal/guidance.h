// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The patch guidance of Zhang, Deng, Zhang, Bouaziz and Liu, "Guided Mesh Normal Filtering",
// Computer Graphics Forum 34(7), 2015: a piecewise smooth normal field for the range term of the
// filter, in which each face takes the mean normal of the most consistent patch around it.

#ifndef CGAL_MESH_DENOISING_INTERNAL_GUIDANCE_H
#define CGAL_MESH_DENOISING_INTERNAL_GUIDANCE_H

#include <CGAL/Mesh_denoising/internal/neighborhoods.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace CGAL {
namespace Mesh_denoising {
namespace internal {

// What the range term of the filter is measured on.
enum class Guide_kind {
  normals, // g = n, the current normals: the plain bilateral filter
  patch,   // patch guidance, measured again from the current normals
  field    // a field given by the caller, kept through the iterations
};

// The topology of the patches, which the iterations do not change: P_k = {k} u N_II(k), and the
// edges between two faces of P_k, as the positions e in `edges` (the edge-adjacent faces, each
// edge seen from its lower face) of the edges of the patch.
struct Patches
{
  Csr members;  // N_II(k), k itself excluded, in increasing face index
  Csr edges;    // the faces that share an edge with each face
  Csr interior; // per patch, its edges: positions in edges.items
};

inline Patches make_patches(const Flat_mesh& m, Csr vertex_neighbors, const Execution& exec)
{
  Patches p;
  p.members = std::move(vertex_neighbors);
  p.edges = edge_neighbors_from(m, p.members, exec);
  p.interior = rows_by_pieces(p.members.rows(), exec, [&](std::size_t k, std::vector<Index>& out) {
    // the edges from a member to a later member; a face is a member if it shares a vertex with
    // f_k (f_k too)
    auto of = [&](Index a) {
      for(Index e = p.edges.begin(a); e < p.edges.end(a); ++e)
        if(p.edges.items[e] > a && share_a_vertex(m.faces[k], m.faces[p.edges.items[e]]))
          out.push_back(e);
    };
    of(Index(k));
    for(Index q = p.members.begin(k); q < p.members.end(k); ++q)
      of(p.members.items[q]);
  });
  return p;
}

struct Guide
{
  Guide_kind kind = Guide_kind::normals;
  const std::vector<Vec3>* field = nullptr; // Guide_kind::field: unit vectors, per face
  const Patches* patches = nullptr;         // Guide_kind::patch
};

// Patch guidance from the normals `n` and the areas. The patch of face k is P_k = {k} u N_II(k);
// its consistency H(P) = D(P) R(P), with D the largest |n_a - n_b| over the pairs of P and
// R = max_e phi(e) / (1e-9 + sum_e phi(e)) over the edges e between two faces of P, where
// phi(e) = |n_a - n_b| for the two faces of e: small for a flat patch, or one whose variation is
// spread over many edges (noise) rather than concentrated on one (a sharp edge inside it). Face i
// takes g_i = normalize(sum_{a in P_k} S_a n_a) for the k in {i} u N_II(i) of least H(P_k), the
// first of them in that order (i, then increasing index) on a tie, so that the result does not
// depend on the threads. The areas may have any common scale (relative_areas). `phi`,
// `consistency` and `mean` are scratch.
inline void patch_guidance(const Patches& patches, const std::vector<Float4>& n,
                           const std::vector<float>& areas, std::vector<Float4>& guide,
                           std::vector<float>& phi, std::vector<float>& consistency,
                           std::vector<Float4>& mean, const Execution& exec)
{
  const Csr& rows = patches.members;
  const Csr& edges = patches.edges;
  const std::size_t nf = rows.rows();
  if(phi.size() != edges.items.size())
    resize_large(phi, edges.items.size());
  if(consistency.size() != nf)
  {
    resize_large(consistency, nf);
    resize_large(mean, nf);
  }
  if(guide.size() != nf)
    resize_large(guide, nf);
  for_blocks(exec, nf, [&](std::size_t begin, std::size_t end) {
    for(std::size_t a = begin; a < end; ++a)
      for(Index k = edges.begin(a); k < edges.end(a); ++k)
        phi[k] = edges.items[k] > a ? std::sqrt(squared_length3(n[a] - n[edges.items[k]])) : 0.0f;
  });
  for_blocks(exec, nf, [&](std::size_t begin, std::size_t end) {
    // x, y, z of the members of a patch, each padded to a multiple of 4: on the stack for the
    // patches of up to 64 faces (all but those around vertices of very high valence)
    constexpr std::size_t stack_size = 64;
    alignas(16) float stack[3 * stack_size];
    std::vector<float> heap;
    for(std::size_t k = begin; k < end; ++k)
    {
      const Index* row = rows.items.data() + rows.begin(k);
      const std::size_t count = 1 + (rows.end(k) - rows.begin(k)),
                        padded = (count + 3) & ~std::size_t(3);
      float* soa = stack;
      if(padded > stack_size)
      {
        heap.resize(3 * padded + 4);
        soa = heap.data() + ((4 - (reinterpret_cast<std::uintptr_t>(heap.data()) / sizeof(float)) % 4) % 4);
      }
      float* sx = soa;
      float* sy = soa + padded;
      float* sz = soa + 2 * padded;
      // the members' normals, and m_P = sum S_a n_a; the lanes past the last member repeat f_k
      Float4 m{};
      for(std::size_t q = 0; q < padded; ++q)
      {
        const Index a = q == 0 || q >= count ? Index(k) : row[q - 1];
        const Float4& v = n[a];
        sx[q] = v[0];
        sy[q] = v[1];
        sz[q] = v[2];
        if(q < count)
          m += areas[a] * v;
      }
      const float ml = squared_length3(m);
      mean[k] = ml > 0 ? (1.0f / std::sqrt(ml)) * m : n[k];
      // D(P)^2, the largest squared distance between two normals of the patch: a group of four
      // may hold members before a, and every value is that of some pair of members (or 0)
      float d2 = 0;
#if defined(__GNUC__)
      Float4 widest{};
      for(std::size_t a = 0; a + 1 < count; ++a)
      {
        const Float4 ax = Float4{} + sx[a], ay = Float4{} + sy[a], az = Float4{} + sz[a];
        for(std::size_t q = (a + 1) & ~std::size_t(3); q < padded; q += 4)
        {
          Float4 x, y, z;
          std::memcpy(&x, sx + q, sizeof x);
          std::memcpy(&y, sy + q, sizeof y);
          std::memcpy(&z, sz + q, sizeof z);
          x -= ax;
          y -= ay;
          z -= az;
          const Float4 l2 = x * x + y * y + z * z;
          widest = l2 > widest ? l2 : widest;
        }
      }
      d2 = std::max(std::max(widest[0], widest[1]), std::max(widest[2], widest[3]));
#else
      for(std::size_t a = 0; a + 1 < count; ++a)
        for(std::size_t b = a + 1; b < count; ++b)
        {
          const float dx = sx[a] - sx[b], dy = sy[a] - sy[b], dz = sz[a] - sz[b];
          d2 = std::max(d2, dx * dx + dy * dy + dz * dz);
        }
#endif
      float largest = 0, sum = 0; // R(P)
      for(Index q = patches.interior.begin(k); q < patches.interior.end(k); ++q)
      {
        const float f = phi[patches.interior.items[q]];
        largest = std::max(largest, f);
        sum += f;
      }
      consistency[k] = std::sqrt(d2) * (largest / (1e-9f + sum));
    }
  });
  for_blocks(exec, nf, [&](std::size_t begin, std::size_t end) {
    for(std::size_t i = begin; i < end; ++i)
    {
      Index best = Index(i);
      for(Index q = rows.begin(i); q < rows.end(i); ++q)
        if(consistency[rows.items[q]] < consistency[best])
          best = rows.items[q];
      guide[i] = mean[best];
    }
  });
}

// The areas in single precision, relative to their mean (1 where they are all zero), so that
// sums of them stay far from the limits of floats at any model scale.
inline std::vector<float> relative_areas(const std::vector<double>& areas)
{
  double mean = 0;
  for(double a : areas)
    mean += a;
  mean /= double(std::max<std::size_t>(areas.size(), 1));
  std::vector<float> r(areas.size());
  for(std::size_t i = 0; i < areas.size(); ++i)
    r[i] = mean > 0 && std::isfinite(1.0 / mean) ? float(areas[i] / mean) : 1.0f;
  return r;
}

// The guidance `g` describes, measured on `normals`, as double-precision vectors (for the
// weights that are measured once, and for the global scheme).
inline std::vector<Vec3> guidance_vectors(const Guide& g, const std::vector<Vec3>& normals,
                                          const std::vector<double>& areas, const Execution& exec)
{
  if(g.kind == Guide_kind::normals)
    return normals;
  if(g.kind == Guide_kind::field)
    return *g.field;
  std::vector<Float4> n(normals.size()), guide;
  for(std::size_t i = 0; i < normals.size(); ++i)
    n[i] = to_float4(normals[i]);
  std::vector<float> phi, consistency;
  std::vector<Float4> mean;
  patch_guidance(*g.patches, n, relative_areas(areas), guide, phi, consistency, mean, exec);
  std::vector<Vec3> out(normals.size());
  for(std::size_t i = 0; i < normals.size(); ++i)
    out[i] = to_vec3(guide[i]);
  return out;
}

} // namespace internal
} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_INTERNAL_GUIDANCE_H
