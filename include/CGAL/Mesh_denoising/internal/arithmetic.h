// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The arithmetic the kernels share: 3-vectors in double, four floats in one register, the
// vectorised exponential, the fused range sum of the filters, and compressed sparse rows.

#ifndef CGAL_MESH_DENOISING_INTERNAL_ARITHMETIC_H
#define CGAL_MESH_DENOISING_INTERNAL_ARITHMETIC_H

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace CGAL {
namespace Mesh_denoising {
namespace internal {

using Index = std::uint32_t;

// 1/3 as a literal: CGAL compiles with -frounding-math, under which a quotient of constants is
// computed at run time
constexpr double one_third = 0.33333333333333331;

struct Vec3
{
  double x = 0, y = 0, z = 0;

  Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
  friend Vec3 operator+(Vec3 a, const Vec3& b) { return a += b; }
  friend Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
  friend double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
  friend Vec3 cross(const Vec3& a, const Vec3& b)
  {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  }
  friend double squared_length(const Vec3& a) { return dot(a, a); }
};

// Normalises `v`; a vector of zero or non-finite length is returned unchanged, as `false`.
inline bool normalize(Vec3& v)
{
  const double l = std::sqrt(squared_length(v));
  if(!(l > 0) || !std::isfinite(l))
    return false;
  v = (1.0 / l) * v;
  return true;
}

// The centre of the bounding box of `x` (the origin for none).
inline Vec3 bounding_box_center(const std::vector<Vec3>& x)
{
  if(x.empty())
    return Vec3{};
  Vec3 lo = x[0], hi = x[0];
  for(const Vec3& p : x)
  {
    lo = Vec3{std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = Vec3{std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  return 0.5 * (lo + hi);
}

// e^x for x <= 0, lane by lane, in single precision: 0 below -87, else within 3e-7 relative
// plus |x| 6e-8 from rounding x to a float (so within 1.3e-6 where e^x > 1e-7). The weights
// need no more, and this form vectorises: x = k ln2 + r with |r| <= ln2/2, k read off the
// mantissa of x/ln2 + 1.5 2^23 (round to nearest), e^x = 2^k p(r) with p the degree-6 Taylor
// polynomial in Estrin's form. F is float or a vector of floats, U the matching unsigned ints.
template <typename F, typename U>
inline F exp_nonpositive_lanes(F x)
{
  const F t = x * 1.44269504f + 12582912.0f;
  const F k = t - 12582912.0f;
  const F r = (x - k * 0.693359375f) - k * -2.12194440e-4f; // ln2 in two parts
  const F r2 = r * r;
  const F p = (1.0f + r) + r2 * ((0.5f + r * 0.166666672f) +
                                 r2 * ((0.0416666679f + r * 0.00833333377f) + r2 * 0.00138888892f));
  U bits;
  std::memcpy(&bits, &t, sizeof bits);
  bits = (bits + 127u) << 23; // the low bits of t hold k; this is 2^k
  F scale;
  std::memcpy(&scale, &bits, sizeof scale);
  const F zero{};
  return x < -87.0f ? zero : scale * p;
}

// Four floats, added and scaled lane by lane: a vector of the compiler's where it has vector
// extensions (one load and one multiply-add per gathered normal), a plain struct elsewhere.
#if defined(__GNUC__)
typedef float Float4 __attribute__((vector_size(16)));
typedef std::uint32_t Uint4 __attribute__((vector_size(16)));
#else
struct Float4
{
  float v[4] = {0, 0, 0, 0};
  float& operator[](int i) { return v[i]; }
  float operator[](int i) const { return v[i]; }
  Float4& operator+=(const Float4& o)
  {
    for(int i = 0; i < 4; ++i)
      v[i] += o.v[i];
    return *this;
  }
  friend Float4 operator+(Float4 a, const Float4& b) { return a += b; }
  friend Float4 operator-(Float4 a, const Float4& b)
  {
    for(int i = 0; i < 4; ++i)
      a.v[i] -= b.v[i];
    return a;
  }
  friend Float4 operator*(float s, Float4 a)
  {
    for(int i = 0; i < 4; ++i)
      a.v[i] *= s;
    return a;
  }
};
#endif

// e[i] <- e^e[i] for i < n, n a multiple of 4, with exp_nonpositive_lanes (4 lanes at a time
// where the compiler has vector extensions; the same operations one by one elsewhere).
inline void exp_nonpositive_in_place(float* e, std::size_t n)
{
#if defined(__GNUC__)
  for(std::size_t i = 0; i < n; i += 4)
  {
    Float4 v;
    std::memcpy(&v, e + i, sizeof v);
    v = exp_nonpositive_lanes<Float4, Uint4>(v);
    std::memcpy(e + i, &v, sizeof v);
  }
#else
  for(std::size_t i = 0; i < n; ++i)
    e[i] = exp_nonpositive_lanes<float, std::uint32_t>(e[i]);
#endif
}

inline Float4 to_float4(const Vec3& v)
{
  Float4 f{};
  f[0] = float(v.x);
  f[1] = float(v.y);
  f[2] = float(v.z);
  return f;
}

inline Vec3 to_vec3(const Float4& f) { return Vec3{double(f[0]), double(f[1]), double(f[2])}; }

inline float squared_length3(const Float4& a) { return a[0] * a[0] + a[1] * a[1] + a[2] * a[2]; }

#if defined(__GNUC__) && defined(__SSE2__)
#define CGAL_MESH_DENOISING_FUSED_RANGE_ROWS 1
// The squared lengths of four differences, one per lane, from one transpose.
inline __m128 squared_lengths4(__m128 d0, __m128 d1, __m128 d2, __m128 d3)
{
  const __m128 s0 = _mm_mul_ps(d0, d0), s1 = _mm_mul_ps(d1, d1), s2 = _mm_mul_ps(d2, d2),
               s3 = _mm_mul_ps(d3, d3);
  const __m128 t0 = _mm_unpacklo_ps(s0, s1), t1 = _mm_unpackhi_ps(s0, s1),
               t2 = _mm_unpacklo_ps(s2, s3), t3 = _mm_unpackhi_ps(s2, s3);
  return _mm_add_ps(_mm_add_ps(_mm_movelh_ps(t0, t2), _mm_movehl_ps(t2, t0)),
                    _mm_movelh_ps(t1, t3));
}

// sum_k w[k] e^(scale |g_i - g_j|^2) n_j over the items k in [b, e) of a row i with neighbours
// j = items[k], scale <= 0 (a float, finite): the bilateral sum of Scheme I with the range term
// measured on the spot, on the guidance g = `guide` (Guided) or on the normals n themselves
// (g = n, the plain filter; `guide` is then not read). Four items at a time in SSE registers:
// their four vectors are gathered once, for the exponent and for the sum, the four squared
// lengths come from one transpose, and the four exponentials from one exp_nonpositive_lanes.
// The last group of a row is filled up with its last item under a weight of zero (its weights
// are read past the row, from the next one's, and masked; at the array's end they are read one
// by one), so no index outside [b, e) is followed and nothing past the arrays is read. The
// products are added in item order, as one at a time would.
template <bool Guided = false>
inline Float4 fused_range_sum(const Float4* guide, const Float4* normals, const Index* items,
                              const float* w, std::size_t w_size, Index b, Index e, std::size_t i,
                              float scale)
{
  const Float4* g = Guided ? guide : normals;
  const __m128 ci = g[i];
  __m128 sum = _mm_setzero_ps();
  for(Index k = b; k < e; k += 4)
  {
    const Index left = e - k; // >= 1
    const Index q1 = k + (left > 1 ? 1 : 0), q2 = k + (left > 2 ? 2 : 0),
                q3 = k + (left > 3 ? 3 : 0);
    const __m128 n0 = normals[items[k]], n1 = normals[items[q1]], n2 = normals[items[q2]],
                 n3 = normals[items[q3]];
    __m128 d0, d1, d2, d3;
    if(Guided)
    {
      d0 = _mm_sub_ps(g[items[k]], ci);
      d1 = _mm_sub_ps(g[items[q1]], ci);
      d2 = _mm_sub_ps(g[items[q2]], ci);
      d3 = _mm_sub_ps(g[items[q3]], ci);
    }
    else
    {
      d0 = _mm_sub_ps(n0, ci);
      d1 = _mm_sub_ps(n1, ci);
      d2 = _mm_sub_ps(n2, ci);
      d3 = _mm_sub_ps(n3, ci);
    }
    const __m128 l2 = squared_lengths4(d0, d1, d2, d3);
    const __m128 ex = exp_nonpositive_lanes<Float4, Uint4>(_mm_mul_ps(l2, _mm_set1_ps(scale)));
    // the weights of the group's items, zero in the lanes past the row's end (read from the
    // next row, but for the array's last items)
    __m128 wk;
    if(k + 4 <= w_size)
      wk = _mm_and_ps(_mm_loadu_ps(w + k),
                      _mm_castsi128_ps(_mm_cmplt_epi32(_mm_setr_epi32(0, 1, 2, 3),
                                                       _mm_set1_epi32(int(left)))));
    else
      wk = _mm_setr_ps(w[k], left > 1 ? w[q1] : 0.0f, left > 2 ? w[q2] : 0.0f,
                       left > 3 ? w[q3] : 0.0f);
    const __m128 we = _mm_mul_ps(wk, ex);
    sum = _mm_add_ps(sum, _mm_mul_ps(_mm_shuffle_ps(we, we, _MM_SHUFFLE(0, 0, 0, 0)), n0));
    sum = _mm_add_ps(sum, _mm_mul_ps(_mm_shuffle_ps(we, we, _MM_SHUFFLE(1, 1, 1, 1)), n1));
    sum = _mm_add_ps(sum, _mm_mul_ps(_mm_shuffle_ps(we, we, _MM_SHUFFLE(2, 2, 2, 2)), n2));
    sum = _mm_add_ps(sum, _mm_mul_ps(_mm_shuffle_ps(we, we, _MM_SHUFFLE(3, 3, 3, 3)), n3));
  }
  return sum;
}
#endif

// sum_k S_j e^(scale_c |c_i - c_j|^2 + scale_s |g_i - g_j|^2) n_j over the items k in [b, e) of
// row i, j = items[k]: one iteration of the joint bilateral filter with its whole weights measured
// on the spot, from the centroids c (as offsets from a point near the mesh, so that floats keep
// their differences), the guidance g, the normals n and the areas S, all in single precision,
// scale_c and scale_s <= 0 and finite. Four items at a time in SSE registers where there are,
// one at a time elsewhere (with the same exponential); the products are added in item order.
inline Float4 fused_bilateral_sum(const Float4* centroids, const Float4* guide,
                                  const Float4* normals, const float* areas, const Index* items,
                                  Index b, Index e, std::size_t i, float scale_c, float scale_s)
{
#if defined(CGAL_MESH_DENOISING_FUSED_RANGE_ROWS)
  const __m128 ci = centroids[i], gi = guide[i];
  __m128 sum = _mm_setzero_ps();
  for(Index k = b; k < e; k += 4)
  {
    const Index left = e - k; // >= 1
    const Index j0 = items[k], j1 = items[k + (left > 1 ? 1 : 0)],
                j2 = items[k + (left > 2 ? 2 : 0)], j3 = items[k + (left > 3 ? 3 : 0)];
    const __m128 lc =
      squared_lengths4(_mm_sub_ps(centroids[j0], ci), _mm_sub_ps(centroids[j1], ci),
                       _mm_sub_ps(centroids[j2], ci), _mm_sub_ps(centroids[j3], ci));
    const __m128 lg = squared_lengths4(_mm_sub_ps(guide[j0], gi), _mm_sub_ps(guide[j1], gi),
                                       _mm_sub_ps(guide[j2], gi), _mm_sub_ps(guide[j3], gi));
    const __m128 x = _mm_add_ps(_mm_mul_ps(lc, _mm_set1_ps(scale_c)),
                                _mm_mul_ps(lg, _mm_set1_ps(scale_s)));
    // lanes past the row's end get no weight
    const __m128 s = _mm_setr_ps(areas[j0], left > 1 ? areas[j1] : 0.0f,
                                 left > 2 ? areas[j2] : 0.0f, left > 3 ? areas[j3] : 0.0f);
    const __m128 we = _mm_mul_ps(s, exp_nonpositive_lanes<Float4, Uint4>(x));
    sum = _mm_add_ps(sum, _mm_mul_ps(_mm_shuffle_ps(we, we, _MM_SHUFFLE(0, 0, 0, 0)), normals[j0]));
    sum = _mm_add_ps(sum, _mm_mul_ps(_mm_shuffle_ps(we, we, _MM_SHUFFLE(1, 1, 1, 1)), normals[j1]));
    sum = _mm_add_ps(sum, _mm_mul_ps(_mm_shuffle_ps(we, we, _MM_SHUFFLE(2, 2, 2, 2)), normals[j2]));
    sum = _mm_add_ps(sum, _mm_mul_ps(_mm_shuffle_ps(we, we, _MM_SHUFFLE(3, 3, 3, 3)), normals[j3]));
  }
  return sum;
#else
  Float4 sum{};
  for(Index k = b; k < e; ++k)
  {
    const Index j = items[k];
    const float x = scale_c * squared_length3(centroids[j] - centroids[i]) +
                    scale_s * squared_length3(guide[j] - guide[i]);
    sum += (areas[j] * exp_nonpositive_lanes<float, std::uint32_t>(x)) * normals[j];
  }
  return sum;
#endif
}

// Compressed sparse rows: the items of row r are items[offsets[r] .. offsets[r+1]).
struct Csr
{
  std::vector<Index> offsets{0};
  std::vector<Index> items;

  std::size_t rows() const { return offsets.size() - 1; }
  Index begin(std::size_t r) const { return offsets[r]; }
  Index end(std::size_t r) const { return offsets[r + 1]; }
};

// For the rows [begin, end) of `nb`, in pieces of about 512 items: exponent(i, j) gives the
// exponent (<= 0, as a double; clamped to -1000, where NaN goes too, so that it converts to a
// float) for item j of row i, then row(i, e) receives, for each row, e[k - nb.begin(i)]
// = e^exponent for its items k. The exponentials go through exp_nonpositive_in_place a piece at a
// time, so that they vectorise; each value depends on its exponent only, not on the pieces.
template <typename Exponent, typename Row>
void for_rows_with_exponentials(const Csr& nb, std::size_t begin, std::size_t end,
                                std::vector<float>& buffer, Exponent&& exponent, Row&& row)
{
  constexpr Index piece = 512;
  for(std::size_t r0 = begin; r0 < end;)
  {
    const Index k0 = nb.begin(r0);
    std::size_t r1 = r0 + 1;
    while(r1 < end && nb.end(r1) - k0 <= piece)
      ++r1;
    const std::size_t count = nb.end(r1 - 1) - k0, padded = (count + 3) & ~std::size_t(3);
    if(buffer.size() < padded)
      buffer.resize(padded);
    for(std::size_t i = r0; i < r1; ++i)
      for(Index k = nb.begin(i); k < nb.end(i); ++k)
        buffer[k - k0] = static_cast<float>(std::max(-1e3, exponent(i, nb.items[k])));
    std::fill(buffer.begin() + count, buffer.begin() + padded, 0.0f);
    exp_nonpositive_in_place(buffer.data(), padded);
    for(std::size_t i = r0; i < r1; ++i)
      row(i, buffer.data() + (nb.begin(i) - k0));
    r0 = r1;
  }
}

} // namespace internal
} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_INTERNAL_ARITHMETIC_H
