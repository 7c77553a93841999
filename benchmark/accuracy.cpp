// Accuracy benchmark for one model: runs Scheme I, Scheme II, the guided method, UNF, BMF and PMC with their
// defaults and over a parameter grid, and appends the results to CSV files.
//
//   accuracy --label NAME --clean CLEAN (--noisy NOISY | --noise gaussian|impulsive|normal|mixed --level L --seed S)
//            [--grid quick|full|none] [--draws N] --out DIR
//
// --draws N (generated noise only): afterwards, the three methods' defaults with and without the
// repair on N draws of the same noise, the seeds S + 1000 j for j = 0 .. N - 1 (draw 0 is the
// case itself), one row per draw and method in DIR/draws.csv, and per method the mean, the
// standard deviation and the range of the ratio of E_v with the repair to E_v without it: how
// much of a change seen on one draw is the draw's.
//
// --grid none: this package's three methods at their defaults only, with and without the repair
// (no grid, no baselines), for a quick look at what a change of the defaults does.
//
// DIR/table.csv gets two rows per method: its defaults, and the grid point of least E_v (re-run
// alone, so that its time is that of one plain run); and, for the three methods of this package,
// a third: the defaults with repair_fold_overs(false) (setting "defaults-keep-fold-overs"). Each
// case has two rows more: the noisy input (setting "input") and the ground truth scored as an
// output (setting "truth"; E_v and flipped faces 0, its own folded faces).
// DIR/grid.csv gets every grid point.
#include "baselines.h"
#include "noise_kinds.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Mesh_denoising/add_noise.h>
#include <CGAL/Mesh_denoising/denoise_mesh.h>
#include <CGAL/Mesh_denoising/metrics.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace MD = CGAL::Mesh_denoising;
namespace MDI = CGAL::Mesh_denoising::internal;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string fmt(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

// One configuration of one method: `run` denoises a copy of the noisy mesh in place. `grid_run`,
// if set, gives the same result faster by sharing work between grid points; it is used for the
// grid scan only, so that every reported time is that of a plain run.
struct Config
{
  std::string method, params;
  std::function<void(Mesh&)> run;
  std::function<void(Mesh&)> grid_run = {};
};

struct Context
{
  std::string label, model, noise;
  Mesh noisy, clean;
  double mel = 0; // of the clean mesh
  std::unique_ptr<MD::Ground_truth<Kernel, Mesh>> truth;
};

struct Scores
{
  double ev = 0, msae = 0, angle = 0, hausdorff = 0, time = 0;
  std::size_t flips = 0, folded = 0;
};

Scores score(const Context& c, const Mesh& m, double time, bool with_hausdorff)
{
  Scores s;
  s.ev = c.truth->vertex_error(m);
  const MD::Normal_error ne = MD::normal_error<Kernel>(m, c.clean);
  s.msae = ne.msae;
  s.angle = ne.mean_angle;
  s.flips = ne.flipped;
  s.folded = MD::count_folded_faces(m);
  s.time = time;
  if(with_hausdorff)
    s.hausdorff = MD::Hausdorff_distance(m, c.clean);
  return s;
}

Scores run_config(const Context& c, const Config& cfg, bool with_hausdorff, bool in_grid = false)
{
  Mesh m = c.noisy;
  const auto t = Clock::now();
  (in_grid && cfg.grid_run ? cfg.grid_run : cfg.run)(m);
  const double time = seconds(t);
  return score(c, m, time, with_hausdorff);
}

void append_row(const std::string& path, const std::string& header, const std::string& row)
{
  const bool fresh = !std::filesystem::exists(path);
  std::ofstream out(path, std::ios::app);
  if(fresh)
    out << header << "\n";
  out << row << "\n";
}

const char* table_header =
  "case,model,noise,faces,method,setting,E_v,E_v_over_mel,MSAE,mean_angle_deg,flipped,folded,"
  "hausdorff_over_mel,time_s,parameters";

void write_table_row(const std::string& dir, const Context& c, const Config& cfg,
                     const std::string& setting, const Scores& s)
{
  std::ostringstream row;
  row << c.label << "," << c.model << "," << c.noise << "," << num_faces(c.noisy) << ","
      << cfg.method << "," << setting << "," << s.ev << "," << s.ev / c.mel << "," << s.msae << ","
      << s.angle << "," << s.flips << "," << s.folded << "," << s.hausdorff / c.mel << "," << s.time << ",\""
      << cfg.params << "\"";
  append_row(dir + "/table.csv", table_header, row.str());
}

// ---------------------------------------------------------------------------------------------
// The methods. Each returns its default configuration and its grid.

struct Method
{
  Config defaults;
  std::vector<Config> grid;
  // whether the defaults compete with the grid for "tuned"; not where they may run another
  // method than the grid's (Scheme I's defaults choose the guidance)
  bool defaults_compete = true;
};

template <typename T>
std::vector<T> pick(bool quick, std::initializer_list<T> q, std::initializer_list<T> f)
{
  return quick ? std::vector<T>(q) : std::vector<T>(f);
}

const char* name(MD::Face_neighborhood n) { return n == MD::Face_neighborhood::vertex ? "vertex" : "edge"; }

// Scheme I: its defaults (which choose the guidance from the noise level of `noisy`: named in
// their parameters), and the plain filter's grid.
Method scheme_one(bool quick, const Mesh& noisy)
{
  Method m;
  const MD::Automatic_parameters a = MD::automatic_parameters(noisy);
  const bool guided = a.guidance == MD::Guidance::patch;
  m.defaults = {"Scheme I", "defaults: sigma_s=automatic K=automatic T=" +
                              fmt(MDI::default_vertex_iterations) + " nb=" + name(MDI::default_neighborhood) +
                              " recompute=" + (MDI::default_recompute_weights ? "yes" : "no") +
                              (guided ? (a.piecewise_planar ? " -> guided (piecewise planar)"
                                                            : " -> guided (noise level >= 0.28)")
                                      : ""),
                [](Mesh& x) { MD::denoise_mesh(x); }};
  m.defaults_compete = !guided;
  for(auto nb : quick ? std::vector<MD::Face_neighborhood>{MD::Face_neighborhood::vertex}
                      : std::vector<MD::Face_neighborhood>{MD::Face_neighborhood::vertex, MD::Face_neighborhood::edge})
    for(double ss : pick(quick, {0.3, 0.5}, {0.2, 0.3, 0.4, 0.5, 0.6, 1.0}))
      for(bool rec : {false, true})
        for(int K : pick(quick, {5, 20}, {1, 2, 3, 5, 10, 20, 40}))
          for(int T : pick(quick, {10}, {10, 20}))
          {
            // the grid's extension (sigma_s 1.0, K 1 and 2) with recomputed weights only
            if((ss > 0.6 || K < 3) && !rec)
              continue;
            const auto np = MD::parameters::guidance(MD::Guidance::none).sigma_s(ss).number_of_iterations(K).recompute_weights(rec)
                              .face_neighborhood(nb).number_of_vertex_iterations(T);
            m.grid.push_back({"Scheme I",
                              "sigma_s=" + fmt(ss) + " K=" + fmt(K) + " T=" + fmt(T) + " nb=" + name(nb) +
                                " recompute=" + (rec ? "yes" : "no"),
                              [np](Mesh& x) { MD::denoise_mesh(x, np); }});
          }
  return m;
}

Method scheme_two(bool quick)
{
  Method m;
  m.defaults = {"Scheme II", "defaults: sigma_s=automatic lambda=automatic T=" +
                               fmt(MDI::default_vertex_iterations) +
                               " nb=" + name(MDI::default_neighborhood),
                [](Mesh& x) { MD::denoise_mesh(x, MD::parameters::scheme(MD::Scheme::global)); }};
  // the paper uses N_II for every Scheme II result; the filtered normals are shared by the
  // vertex-iteration counts of the grid
  using Normals = std::vector<Vector>;
  auto cache = std::make_shared<std::map<std::string, Normals>>();
  for(double ss : pick(quick, {0.3, 0.5}, {0.2, 0.3, 0.4, 0.5, 0.6}))
    for(double lambda : pick(quick, {0.01, 0.001}, {0.1, 0.03, 0.01, 0.003, 0.001, 0.0003}))
      for(int T : pick(quick, {10}, {10, 20}))
      {
        const auto np = MD::parameters::scheme(MD::Scheme::global).sigma_s(ss).lambda(lambda)
                          .number_of_vertex_iterations(T);
        const std::string key = fmt(ss) + "/" + fmt(lambda);
        auto grid_run = [np, key, cache](Mesh& x) {
          auto it = cache->find(key);
          if(it == cache->end())
          {
            Normals n(num_faces(x));
            MD::filter_face_normals_global(x, CGAL::make_property_map(n), np);
            it = cache->emplace(key, std::move(n)).first;
          }
          MD::update_vertex_positions(x, CGAL::make_property_map(it->second), np);
        };
        m.grid.push_back({"Scheme II", "sigma_s=" + fmt(ss) + " lambda=" + fmt(lambda) + " T=" + fmt(T) + " nb=vertex",
                          [np](Mesh& x) { MD::denoise_mesh(x, np); }, grid_run});
      }
  return m;
}

// The guided method (Zhang et al. 2015): guidance(Guidance::patch) alone, whose number of rounds
// the noise level of `noisy` chooses (named with the level in the defaults' parameters); a grid
// around its defaults (local scheme, interleaved, radius neighbourhood); and, in the full grid,
// the rounds alone at the defaults' sigma_s and T ("rounds" points, guided_rounds.md).
Method guided(bool quick, const Mesh& noisy)
{
  Method m;
  const auto patch = MD::parameters::guidance(MD::Guidance::patch);
  const MD::Automatic_parameters a = MD::automatic_parameters(noisy, patch);
  m.defaults = {"Guided", "defaults: guidance=patch sigma_s=" + fmt(MDI::guided_sigma_s) +
                            " K=" + fmt(a.number_of_iterations) + "(nu=" + fmt(a.noise_level) +
                            ") T=" + fmt(MDI::guided_vertex_iterations) + " nb=radius r=" +
                            fmt(MDI::guided_radius_factor) + "*sigma interleave=yes",
                [](Mesh& x) { MD::denoise_mesh(x, MD::parameters::guidance(MD::Guidance::patch)); }};
  if(!quick)
    for(int K : {3, 5, 7, 10, 14, 20, 30, 40})
    {
      const auto np = patch.number_of_iterations(K);
      m.grid.push_back({"Guided", "rounds: guidance=patch sigma_s=" + fmt(MDI::guided_sigma_s) +
                                    " K=" + fmt(K) + " T=" + fmt(MDI::guided_vertex_iterations) +
                                    " nb=radius interleave=yes",
                        [np](Mesh& x) { MD::denoise_mesh(x, np); }});
    }
  for(double ss : pick(quick, {0.3, 0.5}, {0.25, 0.3, 0.35, 0.45, 0.6}))
    for(int K : pick(quick, {20}, {10, 20, 30}))
      for(int T : pick(quick, {5}, {3, 5, 10}))
      {
        const auto np = MD::parameters::guidance(MD::Guidance::patch).sigma_s(ss)
                          .number_of_iterations(K).number_of_vertex_iterations(T);
        m.grid.push_back({"Guided",
                          "guidance=patch sigma_s=" + fmt(ss) + " K=" + fmt(K) + " T=" + fmt(T) +
                            " nb=radius interleave=yes",
                          [np](Mesh& x) { MD::denoise_mesh(x, np); }});
      }
  return m;
}

// Runs a baseline on the flat form of `x` and writes the positions back.
template <typename F>
void on_flat(Mesh& x, bool vertex_neighborhood, F f)
{
  MDI::Settings s;
  s.neighborhood = vertex_neighborhood ? MD::Face_neighborhood::vertex : MD::Face_neighborhood::edge;
  MDI::Problem p = MDI::read_problem(x, s, MD::parameters::default_values(), true);
  std::vector<MDI::Vec3> pts = p.mesh.points;
  f(p, pts);
  MDI::write_points(x, p.mesh, pts, MD::parameters::default_values());
}

Method unf(bool quick)
{
  auto make = [](double thr, int K, int T, bool vnb) {
    return [=](Mesh& x) {
      on_flat(x, vnb, [&](MDI::Problem& p, std::vector<MDI::Vec3>& pts) {
        const std::vector<MDI::Vec3> n = baselines::unf_normals(p.field, thr, unsigned(K));
        MDI::update_vertices(p.mesh, n, MDI::Vertex_update{unsigned(T)}, pts, MDI::Progress{});
      });
    };
  };
  Method m;
  m.defaults = {"UNF", "defaults: T_threshold=0.5 K=10 T=20 nb=vertex", make(0.5, 10, 20, true)};
  for(bool vnb : quick ? std::vector<bool>{true} : std::vector<bool>{true, false})
    for(double thr : pick(quick, {0.5, 0.7}, {0.3, 0.5, 0.7, 0.9}))
      for(int K : pick(quick, {5, 20}, {3, 5, 10, 20, 40}))
        for(int T : pick(quick, {10}, {10, 20}))
          m.grid.push_back({"UNF",
                            "T_threshold=" + fmt(thr) + " K=" + fmt(K) + " T=" + fmt(T) + " nb=" + (vnb ? "vertex" : "edge"),
                            make(thr, K, T, vnb)});
  return m;
}

Method bmf(bool quick, double mel)
{
  auto make = [mel](double c, int iterations) {
    return [=](Mesh& x) {
      on_flat(x, true, [&](MDI::Problem& p, std::vector<MDI::Vec3>& pts) {
        const MDI::Csr vn = baselines::vertex_neighbors(p.mesh);
        for(int i = 0; i < iterations; ++i)
          baselines::bmf_iteration(p.mesh, vn, c * mel, pts);
      });
    };
  };
  Method m;
  m.defaults = {"BMF", "defaults: sigma_c=1*mel iterations=3", make(1.0, 3)};
  for(double c : pick(quick, {1.0, 2.0}, {0.5, 1.0, 1.5, 2.0}))
    for(int it : pick(quick, {1, 3}, {1, 2, 3, 5, 8}))
      m.grid.push_back({"BMF", "sigma_c=" + fmt(c) + "*mel iterations=" + fmt(it), make(c, it)});
  return m;
}

Method pmc(bool quick, double mel)
{
  auto make = [mel](double c, int iterations) {
    return [=](Mesh& x) {
      auto border = x.add_property_map<Mesh::Vertex_index, bool>("v:border", false).first;
      for(auto v : vertices(x))
        border[v] = CGAL::is_border(v, x) ? true : false;
      PMP::smooth_shape(x, c * mel * mel,
                        CGAL::parameters::number_of_iterations(iterations).vertex_is_constrained_map(border));
      x.remove_property_map(border);
    };
  };
  Method m;
  m.defaults = {"PMC (smooth_shape)", "defaults: time=0.1*mel^2 iterations=1", make(0.1, 1)};
  for(double c : pick(quick, {0.03, 0.1}, {0.01, 0.03, 0.1, 0.3, 1.0}))
    for(int it : pick(quick, {1, 3}, {1, 2, 3}))
      m.grid.push_back({"PMC (smooth_shape)", "time=" + fmt(c) + "*mel^2 iterations=" + fmt(it), make(c, it)});
  return m;
}

Mesh read_mesh(const std::string& path)
{
  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(path, m) || num_faces(m) == 0 || !CGAL::is_triangle_mesh(m))
    throw std::runtime_error("cannot read a triangle mesh from " + path);
  return m;
}

} // namespace

int main(int argc, char** argv)
{
  try
  {
    Context c;
    std::string clean, noisy, noise_kind, out = ".", grid = "full";
    double level = 0;
    unsigned long seed = 1;
    int draws = 0;
    for(int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if(i + 1 >= argc)
          throw std::runtime_error(a + " needs a value");
        return argv[++i];
      };
      if(a == "--label") c.label = next();
      else if(a == "--clean") clean = next();
      else if(a == "--noisy") noisy = next();
      else if(a == "--noise") noise_kind = next();
      else if(a == "--level") level = std::stod(next());
      else if(a == "--seed") seed = std::stoul(next());
      else if(a == "--grid") grid = next();
      else if(a == "--out") out = next();
      else if(a == "--draws") draws = std::stoi(next());
      else throw std::runtime_error("unknown option " + a);
    }
    if(c.label.empty() || clean.empty() || (noisy.empty() == noise_kind.empty()))
      throw std::runtime_error("usage: accuracy --label NAME --clean CLEAN (--noisy NOISY | --noise KIND --level L --seed S) [--grid quick|full|none] --out DIR");
    if(draws < 0 || (draws > 0 && !noisy.empty()))
      throw std::runtime_error("--draws needs a count of at least 1 and --noise");
    c.clean = read_mesh(clean);
    c.model = std::filesystem::path(clean).stem().string();
    // the noisy mesh of one seed
    auto add = [&](Mesh& m, unsigned long s) { add_benchmark_noise(m, noise_kind, level, s); };
    if(!noisy.empty())
    {
      c.noisy = read_mesh(noisy);
      c.noise = "public";
      if(num_vertices(c.noisy) != num_vertices(c.clean) || num_faces(c.noisy) != num_faces(c.clean))
        throw std::runtime_error("the noisy and clean meshes differ in size");
    }
    else
    {
      c.noisy = c.clean;
      add(c.noisy, seed);
      c.noise = noise_kind + " " + fmt(level);
    }
    c.mel = MD::mean_edge_length(c.clean);
    c.truth = std::make_unique<MD::Ground_truth<Kernel, Mesh>>(c.clean);
    std::filesystem::create_directories(out);
    const bool quick = grid == "quick" || grid == "none";
    const bool defaults_only = grid == "none"; // this package's three methods, their defaults only

    const Scores input = score(c, c.noisy, 0.0, true);
    write_table_row(out, c, Config{"(noisy input)", "", {}}, "input", input);
    // the clean mesh scored as an output: its folded faces are those the fold test finds in the
    // shape itself (thin fins, a kink between two slivers), which a result that matched the
    // ground truth would keep
    write_table_row(out, c, Config{"(ground truth)", "", {}}, "truth", score(c, c.clean, 0.0, false));

    const auto t_all = Clock::now();
    std::vector<Method> methods{scheme_one(quick, c.noisy), scheme_two(quick), guided(quick, c.noisy)};
    if(!defaults_only)
      for(Method m : {unf(quick), bmf(quick, c.mel), pmc(quick, c.mel)})
        methods.push_back(std::move(m));
    std::vector<double> defaults_ev; // per method, E_v of its defaults on this case's noise
    for(const Method& m : methods)
    {
      const auto t_method = Clock::now();
      const Scores d = run_config(c, m.defaults, true);
      defaults_ev.push_back(d.ev);
      write_table_row(out, c, m.defaults, "defaults", d);
      if(defaults_only)
        continue;
      // the defaults compete too (where they run the grid's method), so that "tuned" is never
      // worse than "defaults"
      double best = m.defaults_compete ? d.ev : HUGE_VAL;
      const Config* best_cfg = &m.defaults;
      for(const Config& cfg : m.grid)
      {
        const Scores s = run_config(c, cfg, false, true);
        append_row(out + "/grid.csv", "case,method,parameters,E_v_over_mel,mean_angle_deg,time_s",
                   c.label + "," + cfg.method + ",\"" + cfg.params + "\"," + fmt(s.ev / c.mel) + "," +
                     fmt(s.angle) + "," + fmt(s.time));
        if(s.ev < best)
        {
          best = s.ev;
          best_cfg = &cfg;
        }
      }
      const Scores b = run_config(c, *best_cfg, true);
      write_table_row(out, c, *best_cfg, "tuned", b);
      std::printf("%-28s %-20s E_v/mel: input %.4f  defaults %.4f  tuned %.4f  (%s; %zu points, %.1f s)\n",
                  c.label.c_str(), m.defaults.method.c_str(), input.ev / c.mel, d.ev / c.mel,
                  b.ev / c.mel, best_cfg->params.c_str(), m.grid.size(), seconds(t_method));
    }
    // the same defaults without the fold-over repair
    const std::vector<Config> keeping{
      Config{"Scheme I", "defaults repair_fold_overs=false",
             [](Mesh& x) { MD::denoise_mesh(x, MD::parameters::repair_fold_overs(false)); }},
      Config{"Scheme II", "defaults repair_fold_overs=false",
             [](Mesh& x) {
               MD::denoise_mesh(x, MD::parameters::scheme(MD::Scheme::global).repair_fold_overs(false));
             }},
      Config{"Guided", "defaults repair_fold_overs=false", [](Mesh& x) {
               MD::denoise_mesh(x, MD::parameters::guidance(MD::Guidance::patch).repair_fold_overs(false));
             }}};
    std::vector<double> keeping_ev; // the same without the repair
    for(const Config& cfg : keeping)
    {
      const Scores k = run_config(c, cfg, false);
      keeping_ev.push_back(k.ev);
      write_table_row(out, c, cfg, "defaults-keep-fold-overs", k);
    }
    // the repair's ratio on other draws of the same noise (methods[0..2] are this package's)
    for(std::size_t k = 0; draws > 0 && k < keeping.size(); ++k)
    {
      std::vector<double> ratios;
      for(int j = 0; j < draws; ++j)
      {
        const unsigned long s = seed + 1000ul * unsigned(j);
        double ew = defaults_ev[k], eo = keeping_ev[k]; // draw 0: the runs above
        if(j > 0)
        {
          Mesh with = c.clean;
          add(with, s);
          Mesh without = with;
          methods[k].defaults.run(with);
          keeping[k].run(without);
          ew = c.truth->vertex_error(with);
          eo = c.truth->vertex_error(without);
        }
        ratios.push_back(ew / eo);
        append_row(out + "/draws.csv", "case,method,draw,seed,E_v_over_mel_with,E_v_over_mel_without,ratio",
                   c.label + "," + keeping[k].method + "," + std::to_string(j) + "," + std::to_string(s) +
                     "," + fmt(ew / c.mel) + "," + fmt(eo / c.mel) + "," + fmt(ew / eo));
      }
      double mean = 0;
      for(double r : ratios)
        mean += r;
      mean /= double(draws);
      double var = 0;
      for(double r : ratios)
        var += (r - mean) * (r - mean);
      const double sd = draws > 1 ? std::sqrt(var / double(draws - 1)) : 0.0;
      std::printf("%-28s %-10s repair / without over %d draws: this draw %.4f, mean %.4f, sd %.4f, "
                  "range %.4f to %.4f\n",
                  c.label.c_str(), keeping[k].method.c_str(), draws, ratios[0], mean, sd,
                  *std::min_element(ratios.begin(), ratios.end()),
                  *std::max_element(ratios.begin(), ratios.end()));
    }
    std::printf("%-28s done in %.1f s\n", c.label.c_str(), seconds(t_all));
    return 0;
  }
  catch(const std::exception& e)
  {
    std::fprintf(stderr, "accuracy: %s\n", e.what());
    return 1;
  }
}
