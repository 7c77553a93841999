// Timing against model size, stage by stage, for one mesh and one scheme per process (so that
// the peak memory is this run's own):
//
//   scaling MESH [--subdivide N] [--scheme local|global|guided] [--repeat R] [--label NAME]
//           [--threads T] [--fixed-weights 0|1] [--repair-fold-overs 0|1] [--rounds K]
//
// The mesh is Loop-subdivided N times, perturbed with seeded Gaussian noise (0.2 x mean edge
// length, seed 1), then denoised with the vertex neighbourhood, sigma_s = 0.35, 20 normal
// iterations with the range weights recomputed each time (local; --fixed-weights 1: measured
// once) or lambda = 0.01 (global), and 10 vertex iterations; or (guided) with the guided method
// at its defaults (guidance(Guidance::patch) alone; --rounds K fixes its number of rounds, which
// the defaults choose from the noise level, so that every size does the same work per face:
// scheme "guided-K"); with the fold-over repair unless
// --repair-fold-overs 0; on T threads (default 1; with
// CGAL::Parallel_if_available_tag, so T > 1 needs TBB). Prints CSV rows
//   label,faces,scheme,threads,stage,seconds,rss_after_load_mb,peak_rss_mb
// (scheme: local, local-fixed, global, guided or guided-K)
// with the median over R runs of each stage, then of the whole library call (`denoise_mesh`,
// stage "library call"), which is what a user's program pays.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Mesh_denoising/add_noise.h>
#include <CGAL/Mesh_denoising/filter_face_normals.h>

#include <CGAL/Mesh_denoising/denoise_mesh.h>
#include <CGAL/Mesh_denoising/internal/schedule.h>

#if defined(CGAL_LINKED_WITH_TBB)
#include <tbb/global_control.h>
#endif

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace MD = CGAL::Mesh_denoising;
namespace MDI = CGAL::Mesh_denoising::internal;

namespace {

using Clock = std::chrono::steady_clock;

double resident_mb()
{
  std::ifstream status("/proc/self/status");
  std::string key;
  while(status >> key)
  {
    if(key == "VmRSS:")
    {
      double kb = 0;
      status >> kb;
      return kb / 1024.0;
    }
    std::getline(status, key);
  }
  return 0;
}

double peak_mb()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 2)
  {
    std::fprintf(stderr, "usage: scaling MESH [--subdivide N] [--scheme local|global] [--repeat R] [--label NAME]\n");
    return 2;
  }
  int subdivide = 0, repeat = 1, threads = 1, rounds = 0;
  bool fixed_weights = false, repair = true;
  std::string scheme = "local", label = argv[1];
  for(int i = 2; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i], v = argv[i + 1];
    if(a == "--subdivide") subdivide = std::stoi(v);
    else if(a == "--scheme") scheme = v;
    else if(a == "--repeat") repeat = std::max(1, std::stoi(v));
    else if(a == "--label") label = v;
    else if(a == "--threads") threads = std::max(1, std::stoi(v));
    else if(a == "--fixed-weights") fixed_weights = v == "1";
    else if(a == "--repair-fold-overs") repair = v != "0";
    else if(a == "--rounds") rounds = std::max(0, std::stoi(v));
    else { std::fprintf(stderr, "unknown option %s\n", a.c_str()); return 2; }
  }

#if defined(CGAL_LINKED_WITH_TBB)
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
#else
  if(threads > 1)
  {
    std::fprintf(stderr, "--threads %d needs a build with TBB\n", threads);
    return 2;
  }
#endif
  const MDI::Execution exec{threads > 1};

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(argv[1], mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::fprintf(stderr, "cannot read a triangle mesh from %s\n", argv[1]);
    return 1;
  }
  if(subdivide > 0)
    CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(subdivide));
  MD::add_noise(mesh, MD::Noise::gaussian, 0.2, 1);
  const double rss_loaded = resident_mb();

  const auto np = MD::parameters::guidance(MD::Guidance::none).sigma_s(0.35)
                    .number_of_iterations(20)
                    .lambda(0.01)
                    .face_neighborhood(MD::Face_neighborhood::vertex)
                    .number_of_vertex_iterations(10)
                    .recompute_weights(!fixed_weights)
                    .repair_fold_overs(repair);
  // the guided method at its defaults, or with its rounds given
  const auto guided_defaults = MD::parameters::guidance(MD::Guidance::patch).repair_fold_overs(repair);
  const bool guided = scheme == "guided";
  auto measure = [&](const auto& guided_np) {
    const MDI::Settings s = guided ? MDI::read_settings(guided_np) : MDI::read_settings(np);

    std::map<std::string, std::vector<double>> times;
    std::vector<std::string> order;
    auto stage = [&](const std::string& name, auto&& f) {
      const auto t = Clock::now();
      f();
      if(times.find(name) == times.end())
        order.push_back(name);
      times[name].push_back(std::chrono::duration<double>(Clock::now() - t).count());
    };

    for(int r = 0; r < repeat; ++r)
    {
      Mesh m = mesh;
      MDI::Problem p;
      std::vector<MDI::Vec3> normals;
      if(guided)
        stage("read mesh and adjacency", [&] { p = MDI::read_problem(m, s, guided_np, true, exec); });
      else
        stage("read mesh and adjacency", [&] { p = MDI::read_problem(m, s, np, true, exec); });
      std::vector<MDI::Vec3> x;
      if(guided)
      {
        // the number of rounds from the noise level, then the interleaved rounds: filter (with the
        // patch guidance) and vertex update together; the stage is named with the rounds chosen
        auto solver = MDI::choose_solver(guided_np);
        MDI::Settings automatic = s;
        stage("noise level", [&] { MDI::resolve_automatic(p, automatic, exec); });
        stage("guided rounds (K=" + std::to_string(automatic.normal_iterations) + ")", [&] {
          MDI::denoise(p, automatic, solver, x, normals, MDI::Progress{}, exec);
        });
      }
      else if(scheme == "local")
      {
        std::vector<MDI::Local_weight> w;
        stage("weights", [&] {
          w = MDI::local_weights(p.field, p.sigma_s, p.sigma_c, s.recompute_weights, p.guide(), exec);
        });
        stage("normal filtering", [&] {
          MDI::iterate_local(p.field, w, p.sigma_s, s.normal_iterations, s.recompute_weights,
                             p.guide(), normals, MDI::Progress{}, exec);
        });
      }
      else
      {
        // the default solver's path: matrix-free conjugate gradient (internal/global_cg.h)
        MDI::Global_weights g;
        std::unique_ptr<MDI::Global_operator> P;
        stage("weights", [&] { g = MDI::global_weights(p.field, p.field.normals, p.sigma_s, p.sigma_c, exec); });
        stage("operator", [&] {
          P = std::make_unique<MDI::Global_operator>(p.field.neighbors, g.W, g.has_row, g.A,
                                                     s.lambda, exec);
        });
        stage("solve", [&] {
          MDI::solve_global_matrix_free(p.field, g, s.lambda, *P, MDI::Cg_settings{}, normals, exec);
        });
      }
      if(!guided)
      {
        x = p.mesh.points;
        // the repair's bounds need the noise level, which denoise_mesh measures once for the
        // automatic parameters where they are asked for, and otherwise for the repair
        MDI::Vertex_update u = s.vertex_update();
        if(u.repair_fold_overs)
          stage("noise level", [&] { u.noise_level = MDI::estimate_noise(p.mesh, exec).level; });
        stage("vertex update", [&] {
          MDI::update_vertices(p.mesh, normals, u, x, MDI::Progress{}, exec);
        });
      }
      stage("write back", [&] { MDI::write_points(m, p.mesh, x, np); });
    }
    std::vector<double> call;
    for(int r = 0; r < repeat; ++r)
    {
      Mesh m = mesh;
      const auto t = Clock::now();
      const auto scheme_np = np.scheme(scheme == "global" ? MD::Scheme::global : MD::Scheme::local);
      if(guided && threads > 1)
        MD::denoise_mesh<CGAL::Parallel_if_available_tag>(m, guided_np);
      else if(guided)
        MD::denoise_mesh<CGAL::Sequential_tag>(m, guided_np);
      else if(threads > 1)
        MD::denoise_mesh<CGAL::Parallel_if_available_tag>(m, scheme_np);
      else
        MD::denoise_mesh<CGAL::Sequential_tag>(m, scheme_np);
      call.push_back(std::chrono::duration<double>(Clock::now() - t).count());
    }
    std::sort(call.begin(), call.end());

    const double peak = peak_mb();
    const std::string variant = scheme == "local" && fixed_weights ? "local-fixed"
                                : guided && rounds > 0             ? "guided-" + std::to_string(rounds)
                                                                   : scheme;
    double total = 0;
    for(const std::string& name : order)
    {
      std::vector<double>& t = times[name];
      std::sort(t.begin(), t.end());
      const double median = t[t.size() / 2];
      total += median;
      std::printf("%s,%zu,%s,%d,%s,%.6f,%.1f,%.1f\n", label.c_str(), num_faces(mesh), variant.c_str(),
                  threads, name.c_str(), median, rss_loaded, peak);
    }
    std::printf("%s,%zu,%s,%d,stages,%.6f,%.1f,%.1f\n", label.c_str(), num_faces(mesh),
                variant.c_str(), threads, total, rss_loaded, peak);
    std::printf("%s,%zu,%s,%d,library call,%.6f,%.1f,%.1f\n", label.c_str(), num_faces(mesh),
                variant.c_str(), threads, call[call.size() / 2], rss_loaded, peak_mb());
    return 0;
  };
  return rounds > 0 ? measure(guided_defaults.number_of_iterations(rounds)) : measure(guided_defaults);
}
