// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Loops over faces or vertices, run by TBB when the caller asked for CGAL::Parallel_tag.
// Every loop body writes only the items of its own range and reads what earlier loops wrote, so
// the result does not depend on the number of threads or on how the range is split.

#ifndef CGAL_MESH_DENOISING_INTERNAL_PARALLEL_H
#define CGAL_MESH_DENOISING_INTERNAL_PARALLEL_H

#include <CGAL/tags.h>

#if defined(CGAL_LINKED_WITH_TBB)
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <type_traits>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Mesh_denoising {
namespace internal {

// How the kernels run: sequentially, or split over TBB's threads.
struct Execution
{
  bool parallel = false;
};

template <typename ConcurrencyTag>
Execution execution_of()
{
  static_assert(std::is_same<ConcurrencyTag, CGAL::Sequential_tag>::value ||
                  std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value ||
                  std::is_same<ConcurrencyTag, CGAL::Parallel_if_available_tag>::value,
                "ConcurrencyTag must be CGAL::Sequential_tag, CGAL::Parallel_tag or "
                "CGAL::Parallel_if_available_tag");
#if defined(CGAL_LINKED_WITH_TBB)
  return Execution{!std::is_same<ConcurrencyTag, CGAL::Sequential_tag>::value};
#else
  static_assert(!std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "CGAL::Parallel_tag needs TBB (CGAL_LINKED_WITH_TBB): link with "
                "CGAL::TBB_support, or use CGAL::Parallel_if_available_tag");
  return Execution{false};
#endif
}

// How many threads `e` may run on.
inline std::size_t thread_count(const Execution& e)
{
#if defined(CGAL_LINKED_WITH_TBB)
  if(e.parallel)
    return std::size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
#else
  (void)e;
#endif
  return 1;
}

// Progress reporting: the callback sees `offset + scale * fraction`; false from it cancels.
struct Progress
{
  const std::function<bool(double)>* callback = nullptr;
  double offset = 0, scale = 1;
  double end = -1; // if set, what a fraction of 1 reports, exactly (offset + scale may round)

  bool operator()(double fraction) const
  {
    const double at = fraction >= 1.0 && end >= 0 ? end : offset + scale * fraction;
    return callback == nullptr || !(*callback) || (*callback)(at);
  }
};


// Calls body(begin, end) on pieces of [0, n) that cover it once; a piece has at least `grain`
// items, unless it is the only one.
template <typename Body>
void for_blocks(const Execution& e, std::size_t n, const Body& body, std::size_t grain = 2048)
{
#if defined(CGAL_LINKED_WITH_TBB)
  if(e.parallel && n > grain)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                      [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
    return;
  }
#else
  (void)e;
  (void)grain;
#endif
  if(n > 0)
    body(std::size_t(0), n);
}

// Runs body(begin, end) over fixed pieces of [0, n), in parallel, and adds up the sums it returns
// (a std::array of doubles), piece after piece: the same bits whatever the number of threads.
template <typename Body>
auto sum_over_pieces(const Execution& exec, std::size_t n, const Body& body)
{
  using Sums = decltype(body(std::size_t(0), std::size_t(0)));
  constexpr std::size_t piece = 4096;
  const std::size_t pieces = (n + piece - 1) / piece;
  std::vector<Sums> partial(pieces, Sums{});
  for_blocks(exec, pieces, [&](std::size_t b0, std::size_t b1) {
    for(std::size_t b = b0; b < b1; ++b)
      partial[b] = body(b * piece, std::min(n, (b + 1) * piece));
  }, 1);
  Sums total{};
  for(const Sums& s : partial)
    for(std::size_t c = 0; c < total.size(); ++c)
      total[c] += s[c];
  return total;
}

// Resizes `v` to `n` items, all `value`, asking Linux for transparent huge pages first when the
// buffer is large. A fresh page costs a fault when first written; with 4 KiB pages that is about
// 2,500 faults per 10 MB (measured at some 20 ms on the project's machines, as much as a whole
// normal iteration), with 2 MiB pages a handful. Without Linux, or if the kernel says no, it is a
// plain resize.
// Asks Linux for transparent huge pages over the whole 2 MiB pages inside a fresh buffer of
// `bytes` bytes at `data`, if it is large enough to hold two of them; nothing elsewhere.
inline void advise_huge_pages(const void* data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t huge = std::size_t(2) << 20;
  if(bytes < 2 * huge)
    return;
  const std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + huge - 1) & ~std::uintptr_t(huge - 1);
  const std::uintptr_t last = (begin + bytes) & ~std::uintptr_t(huge - 1);
  if(last > first)
    ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

template <typename T, typename A>
void resize_large(std::vector<T, A>& v, std::size_t n, const T& value = T())
{
  if(n * sizeof(T) >= (std::size_t(4) << 20) && v.capacity() < n)
  {
    std::vector<T, A>().swap(v);
    v.reserve(n);
    advise_huge_pages(v.data(), n * sizeof(T));
  }
  v.assign(n, value);
}

// n items of a trivially constructible T, left uninitialised, for scratch space that is written
// before it is read: a fresh buffer comes zeroed from the kernel anyway, and skipping a second
// zero-fill saves a pass over memory (the largest buffers reach tens of MB per million faces).
// Large ones get the huge-page advice of resize_large.
template <typename T>
class Scratch
{
  static_assert(std::is_trivially_default_constructible<T>::value &&
                  std::is_trivially_destructible<T>::value,
                "Scratch holds plain data only");

public:
  explicit Scratch(std::size_t n) : m_data(new T[n > 0 ? n : 1]), m_size(n)
  {
    advise_huge_pages(m_data.get(), n * sizeof(T));
  }
  T* data() { return m_data.get(); }
  const T* data() const { return m_data.get(); }
  T& operator[](std::size_t i) { return m_data[i]; }
  const T& operator[](std::size_t i) const { return m_data[i]; }
  std::size_t size() const { return m_size; }

private:
  std::unique_ptr<T[]> m_data;
  std::size_t m_size;
};

} // namespace internal
} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_INTERNAL_PARALLEL_H
