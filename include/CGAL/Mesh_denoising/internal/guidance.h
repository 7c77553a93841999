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
  // room: three edges per face of the patch, and the last face's row written before it is kept
  const auto room = [&](std::size_t k) {
    return 3 * std::size_t(p.members.end(k) - p.members.begin(k) + 2);
  };
  p.interior = rows_by_pieces(p.members.rows(), exec, room, [&](std::size_t k, Row_writer& out) {
    // the edges from a member to a later member; a face is a member if it shares a vertex with
    // f_k (f_k too)
    const std::array<Index, 3>& t = m.faces[k];
    auto of = [&](Index a) {
      append_where(out, p.edges.begin(a), p.edges.end(a), [](Index q) { return q; },
                   [&](Index q) {
                     const Index f = p.edges.items[q];
                     return (f > a) & share_a_vertex(t, m.faces[f]);
                   });
    };
    of(Index(k));
    for(Index q = p.members.begin(k); q < p.members.end(k); ++q)
      of(p.members.items[q]);
  });
  return p;
}

// `v` in single precision, padded to 16 bytes, into `out`.
inline void to_float4s(const std::vector<Vec3>& v, std::vector<Float4>& out, const Execution& exec)
{
  if(out.size() != v.size())
    resize_large(out, v.size());
  for_blocks(exec, v.size(), [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i)
      out[i] = to_float4(v[i]);
  });
}

// The arrays patch_guidance works in, kept from one call to the next.
struct Patch_scratch
{
  std::vector<float> phi;         // per edge slot: |n_a - n_b|, from the lower face
  std::vector<float> consistency; // per patch: H
  std::vector<Float4> mean;       // per patch: its area-weighted mean normal
};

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
// depend on the threads. The areas may have any common scale (relative_areas).
inline void patch_guidance(const Patches& patches, const std::vector<Float4>& n,
                           const std::vector<float>& areas, std::vector<Float4>& guide,
                           Patch_scratch& scratch, const Execution& exec)
{
  const Csr& rows = patches.members;
  const Csr& edges = patches.edges;
  std::vector<float>& phi = scratch.phi;
  std::vector<float>& consistency = scratch.consistency;
  std::vector<Float4>& mean = scratch.mean;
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
      {
        const float f = std::sqrt(squared_length3(n[a] - n[edges.items[k]]));
        phi[k] = edges.items[k] > a ? f : 0.0f;
      }
  });
  for_blocks(exec, nf, [&](std::size_t begin, std::size_t end) {
    // x, y, z of the members of a patch, each padded to a multiple of 4: on the stack for the
    // patches of up to 64 faces (all but those around vertices of very high valence)
    constexpr std::size_t stack_size = 64;
    alignas(16) float stack[3 * stack_size];
    std::vector<Float4> heap_groups; // 16-byte aligned, for larger patches
    for(std::size_t k = begin; k < end; ++k)
    {
      const Index* row = rows.items.data() + rows.begin(k);
      const std::size_t count = 1 + (rows.end(k) - rows.begin(k)),
                        padded = (count + 3) & ~std::size_t(3);
      float* soa = stack;
      if(padded > stack_size)
      {
        heap_groups.resize(3 * padded / 4);
        soa = reinterpret_cast<float*>(heap_groups.data());
      }
      float* sx = soa;
      float* sy = soa + padded;
      float* sz = soa + 2 * padded;
      // the members' normals, and m_P = sum S_a n_a; the lanes past the last member repeat f_k.
      // Four normals at a time are turned into their x, y and z lanes in registers and stored
      // whole, so that the loads below read what whole stores wrote.
      Float4 m{};
      bool unit = true; // all normals of unit length (no degenerate face)
      for(std::size_t q = 0; q < padded; q += 4)
      {
        Float4 v[4];
        for(std::size_t l = 0; l < 4; ++l)
        {
          const std::size_t at = q + l;
          const Index a = at == 0 || at >= count ? Index(k) : row[at - 1];
          v[l] = n[a];
          if(at < count)
          {
            m += areas[a] * v[l];
            unit = unit && squared_length3(v[l]) > 0.5f;
          }
        }
#if defined(CGAL_MESH_DENOISING_FUSED_RANGE_ROWS)
        const __m128 t0 = _mm_unpacklo_ps(v[0], v[1]), t1 = _mm_unpackhi_ps(v[0], v[1]),
                     t2 = _mm_unpacklo_ps(v[2], v[3]), t3 = _mm_unpackhi_ps(v[2], v[3]);
        _mm_store_ps(sx + q, _mm_movelh_ps(t0, t2));
        _mm_store_ps(sy + q, _mm_movehl_ps(t2, t0));
        _mm_store_ps(sz + q, _mm_movelh_ps(t1, t3));
#else
        for(std::size_t l = 0; l < 4; ++l)
        {
          sx[q + l] = v[l][0];
          sy[q + l] = v[l][1];
          sz[q + l] = v[l][2];
        }
#endif
      }
      const float ml = squared_length3(m);
      mean[k] = ml > 0 ? (1.0f / std::sqrt(ml)) * m : n[k];
      // D(P)^2, the largest squared distance between two normals of the patch: for unit normals
      // 2 - 2 min n_a . n_b (within 4e-7, far below the differences of noisy normals). A group
      // of four may hold members before a: every value is that of some pair of members (or 0).
      float d2 = 0;
#if defined(__GNUC__)
      if(unit)
      {
        // four running minima, one per group position, so that the minima do not wait on
        // each other
        Float4 least[4];
        for(Float4& l : least)
          l = Float4{} + 1.0f;
        for(std::size_t a = 0; a + 1 < count; ++a)
        {
          const Float4 ax = Float4{} + sx[a], ay = Float4{} + sy[a], az = Float4{} + sz[a];
          for(std::size_t q = (a + 1) & ~std::size_t(3); q < padded; q += 4)
          {
            Float4 x, y, z;
            std::memcpy(&x, sx + q, sizeof x);
            std::memcpy(&y, sy + q, sizeof y);
            std::memcpy(&z, sz + q, sizeof z);
            const Float4 d = x * ax + y * ay + z * az;
            Float4& l = least[(q >> 2) & 3];
            l = d < l ? d : l;
          }
        }
        for(int g = 1; g < 4; ++g)
          least[0] = least[g] < least[0] ? least[g] : least[0];
        d2 = std::max(0.0f, 2.0f - 2.0f * std::min(std::min(least[0][0], least[0][1]),
                                                   std::min(least[0][2], least[0][3])));
      }
      else
#endif
      {
        for(std::size_t a = 0; a + 1 < count; ++a)
          for(std::size_t b = a + 1; b < count; ++b)
          {
            const float dx = sx[a] - sx[b], dy = sy[a] - sy[b], dz = sz[a] - sz[b];
            d2 = std::max(d2, dx * dx + dy * dy + dz * dz);
          }
      }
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
      // without branches: which patch wins is as good as random
      Index best = Index(i);
      float least = consistency[i];
      for(Index q = rows.begin(i); q < rows.end(i); ++q)
      {
        const Index k = rows.items[q];
        const float h = consistency[k];
        const bool better = h < least;
        least = better ? h : least;
        best = better ? k : best;
      }
      guide[i] = mean[best];
    }
  });
}

// The areas in single precision, relative to their mean (1 where they are all zero), so that
// sums of them stay far from the limits of floats at any model scale.
inline std::vector<float> relative_areas(const std::vector<double>& areas,
                                         const Execution& exec = {})
{
  const double mean = sum_over_pieces(exec, areas.size(), [&](std::size_t b, std::size_t e) {
                        std::array<double, 1> s{0.0};
                        for(std::size_t i = b; i < e; ++i)
                          s[0] += areas[i];
                        return s;
                      })[0] / double(std::max<std::size_t>(areas.size(), 1));
  const bool usable = mean > 0 && std::isfinite(1.0 / mean);
  std::vector<float> r;
  resize_large(r, areas.size());
  for_blocks(exec, areas.size(), [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i)
      r[i] = usable ? float(areas[i] / mean) : 1.0f;
  });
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
  std::vector<Float4> n, guide;
  to_float4s(normals, n, exec);
  Patch_scratch scratch;
  patch_guidance(*g.patches, n, relative_areas(areas, exec), guide, scratch, exec);
  std::vector<Vec3> out(normals.size());
  for_blocks(exec, out.size(), [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i)
      out[i] = to_vec3(guide[i]);
  });
  return out;
}

} // namespace internal
} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_INTERNAL_GUIDANCE_H
