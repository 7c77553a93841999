// The machine's limits, for judging the kernels' times: streaming bandwidth (a triad loop), the
// latency of a dependent load (pointer chasing in a random cycle), and a plain gather over a CSR
// neighbour list shaped like the normal filter's (fixed weights), from which the floor of one
// normal iteration is estimated. Prints one "name,value,unit" line per figure.
//
//   machine [FACES] [NEIGHBOURS]     (defaults: 100000 faces, 13 neighbours each)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t)
{
  return std::chrono::duration<double>(Clock::now() - t).count();
}

template <typename F>
double best_of(int runs, F&& f)
{
  double best = 1e300;
  for(int r = 0; r < runs; ++r)
  {
    const auto t = Clock::now();
    f();
    best = std::min(best, seconds_since(t));
  }
  return best;
}

} // namespace

int main(int argc, char** argv)
{
  const std::size_t faces = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 100000;
  const std::size_t degree = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 13;

  // triad a = b + s c over arrays far larger than the caches: 3 x 8 bytes per element moved
  {
    const std::size_t n = std::size_t(1) << 25; // 32M doubles, 256 MB per array
    std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
    const double s = 1.5;
    const double t = best_of(5, [&] {
      for(std::size_t i = 0; i < n; ++i)
        a[i] = b[i] + s * c[i];
    });
    std::printf("triad bandwidth,%.2f,GB/s\n", 3.0 * 8.0 * double(n) / t / 1e9);
    if(a[n / 2] != 4.0)
      return 1;
  }

  // dependent loads: follow a random cycle through 64M indices (256 MB)
  {
    const std::size_t n = std::size_t(1) << 26;
    std::vector<std::uint32_t> next(n);
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::shuffle(order.begin(), order.end(), std::mt19937_64(1));
    for(std::size_t i = 0; i < n; ++i)
      next[order[i]] = order[(i + 1) % n];
    const std::size_t steps = 20000000;
    std::uint32_t at = 0;
    const double t = best_of(3, [&] {
      for(std::size_t s = 0; s < steps; ++s)
        at = next[at];
    });
    std::printf("dependent load latency,%.1f,ns\n", t / double(steps) * 1e9);
    if(at == 0xffffffffu)
      return 1;
  }

  // the filter's gather with fixed weights, on a neighbour list with locality like a mesh's
  // (neighbours within a window around the face), double normals
  {
    std::vector<std::uint32_t> offsets(faces + 1), items(faces * degree);
    std::vector<double> w(faces * degree, 0.07);
    std::mt19937_64 rng(2);
    for(std::size_t i = 0; i < faces; ++i)
    {
      offsets[i + 1] = std::uint32_t((i + 1) * degree);
      for(std::size_t k = 0; k < degree; ++k)
      {
        const long j = long(i) + long(rng() % 400) - 200;
        items[i * degree + k] = std::uint32_t(std::clamp(j, 0L, long(faces) - 1));
      }
    }
    struct V { double x, y, z; };
    std::vector<V> n(faces, V{0.0, 0.0, 1.0}), m(faces);
    const double t = best_of(20, [&] {
      for(std::size_t i = 0; i < faces; ++i)
      {
        V s{0, 0, 0};
        for(std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k)
        {
          const V& v = n[items[k]];
          s.x += w[k] * v.x;
          s.y += w[k] * v.y;
          s.z += w[k] * v.z;
        }
        const double l = 1.0 / std::sqrt(s.x * s.x + s.y * s.y + s.z * s.z);
        m[i] = V{s.x * l, s.y * l, s.z * l};
      }
      n.swap(m);
    });
    // streamed per iteration: offsets, items, weights; normals read (once, if the window stays
    // in cache) and written
    const double bytes = double(faces + 1) * 4 + double(faces * degree) * (4 + 8) +
                         2.0 * double(faces) * 24;
    std::printf("normal iteration (plain gather),%.2f,ms\n", t * 1e3);
    std::printf("normal iteration bytes,%.1f,MB\n", bytes / 1e6);
    if(!(n[0].z > 0))
      return 1;
  }
  return 0;
}
