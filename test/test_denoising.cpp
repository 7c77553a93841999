// Behaviour of the filters on Surface_mesh: accuracy against ground truth, invariants, boundaries,
// constraints, cancellation and parameter validation.
#include "check.h"

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>

#include <CGAL/Mesh_denoising/add_noise.h>
#include <CGAL/Mesh_denoising/denoise_mesh.h>
#include <CGAL/Mesh_denoising/folded_faces.h>
#include <CGAL/Mesh_denoising/metrics.h>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <filesystem>
#include <iomanip>
#include <string>
#include <tuple>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace MD = CGAL::Mesh_denoising;
namespace params = CGAL::Mesh_denoising::parameters;

namespace {

const std::string shipped = MESH_DENOISING_DATA_DIR;
const std::string shared = MESH_DENOISING_SHARED_DATA_DIR;

Mesh load(const std::string& path)
{
  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(path, m) || num_faces(m) == 0)
  {
    std::cerr << "cannot read " << path << std::endl;
    std::exit(1);
  }
  return m;
}

// the same vertices at bit-identical positions
bool same_points(const Mesh& a, const Mesh& b)
{
  if(num_vertices(a) != num_vertices(b))
    return false;
  for(auto v : vertices(a))
    if(a.point(v) != b.point(v))
      return false;
  return true;
}

bool all_finite(const Mesh& m)
{
  for(auto v : vertices(m))
  {
    const Point& p = m.point(v);
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      return false;
  }
  return true;
}

template <typename NormalMap>
double max_unit_deviation(const Mesh& m, NormalMap normals)
{
  double worst = 0;
  for(auto f : faces(m))
  {
    const double l = std::sqrt(normals[f].squared_length());
    worst = std::isfinite(l) ? std::max(worst, std::abs(l - 1.0)) : 1e300;
  }
  return worst;
}

struct Errors
{
  double ev, angle;
};

// `m` with every point scaled by `factor` about the origin (for the scale-invariance checks).
Mesh scaled_about_origin(const Mesh& m, double factor)
{
  Mesh s = m;
  for(auto v : vertices(s))
    s.point(v) = CGAL::ORIGIN + factor * (m.point(v) - CGAL::ORIGIN);
  return s;
}

Errors errors(const Mesh& m, const Mesh& truth)
{
  return {MD::vertex_error<Kernel>(m, truth) / MD::mean_edge_length(truth),
          MD::normal_error<Kernel>(m, truth).mean_angle};
}

// Denoises `noisy` with `scheme` and checks that both errors drop below the given fractions.
template <typename NP>
void check_improves(const std::string& name, const Mesh& noisy, const Mesh& truth, const NP& np,
                    MD::Scheme scheme, double ev_factor, double angle_factor)
{
  const Errors before = errors(noisy, truth);
  Mesh m = noisy;
  auto normals = m.add_property_map<Mesh::Face_index, Vector>("f:n").first;
  CHECK(MD::denoise_mesh(m, np.scheme(scheme).face_normal_map(normals)));
  const Errors after = errors(m, truth);
  std::cout << std::setprecision(4) << "  " << name << " "
            << (scheme == MD::Scheme::local ? "local " : "global") << ": E_v/mel " << before.ev
            << " -> " << after.ev << ", mean angle " << before.angle << " -> " << after.angle
            << " deg" << std::endl;
  CHECK(all_finite(m));
  CHECK(max_unit_deviation(m, normals) < 1e-12);
  CHECK(after.ev < ev_factor * before.ev);
  CHECK(after.angle < angle_factor * before.angle);
}

// At 0.3-0.4 mel of noise, both schemes must cut both errors below 40%, with the defaults (which
// choose the guided method at this noise level, in the local scheme), with the plain filter's
// defaults and with settings of the paper's range for this noise level.
void check_noisy_pair(const std::string& name, const Mesh& noisy, const Mesh& truth)
{
  check_improves(name + " defaults", noisy, truth, params::default_values(), MD::Scheme::local, 0.4, 0.4);
  check_improves(name + " defaults", noisy, truth, params::default_values(), MD::Scheme::global, 0.4, 0.4);
  const auto plain = params::guidance(MD::Guidance::none);
  check_improves(name + " plain defaults", noisy, truth, plain, MD::Scheme::local, 0.4, 0.4);
  check_improves(name + " plain sigma_s=0.35 K=20 recomputed", noisy, truth,
                 plain.sigma_s(0.35).number_of_iterations(20).recompute_weights(true),
                 MD::Scheme::local, 0.4, 0.4);
  check_improves(name + " sigma_s=0.35 lambda=0.001", noisy, truth,
                 params::sigma_s(0.35).lambda(0.001), MD::Scheme::global, 0.4, 0.4);
  check_improves(name + " guided defaults", noisy, truth, params::guidance(MD::Guidance::patch),
                 MD::Scheme::local, 0.4, 0.4);
}

// The noise estimate that automatic_parameters reported, as the K rule takes it.
MD::internal::Noise_estimate noise_of(const MD::Automatic_parameters& a)
{
  MD::internal::Noise_estimate n;
  n.level = a.noise_level;
  n.tail = a.noise_tail;
  n.isolated = a.isolated_outliers;
  return n;
}

bool have_shared_data()
{
  if(std::filesystem::exists(shared + "/noisy/fandisk_gd-0.3.obj"))
    return true;
  std::cout << "  skipped: the shared data folder " << shared << " is not there" << std::endl;
  return false;
}

} // namespace

TEST_CASE(shipped_fandisk_improves)
{
  const Mesh truth = load(shipped + "/fandisk.off");
  const Mesh noisy = load(shipped + "/fandisk_noisy.off");
  check_noisy_pair("fandisk_noisy (shipped, 0.3 mel)", noisy, truth);
  return 0;
}

TEST_CASE(public_pairs_improve)
{
  if(!have_shared_data())
    return test::skipped;
  for(const char* name : {"fandisk_gd-0.3", "block_gd-0.4"})
  {
    const std::string base = std::string(name).substr(0, std::string(name).find('_'));
    const Mesh truth = load(shared + "/clean/" + base + ".obj");
    const Mesh noisy = load(shared + "/noisy/" + std::string(name) + ".obj");
    check_noisy_pair(name, noisy, truth);
  }
  return 0;
}

TEST_CASE(open_boundary_and_constrained_vertices_stay)
{
  Mesh m = load(shipped + "/cylinder.off");
  CHECK(!CGAL::is_closed(m));
  MD::add_gaussian_noise(m, 0.2, 7);
  const Mesh before = m;
  std::size_t boundary = 0;
  for(auto v : vertices(m))
    boundary += CGAL::is_border(v, m) ? 1 : 0;
  CHECK(boundary > 0);

  // constrain every 10th interior vertex
  auto constrained = m.add_property_map<Mesh::Vertex_index, bool>("v:c", false).first;
  std::size_t k = 0;
  for(auto v : vertices(m))
    if(!CGAL::is_border(v, m) && (k++ % 10 == 0))
      constrained[v] = true;

  for(MD::Guidance guidance : {MD::Guidance::none, MD::Guidance::patch})
  for(MD::Scheme scheme : {MD::Scheme::local, MD::Scheme::global})
  {
    Mesh r = m;
    auto c = r.property_map<Mesh::Vertex_index, bool>("v:c").first;
    CHECK(MD::denoise_mesh(r, params::vertex_is_constrained_map(c).scheme(scheme).guidance(guidance)));
    std::size_t moved_fixed = 0, moved_free = 0;
    for(auto v : vertices(r))
    {
      const bool same = r.point(v) == before.point(v);
      if(CGAL::is_border(v, r) || c[v])
        moved_fixed += same ? 0 : 1;
      else
        moved_free += same ? 0 : 1;
    }
    CHECK(moved_fixed == 0);
    CHECK(moved_free > num_vertices(r) / 2); // the filter did run
    CHECK(all_finite(r));
  }
  return 0;
}

TEST_CASE(lambda_one_returns_input_normals)
{
  Mesh m = load(shipped + "/fandisk_noisy.off");
  auto out = m.add_property_map<Mesh::Face_index, Vector>("f:out").first;
  CHECK(MD::filter_face_normals_global(m, out, params::lambda(1.0)));
  double worst = 0;
  for(auto f : faces(m))
  {
    const auto h = halfedge(f, m);
    Vector n = CGAL::normal(m.point(source(h, m)), m.point(target(h, m)),
                            m.point(target(next(h, m), m)));
    n = n / std::sqrt(n.squared_length());
    worst = std::max(worst, std::sqrt((n - out[f]).squared_length()));
  }
  std::cout << "  max |n - n0| at lambda = 1: " << worst << std::endl;
  CHECK(worst < 1e-9);
  return 0;
}

TEST_CASE(face_area_map_is_used)
{
  Mesh m = load(shipped + "/fandisk_noisy.off");
  auto area = m.add_property_map<Mesh::Face_index, double>("f:area", 0.0).first;
  for(auto f : faces(m))
  {
    const auto h = halfedge(f, m);
    area[f] = std::sqrt(CGAL::squared_area(m.point(source(h, m)), m.point(target(h, m)),
                                           m.point(target(next(h, m), m))));
  }
  auto constant = m.add_property_map<Mesh::Face_index, double>("f:one", 1.0).first;
  auto own = m.add_property_map<Mesh::Face_index, Vector>("f:own").first;
  auto given = m.add_property_map<Mesh::Face_index, Vector>("f:given").first;
  auto uniform = m.add_property_map<Mesh::Face_index, Vector>("f:uniform").first;
  for(MD::Scheme scheme : {MD::Scheme::local, MD::Scheme::global})
  {
    auto run = [&](auto normals, auto np) {
      if(scheme == MD::Scheme::local)
        CHECK(MD::filter_face_normals_local(m, normals, np));
      else // a tight tolerance, so that rounding in the areas does not change the CG iterations
        CHECK(MD::filter_face_normals_global(
          m, normals, np.sparse_linear_solver(MD::Eigen_conjugate_gradient_traits(1e-13))));
    };
    run(own, params::default_values());
    run(given, params::face_area_map(area));
    run(uniform, params::face_area_map(constant));
    double d_given = 0, d_uniform = 0;
    for(auto f : faces(m))
    {
      d_given = std::max(d_given, std::sqrt((own[f] - given[f]).squared_length()));
      d_uniform = std::max(d_uniform, std::sqrt((own[f] - uniform[f]).squared_length()));
    }
    std::cout << "  scheme " << int(scheme) << ": own vs given areas " << d_given << ", vs uniform " << d_uniform << std::endl;
    CHECK(d_given < 1e-9);    // the same areas give the same normals
    CHECK(d_uniform > 1e-6);  // other areas give other normals
  }
  return 0;
}

TEST_CASE(automatic_sigmas)
{
  // a flat grid: no noise, so sigma_s is 0.4, and sigma_c is a centroid spacing
  Mesh grid;
  CGAL::make_grid(10, 10, grid, true);
  const MD::Automatic_sigmas flat = MD::automatic_sigmas(grid);
  CHECK(MD::estimate_noise_level(grid) < 1e-12);
  CHECK(flat.sigma_s == 0.4);
  CHECK(flat.sigma_c > 0 && flat.sigma_c < MD::mean_edge_length(grid));

  // 0.4, and a wider range Gaussian on strong noise (a noise level of 0.5 or more)
  Mesh m = load(shipped + "/fandisk.off"), mild = m, strong = m;
  MD::add_gaussian_noise(mild, 0.1, 5);
  MD::add_noise(strong, MD::Noise::gaussian_normal, 0.7, 5); // along the normals
  const double clean_s = MD::automatic_sigmas(m).sigma_s, mild_s = MD::automatic_sigmas(mild).sigma_s,
               strong_s = MD::automatic_sigmas(strong).sigma_s;
  std::cout << "  automatic sigma_s: clean " << clean_s << ", 0.1 mel noise " << mild_s
            << ", 0.7 mel noise along the normals " << strong_s << " (noise level " << MD::estimate_noise_level(strong)
            << ")" << std::endl;
  CHECK(clean_s == 0.4 && mild_s == 0.4 && strong_s == 0.6);

  // omitting sigma_s and sigma_c is passing the automatic values (the global scheme; the local
  // one replaces sigma_s on a mostly planar input, as automatic_parameters reports)
  const MD::Automatic_sigmas a = MD::automatic_sigmas(mild);
  const auto global = params::scheme(MD::Scheme::global);
  Mesh r1 = mild, r2 = mild;
  CHECK(MD::denoise_mesh(r1, global));
  CHECK(MD::denoise_mesh(r2, global.sigma_s(a.sigma_s).sigma_c(a.sigma_c)));
  CHECK(same_points(r1, r2));
  const MD::Automatic_parameters local = MD::automatic_parameters(mild);
  CHECK(local.sigma_c == a.sigma_c &&
        local.sigma_s == (local.mostly_planar ? MD::internal::mostly_planar_sigma_s : a.sigma_s));
  return 0;
}

TEST_CASE(zero_iterations_change_nothing)
{
  const Mesh m = load(shipped + "/fandisk_noisy.off");
  Mesh r = m;
  CHECK(MD::denoise_mesh(r, params::number_of_iterations(0).number_of_vertex_iterations(0)));
  CHECK(same_points(m, r));
  return 0;
}

TEST_CASE(cancel_leaves_mesh_unchanged)
{
  const Mesh m = load(shipped + "/fandisk_noisy.off");
  for(MD::Guidance guidance : {MD::Guidance::none, MD::Guidance::patch})
  for(MD::Scheme scheme : {MD::Scheme::local, MD::Scheme::global})
  {
    for(double stop_at : {0.0, 0.6})
    {
      Mesh r = m;
      int calls = 0;
      double last = -1;
      bool monotone = true;
      auto cb = [&](double progress) {
        ++calls;
        monotone = monotone && progress >= last && progress <= 1.0;
        last = progress;
        return progress < stop_at; // cancels at the first call at or past stop_at
      };
      CHECK(!MD::denoise_mesh(r, params::callback(cb).scheme(scheme).guidance(guidance)));
      CHECK(calls > 0);
      CHECK(monotone);
      CHECK(same_points(m, r));
    }
    // a callback that never cancels reaches 1
    Mesh r = m;
    double last = 0;
    CHECK(MD::denoise_mesh(r, params::scheme(scheme).guidance(guidance).callback([&](double p) { last = p; return true; })));
    CHECK(last == 1.0);
  }
  return 0;
}

TEST_CASE(bad_parameters_are_rejected)
{
  Mesh m = load(shipped + "/fandisk_noisy.off");
  const Mesh before = m;
  auto normals = m.add_property_map<Mesh::Face_index, Vector>("f:n").first;
  CHECK_THROWS(MD::denoise_mesh(m, params::sigma_s(0.0)), std::invalid_argument);
  CHECK_THROWS(MD::denoise_mesh(m, params::sigma_s(-1.0)), std::invalid_argument);
  CHECK_THROWS(MD::denoise_mesh(m, params::sigma_s(std::nan(""))), std::invalid_argument);
  CHECK_THROWS(MD::denoise_mesh(m, params::sigma_c(0.0)), std::invalid_argument);
  CHECK_THROWS(MD::denoise_mesh(m, params::lambda(0.0).scheme(MD::Scheme::global)), std::invalid_argument);
  CHECK_THROWS(MD::denoise_mesh(m, params::lambda(1.5)), std::invalid_argument);
  CHECK_THROWS(MD::denoise_mesh(m, params::number_of_iterations(-1)), std::invalid_argument);
  CHECK_THROWS(MD::denoise_mesh(m, params::number_of_vertex_iterations(-3)), std::invalid_argument);
  CHECK_THROWS(MD::denoise_mesh(m, params::number_of_iterations(1000000000)), std::invalid_argument);
  CHECK_THROWS(MD::filter_face_normals_local(m, normals, params::sigma_s(-0.1)), std::invalid_argument);
  CHECK_THROWS(MD::update_vertex_positions(m, normals, params::number_of_vertex_iterations(-1)),
               std::invalid_argument);
  for(double d : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()})
  {
    CHECK_THROWS(MD::denoise_mesh(m, params::maximum_displacement(d)), std::invalid_argument);
    CHECK_THROWS(MD::update_vertex_positions(m, normals, params::maximum_displacement(d)),
                 std::invalid_argument);
  }
  // the guided filter's parameters
  CHECK_THROWS(MD::denoise_mesh(m, params::face_neighborhood(MD::Face_neighborhood::radius).neighborhood_radius(0.0)),
               std::invalid_argument);
  CHECK_THROWS(MD::denoise_mesh(m, params::guidance(MD::Guidance::patch).neighborhood_radius(-1.0)),
               std::invalid_argument);
  CHECK_THROWS(MD::denoise_mesh(m, params::guidance(MD::Guidance::patch).neighborhood_radius(std::nan(""))),
               std::invalid_argument);
  CHECK_THROWS(MD::denoise_mesh(m, params::guidance(MD::Guidance::patch)
                                     .neighborhood_radius(std::numeric_limits<double>::infinity())),
               std::invalid_argument);
  CHECK_THROWS(MD::denoise_mesh(m, params::neighborhood_radius(0.01)), std::invalid_argument); // not a radius neighbourhood
  {
    auto g = m.add_property_map<Mesh::Face_index, Vector>("f:guide", Vector(0, 0, 1)).first;
    CHECK_THROWS(MD::denoise_mesh(m, params::guidance_normal_map(g).guidance(MD::Guidance::patch)),
                 std::invalid_argument); // two guidances
    g[*std::next(faces(m).begin(), 7)] = Vector(0, 0, 0);
    CHECK_THROWS(MD::denoise_mesh(m, params::guidance_normal_map(g)), std::invalid_argument);
    CHECK_THROWS(MD::filter_face_normals_local(m, normals, params::guidance_normal_map(g)), std::invalid_argument);
    g[*std::next(faces(m).begin(), 7)] = Vector(std::nan(""), 0, 1);
    CHECK_THROWS(MD::denoise_mesh(m, params::guidance_normal_map(g)), std::invalid_argument);
    CHECK_THROWS(MD::filter_face_normals_global(m, normals, params::guidance_normal_map(g)), std::invalid_argument);
    m.remove_property_map(g);
  }
  CHECK(same_points(m, before));

  // a quad is not a triangle
  Mesh quad;
  const auto a = quad.add_vertex(Point(0, 0, 0)), b = quad.add_vertex(Point(1, 0, 0)),
             c = quad.add_vertex(Point(1, 1, 0)), d = quad.add_vertex(Point(0, 1, 0));
  quad.add_face(a, b, c, d);
  CHECK_THROWS(MD::denoise_mesh(quad), std::invalid_argument);

  // NaN coordinates
  Mesh bad = load(shipped + "/fandisk_noisy.off");
  bad.point(*vertices(bad).begin()) = Point(std::nan(""), 0, 0);
  CHECK_THROWS(MD::denoise_mesh(bad), std::invalid_argument);
  return 0;
}

TEST_CASE(degenerate_and_small_inputs)
{
  for(MD::Scheme scheme : {MD::Scheme::local, MD::Scheme::global})
  {
    // an empty mesh: nothing to do, nothing thrown
    Mesh empty;
    CHECK(MD::denoise_mesh(empty, params::scheme(scheme)));
    // also through a user's solver, whose matrix type may refuse the size 0
    CHECK(MD::denoise_mesh(empty, params::scheme(scheme).sparse_linear_solver(
                                    CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<
                                      CGAL::Eigen_sparse_matrix<double>::EigenType>>())));

    // a single triangle: it has no neighbour, keeps its normal, and its vertices are on the border
    Mesh one;
    one.add_face(one.add_vertex(Point(0, 0, 0)), one.add_vertex(Point(1, 0, 0)), one.add_vertex(Point(0, 1, 0)));
    const Mesh one_before = one;
    CHECK(MD::denoise_mesh(one, params::scheme(scheme)));
    CHECK(same_points(one, one_before));

    // zero-area and needle faces, and an isolated vertex, in a noisy mesh: no NaN anywhere
    Mesh m = load(shipped + "/fandisk_noisy.off");
    auto h = halfedge(*faces(m).begin(), m);
    m.point(target(h, m)) = m.point(source(h, m));                  // two faces become needles/degenerate
    auto h2 = halfedge(*std::next(faces(m).begin(), 100), m);
    m.point(target(next(h2, m), m)) = CGAL::midpoint(m.point(source(h2, m)), m.point(target(h2, m))); // zero area
    const auto isolated = m.add_vertex(Point(1, 2, 3));
    auto normals = m.add_property_map<Mesh::Face_index, Vector>("f:n").first;
    CHECK(MD::denoise_mesh(m, params::scheme(scheme).face_normal_map(normals)));
    CHECK(all_finite(m));
    CHECK(m.point(isolated) == Point(1, 2, 3));
    bool finite_normals = true;
    for(auto f : faces(m))
      finite_normals = finite_normals && std::isfinite(normals[f].squared_length());
    CHECK(finite_normals);
  }
  return 0;
}

TEST_CASE(result_scales_with_the_input)
{
  // denoising commutes with scaling: the automatic widths follow the scale
  const Mesh m = load(shipped + "/fandisk_noisy.off");
  for(MD::Guidance guidance : {MD::Guidance::none, MD::Guidance::patch})
  for(MD::Scheme scheme : {MD::Scheme::local, MD::Scheme::global})
  {
    Mesh unit = m;
    CHECK(MD::denoise_mesh(unit, params::scheme(scheme).guidance(guidance)));
    for(double scale : {1e-8, 1e8})
    {
      Mesh scaled = m;
      for(auto v : vertices(scaled))
        scaled.point(v) = Point(scale * m.point(v).x(), scale * m.point(v).y(), scale * m.point(v).z());
      CHECK(MD::denoise_mesh(scaled, params::scheme(scheme).guidance(guidance)));
      double worst = 0, extent = 0;
      for(auto v : vertices(scaled))
      {
        const Point& p = scaled.point(v);
        const Point q(p.x() / scale, p.y() / scale, p.z() / scale);
        worst = std::max(worst, std::sqrt(CGAL::squared_distance(q, unit.point(v))));
        extent = std::max(extent, std::sqrt(CGAL::squared_distance(unit.point(v), Point(0, 0, 0))));
      }
      std::cout << "  guidance " << int(guidance) << ", scheme " << int(scheme) << ", scale " << scale
                << ": max deviation / extent " << worst / extent << std::endl;
      CHECK(worst / extent < 1e-6);
    }
  }
  return 0;
}

// Widths at the ends of what is accepted: the exponents leave the range of a float, and must give
// a result all the same (tiny sigma_s: no neighbour counts but one of the same normal; huge: the
// range term is 1), finite, with unit normals.
TEST_CASE(extreme_widths)
{
  const Mesh m = load(shipped + "/fandisk_noisy.off");
  for(MD::Scheme scheme : {MD::Scheme::local, MD::Scheme::global})
    for(bool recompute : {true, false})
      for(double sigma_s : {1e-30, 1e30})
        for(double sigma_c : {1e-30, 1e30})
        {
          Mesh r = m;
          auto normals = r.add_property_map<Mesh::Face_index, Vector>("f:n").first;
          CHECK(MD::denoise_mesh(r, params::scheme(scheme).sigma_s(sigma_s).sigma_c(sigma_c)
                                      .recompute_weights(recompute).face_normal_map(normals)));
          CHECK(all_finite(r));
          CHECK(max_unit_deviation(r, normals) < 1e-12);
        }
  return 0;
}

// A vertex far out of its mesh's scale: the products of four lengths that the fold-over repair
// forms (a drift against its bound, a face's squared heights) leave the range of a double, and
// must not turn into NaN or infinity. A tetrahedron of unit edges but one vertex 1e100 away, and
// a 4 x 4 grid with one vertex lifted 1e154, in every scheme with and without guidance.
TEST_CASE(a_vertex_far_out_stays_finite)
{
  Mesh tetrahedron;
  {
    const auto a = tetrahedron.add_vertex(Point(0, 0, 0)), b = tetrahedron.add_vertex(Point(1, 0, 0));
    const auto c = tetrahedron.add_vertex(Point(0, 1, 1e100)), d = tetrahedron.add_vertex(Point(0, 0, 1));
    tetrahedron.add_face(a, c, b);
    tetrahedron.add_face(a, b, d);
    tetrahedron.add_face(b, c, d);
    tetrahedron.add_face(a, d, c);
  }
  Mesh grid;
  CGAL::make_grid(3, 3, grid, true);
  const auto lifted = *std::next(vertices(grid).begin(), 6);
  grid.point(lifted) = Point(grid.point(lifted).x(), grid.point(lifted).y(), 1e154);
  for(const Mesh* input : {&tetrahedron, &grid})
    for(MD::Guidance guidance : {MD::Guidance::none, MD::Guidance::patch})
      for(MD::Scheme scheme : {MD::Scheme::local, MD::Scheme::global})
      {
        Mesh r = *input;
        CHECK(MD::denoise_mesh(r, params::scheme(scheme).guidance(guidance)));
        CHECK(all_finite(r));
      }
  // near the end of the double range (1.7e308), the squared distances between centroids
  // overflow: every denoising refuses with std::invalid_argument and changes nothing, neither
  // the mesh nor the normal map
  Mesh huge;
  CGAL::make_grid(3, 3, huge, true);
  const auto far = *std::next(vertices(huge).begin(), 6);
  huge.point(far) = Point(huge.point(far).x(), huge.point(far).y(), 1.7e308);
  for(MD::Guidance guidance : {MD::Guidance::automatic, MD::Guidance::none, MD::Guidance::patch})
    for(MD::Scheme scheme : {MD::Scheme::local, MD::Scheme::global})
    {
      Mesh r = huge;
      auto normals = r.add_property_map<Mesh::Face_index, Vector>("f:n", Vector(0, 0, 7)).first;
      CHECK_THROWS(MD::denoise_mesh(r, params::scheme(scheme).guidance(guidance).face_normal_map(normals)),
                   std::invalid_argument);
      CHECK(same_points(r, huge));
      CHECK(normals[*faces(r).begin()] == Vector(0, 0, 7));
      // the normal filter alone: finite normals, or a refusal that leaves the map as it was
      if(guidance == MD::Guidance::automatic)
        continue;
      bool refused = false;
      try
      {
        if(scheme == MD::Scheme::local)
          MD::filter_face_normals_local(r, normals, params::guidance(guidance));
        else
          MD::filter_face_normals_global(r, normals, params::guidance(guidance));
      }
      catch(const std::invalid_argument&) { refused = true; }
      for(auto f : faces(r))
      {
        const Vector& n = normals[f];
        CHECK(refused ? n == Vector(0, 0, 7)
                      : std::isfinite(n.x()) && std::isfinite(n.y()) && std::isfinite(n.z()));
      }
    }
  return 0;
}

TEST_CASE(inversion_guard)
{
  // target normals drawn at random make the plain update invert faces; the guard must not
  Mesh m = load(shipped + "/fandisk.off");
  auto goal = m.add_property_map<Mesh::Face_index, Vector>("f:t").first;
  MD::internal::Portable_normal g(9);
  for(auto f : faces(m))
  {
    Vector n(g(), g(), g());
    goal[f] = n / std::sqrt(n.squared_length());
  }
  auto inverted = [&](const Mesh& a, const Mesh& b) {
    std::size_t count = 0;
    for(auto f : faces(a))
    {
      const auto h = halfedge(f, a);
      auto normal = [&](const Mesh& x) {
        return CGAL::cross_product(x.point(target(h, x)) - x.point(source(h, x)),
                                   x.point(target(next(h, x), x)) - x.point(source(h, x)));
      };
      count += normal(a) * normal(b) <= 0 ? 1 : 0;
    }
    return count;
  };
  // one step at a time, counting the faces each step inverts
  Mesh plain = m, guarded = m;
  std::size_t plain_inv = 0, guarded_inv = 0;
  for(int step = 0; step < 30; ++step)
  {
    const Mesh p0 = plain, g0 = guarded;
    CHECK(MD::update_vertex_positions(plain, goal, params::number_of_vertex_iterations(1)));
    CHECK(MD::update_vertex_positions(guarded, goal, params::number_of_vertex_iterations(1)
                                                        .prevent_face_inversions(true)));
    plain_inv += inverted(p0, plain);
    guarded_inv += inverted(g0, guarded);
  }
  std::cout << "  faces inverted over 30 steps: plain " << plain_inv << ", guarded " << guarded_inv << std::endl;
  CHECK(plain_inv > 0);
  CHECK(guarded_inv == 0);
  CHECK(all_finite(guarded));
  return 0;
}

TEST_CASE(noise_is_seeded)
{
  Mesh a = load(shipped + "/fandisk.off"), b = a, c = a;
  const double mel = MD::mean_edge_length(a);
  MD::add_gaussian_noise(a, 0.3, 2011);
  MD::add_gaussian_noise(b, 0.3, 2011);
  MD::add_gaussian_noise(c, 0.3, 2012);
  const Mesh clean = load(shipped + "/fandisk.off");
  bool ab = true, ac = true;
  double sq = 0;
  for(auto v : vertices(a))
  {
    ab = ab && a.point(v) == b.point(v);
    ac = ac && a.point(v) == c.point(v);
    sq += CGAL::squared_distance(a.point(v), clean.point(v));
  }
  const double rms = std::sqrt(sq / double(num_vertices(a))) / mel;
  std::cout << "  rms displacement / mel at level 0.3: " << rms << std::endl;
  CHECK(ab);
  CHECK(!ac);
  CHECK(std::abs(rms - 0.3) < 0.02);
  // the shipped noisy mesh is this very draw, written with 17 digits
  const Mesh shipped_noisy = load(shipped + "/fandisk_noisy.off");
  bool same = num_vertices(shipped_noisy) == num_vertices(a);
  for(auto v : vertices(a))
    same = same && CGAL::squared_distance(a.point(v), shipped_noisy.point(v)) < 1e-24;
  CHECK(same);
  // and so is the noisy L-block
  Mesh block = load(shipped + "/lblock.off");
  MD::add_gaussian_noise(block, 0.2, 2026);
  const Mesh block_noisy = load(shipped + "/lblock_noisy.off");
  same = num_vertices(block_noisy) == num_vertices(block);
  for(auto v : vertices(block))
    same = same && CGAL::squared_distance(block.point(v), block_noisy.point(v)) < 1e-24;
  CHECK(same);
  return 0;
}

TEST_CASE(noise_kinds)
{
  // the variates themselves, so that a platform that draws differently is caught
  MD::internal::Portable_normal g(1);
  CHECK(std::abs(g.uniform() - 0.13387664401253269) < 1e-16);
  CHECK(std::abs(g() - -1.9030114103063831) < 1e-15);
  CHECK(std::abs(g() - 0.60230512991790608) < 1e-15);

  // on a flat grid the vertex normals are +z: normal noise moves vertices along z only
  Mesh grid;
  CGAL::make_grid(40, 40, grid, true);
  for(auto v : vertices(grid))
    grid.point(v) = Point(grid.point(v).x(), grid.point(v).y(), 0.0);
  const double mel = MD::mean_edge_length(grid);
  for(MD::Noise kind : {MD::Noise::gaussian_normal, MD::Noise::impulsive})
  {
    Mesh m = grid;
    MD::add_noise(m, kind, 0.5, 3, 0.2);
    std::size_t moved = 0;
    double planar = 0, sq = 0;
    for(auto v : vertices(m))
    {
      const Point &p = m.point(v), &q = grid.point(v);
      planar = std::max(planar, std::abs(p.x() - q.x()) + std::abs(p.y() - q.y()));
      moved += p.z() != 0.0 ? 1 : 0;
      sq += p.z() * p.z();
    }
    const double n = double(num_vertices(m));
    const double rms = std::sqrt(sq / double(std::max<std::size_t>(moved, 1))) / mel;
    std::cout << "  " << (kind == MD::Noise::impulsive ? "impulsive" : "normal") << ": moved "
              << moved << " of " << n << ", rms of the moved / mel " << rms << std::endl;
    CHECK(planar == 0.0);
    CHECK(std::abs(rms - 0.5) < 0.05);
    if(kind == MD::Noise::impulsive)
      CHECK(std::abs(double(moved) / n - 0.2) < 0.03);
    else
      CHECK(moved == num_vertices(m));
  }
  CHECK_THROWS(MD::add_noise(grid, MD::Noise::impulsive, 0.1, 1, 1.5), std::invalid_argument);
  CHECK_THROWS(MD::add_noise(grid, MD::Noise::gaussian, -0.1, 1), std::invalid_argument);
  return 0;
}

TEST_CASE(metrics_on_hand_computed_cases)
{
  // a unit square of two triangles, and a copy shifted by d along its normal
  auto square = [](double z) {
    Mesh m;
    const auto a = m.add_vertex(Point(0, 0, z)), b = m.add_vertex(Point(1, 0, z)),
               c = m.add_vertex(Point(1, 1, z)), d = m.add_vertex(Point(0, 1, z));
    m.add_face(a, b, c);
    m.add_face(a, c, d);
    return m;
  };
  const double d = 0.01;
  const Mesh truth = square(0), shifted = square(d);
  // every vertex is at distance d, so E_v = sqrt(sum_v A(v) d^2 / (3 sum S)) = d
  CHECK(std::abs(MD::vertex_error<Kernel>(shifted, truth) - d) < 1e-12);
  CHECK(std::abs(MD::Hausdorff_distance(shifted, truth) - d) < 1e-12);
  // one vertex lifted by h: the farthest point is that vertex, at distance h from the plane
  Mesh lifted = truth;
  const double h = 0.25;
  lifted.point(*vertices(lifted).begin()) = Point(0, 0, h);
  CHECK(std::abs(MD::Hausdorff_distance(lifted, truth) - h) < 1e-12);
  // E_v weights each vertex by its ring area: the lifted corner's two faces, the others' rings
  {
    double total = 0, sum = 0;
    std::vector<double> face_area;
    for(auto f : faces(lifted))
    {
      const auto k = halfedge(f, lifted);
      face_area.push_back(std::sqrt(CGAL::squared_area(lifted.point(source(k, lifted)),
                                                        lifted.point(target(k, lifted)),
                                                        lifted.point(target(next(k, lifted), lifted)))));
      total += face_area.back();
    }
    sum = (face_area[0] + face_area[1]) * h * h; // vertex a is in both faces
    CHECK(std::abs(MD::vertex_error<Kernel>(lifted, truth) - std::sqrt(sum / (3 * total))) < 1e-12);
  }
  CHECK(MD::normal_error<Kernel>(shifted, truth).msae < 1e-20);

  // the Hausdorff distance's samples: on the surface, spread by area (two triangles of areas 1
  // and 3: a quarter of the points in the first), the same on every call, and so the distance
  {
    Mesh uneven;
    const auto a = uneven.add_vertex(Point(0, 0, 0)), b = uneven.add_vertex(Point(1, 0, 0)),
               c = uneven.add_vertex(Point(1, 2, 0)), e = uneven.add_vertex(Point(-2, 2, 0));
    uneven.add_face(a, b, c); // area 1
    uneven.add_face(a, c, e); // area 3: |(1, 2) x (-2, 2)| / 2
    const std::size_t count = 100000;
    const auto points = MD::internal::hausdorff_samples(uneven, count, 1);
    CHECK(points.size() == 4 + count);
    CHECK(points == MD::internal::hausdorff_samples(uneven, count, 1));
    std::size_t first = 0; // right of the line a-c: in face (a, b, c)
    double farthest = 0;
    for(std::size_t i = 4; i < points.size(); ++i)
    {
      const Point& q = points[i];
      farthest = std::max(farthest, std::abs(q.z()));
      first += 2 * q.x() - q.y() > 0 ? 1 : 0;
    }
    CHECK(farthest == 0);
    CHECK(std::abs(double(first) / double(count) - 0.25) < 0.01);
    const Mesh truth_f = load(shipped + "/fandisk.off"), noisy_f = load(shipped + "/fandisk_noisy.off");
    const double h1 = MD::Hausdorff_distance(noisy_f, truth_f), h2 = MD::Hausdorff_distance(noisy_f, truth_f);
    CHECK(h1 == h2);
    // four times as many samples begin with these (the same draws in the same order), so they
    // find as far a point or a farther one, but not much farther
    const double h4 = MD::Hausdorff_distance(noisy_f, truth_f, 40);
    CHECK(h1 > 0 && h1 <= h4 && h4 < 1.1 * h1);
  }

  // tilt one triangle's vertex so that its normal turns by a known angle
  Mesh tilted = truth;
  const double theta = 0.1;
  auto v = *std::next(vertices(tilted).begin(), 3); // d = (0, 1, 0), only in face (a, c, d)
  tilted.point(v) = Point(0, 1 - (1 - std::cos(theta)), std::sin(theta));
  // face (a, c, d) now spans (1,1,0) and (0, cos, sin): its normal is rotated by some angle phi
  const Vector n = CGAL::normal(Point(0, 0, 0), Point(1, 1, 0), tilted.point(v));
  const double phi = std::acos(n.z() / std::sqrt(n.squared_length()));
  const MD::Normal_error e = MD::normal_error<Kernel>(tilted, truth);
  CHECK(std::abs(e.msae - phi * phi / 2) < 1e-12);
  CHECK(std::abs(e.mean_angle - phi / 2 * 180 / 3.14159265358979323846) < 1e-9);
  CHECK(e.flipped == 0);
  return 0;
}

// The filters' exponential against std::exp over its whole domain, and through the padded pieces
// of for_rows_with_exponentials: each value depends on its exponent only.
TEST_CASE(exponential_is_accurate)
{
  std::vector<float> e(200004);
  std::vector<double> x(e.size());
  for(std::size_t i = 0; i < e.size(); ++i)
  {
    x[i] = std::min(0.0, -90.0 * double(i) / 200000.0 - 1e-3 * std::sin(double(i)));
    e[i] = float(x[i]);
  }
  MD::internal::exp_nonpositive_in_place(e.data(), e.size());
  double worst = 0;
  bool zero_below = true;
  for(std::size_t i = 0; i < e.size(); ++i)
  {
    if(float(x[i]) < -87.0f)
    {
      zero_below = zero_below && e[i] == 0.0f;
      continue;
    }
    const double exact = std::exp(x[i]);
    // single precision: the polynomial, and x rounded to a float
    worst = std::max(worst, std::abs(double(e[i]) - exact) / (exact * (3e-7 + 6e-8 * -x[i])));
  }
  std::cout << "largest error, in units of (3e-7 + 6e-8 |x|) e^x: " << worst << std::endl;
  CHECK(worst <= 1.0);
  CHECK(zero_below);
  float special[4] = {0.0f, -1e30f, -std::numeric_limits<float>::infinity(), -87.0f};
  MD::internal::exp_nonpositive_in_place(special, 4);
  CHECK(special[0] == 1.0f);
  CHECK(special[1] == 0.0f);
  CHECK(special[2] == 0.0f);
  CHECK(special[3] > 0.0f && std::isfinite(special[3]));

  // pieces of rows: rows of 1 to 700 items, the exponent of item k being -k / 100
  MD::internal::Csr nb;
  for(MD::internal::Index r = 1; r <= 700; r += 37)
  {
    for(MD::internal::Index k = 0; k < r; ++k)
      nb.items.push_back(k);
    nb.offsets.push_back(MD::internal::Index(nb.items.size()));
  }
  std::vector<float> buffer;
  bool same = true;
  std::size_t rows_seen = 0;
  MD::internal::for_rows_with_exponentials(
    nb, 0, nb.rows(), buffer, [](std::size_t, MD::internal::Index j) { return -double(j) / 100.0; },
    [&](std::size_t i, const float* ei) {
      ++rows_seen;
      for(MD::internal::Index k = nb.begin(i); k < nb.end(i); ++k)
      {
        float one = float(-double(nb.items[k]) / 100.0), pad[4] = {one, 0, 0, 0};
        MD::internal::exp_nonpositive_in_place(pad, 4);
        same = same && ei[k - nb.begin(i)] == pad[0];
      }
    });
  CHECK(rows_seen == nb.rows());
  CHECK(same);
  return 0;
}

// The fused range sum of Scheme I (four items at a time, the last group filled up with weight
// zero) against the same sum in double precision with std::exp, relative to the sum of the
// weights (where the weights vanish in single precision, to their size times e^-87): rows of 0
// to 9 items, the last
// ones at the very end of the arrays, so that no group reads past them (the sanitizer build
// checks that too).
TEST_CASE(fused_range_sum_matches_double_precision)
{
#if defined(CGAL_MESH_DENOISING_FUSED_RANGE_ROWS)
  namespace MDI = MD::internal;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<MDI::Float4> normals(50);
  for(auto& n : normals)
  {
    MDI::Vec3 v{u(rng), u(rng), u(rng)};
    MDI::normalize(v);
    n = MDI::to_float4(v);
  }
  MDI::Csr nb;
  std::vector<float> w;
  std::vector<MDI::Index> row_of;
  for(int r = 0; r < 60; ++r)
  {
    const int count = r % 10;
    for(int k = 0; k < count; ++k)
    {
      nb.items.push_back(MDI::Index(rng() % normals.size()));
      w.push_back(float(0.5 + 0.5 * u(rng)));
    }
    nb.offsets.push_back(MDI::Index(nb.items.size()));
    row_of.push_back(MDI::Index(rng() % normals.size()));
  }
  double worst = 0;
  for(float scale : {-0.5f, -3.0f, -12.5f, -60.0f})
    for(std::size_t r = 0; r < nb.rows(); ++r)
    {
      const std::size_t i = row_of[r];
      const MDI::Float4 got = MDI::fused_range_sum(nullptr, normals.data(), nb.items.data(), w.data(),
                                                   w.size(), nb.begin(r), nb.end(r), i, scale);
      double want[3] = {0, 0, 0}, size = 0, floor = 0;
      for(MDI::Index k = nb.begin(r); k < nb.end(r); ++k)
      {
        const MDI::Float4& nj = normals[nb.items[k]];
        double l2 = 0;
        for(int c = 0; c < 3; ++c)
          l2 += (double(nj[c]) - double(normals[i][c])) * (double(nj[c]) - double(normals[i][c]));
        const double weight = double(w[k]) * std::exp(double(scale) * l2);
        for(int c = 0; c < 3; ++c)
          want[c] += weight * double(nj[c]);
        size += weight;
        floor += double(w[k]) * 1e-37; // single precision flushes e^x to zero below e^-87
      }
      CHECK(got[3] == 0.0f);
      for(int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(double(got[c]) - want[c]) / (size + floor));
      if(nb.begin(r) == nb.end(r))
        CHECK(got[0] == 0.0f && got[1] == 0.0f && got[2] == 0.0f);
    }
  std::cout << "largest error of the fused range sum, relative to the sum of its weights: "
            << worst << std::endl;
  // each weight within (3e-7 + 1.2e-7 |x|) e^x (the exponential, x rounded twice), |x| <= 87
  CHECK(worst < 1.2e-5);
#else
  std::cout << "no fused range sum in this build (no SSE2): nothing to compare" << std::endl;
#endif
  return 0;
}

// Guided filtering (Zhang et al. 2015). A fold of two noisy planes at a right angle: away from the
// crease, the patch guidance of every face is its own side's normal, where its noisy normal is
// not; near the crease, it is on its own side.
TEST_CASE(patch_guidance_separates_a_fold)
{
  Mesh m;
  CGAL::make_grid(40, 40, m, true);
  const double mel0 = MD::mean_edge_length(m);
  double lo = 1e300, hi = -1e300;
  for(auto v : vertices(m))
  {
    lo = std::min(lo, m.point(v).x());
    hi = std::max(hi, m.point(v).x());
  }
  const double crease = 0.5 * (lo + hi) + 0.25 * mel0; // between two columns of vertices
  for(auto v : vertices(m))
  {
    const Point& p = m.point(v);
    m.point(v) = Point(p.x(), p.y(), std::abs(p.x() - crease));
  }
  MD::add_gaussian_noise(m, 0.05, 3);
  const double mel = MD::mean_edge_length(m);
  const Vector left(1, 0, 1), right(-1, 0, 1); // the planes' normals, up to orientation
  const auto settings = params::guidance(MD::Guidance::patch);
  const MD::internal::Settings s = MD::internal::read_settings(settings);
  const MD::internal::Problem p = MD::internal::read_problem(m, s, settings, true);
  const std::vector<MD::internal::Vec3> g =
    MD::internal::guidance_vectors(p.guide(), p.field.normals, p.field.areas, {});
  const auto fim = get(CGAL::face_index, m);
  auto angle = [](const MD::internal::Vec3& a, Vector b) {
    b = b / std::sqrt(b.squared_length());
    const double c = std::abs(a.x * b.x() + a.y * b.y() + a.z * b.z()); // either orientation
    return std::acos(std::min(1.0, c)) * 180 / 3.14159265358979323846;
  };
  double worst_away = 0, worst_noisy = 0;
  std::size_t near = 0, near_right_side = 0;
  for(auto f : faces(m))
  {
    const auto h = halfedge(f, m);
    const Point c = CGAL::centroid(m.point(source(h, m)), m.point(target(h, m)), m.point(target(next(h, m), m)));
    const double d = c.x() - crease;
    const Vector own = d < 0 ? left : right, other = d < 0 ? right : left;
    const MD::internal::Vec3& gf = g[p.mesh.face(get(fim, f))];
    if(std::abs(d) > 2.5 * mel)
    {
      worst_away = std::max(worst_away, angle(gf, own));
      worst_noisy = std::max(worst_noisy, angle(p.field.normals[p.mesh.face(get(fim, f))], own));
    }
    else if(std::abs(d) > 0.5 * mel)
    {
      ++near;
      near_right_side += angle(gf, own) < angle(gf, other) ? 1 : 0;
    }
  }
  std::cout << "  away from the crease: largest angle to the own side's normal, guidance " << worst_away
            << " deg, noisy normals " << worst_noisy << " deg; near it, on the own side: "
            << near_right_side << " of " << near << std::endl;
  CHECK(worst_away < 5.0);
  CHECK(worst_noisy > 3 * worst_away);
  CHECK(near > 0 && near_right_side == near);
  return 0;
}

// guidance(none) is the plain filter to the last bit, through denoise_mesh and through the two
// separate public functions, and so is a plain interleaved run of one round.
TEST_CASE(guidance_none_is_the_plain_filter)
{
  const Mesh m = load(shipped + "/fandisk_noisy.off");
  auto same = [](const Mesh& a, const Mesh& b) {
    for(auto v : vertices(a))
      if(a.point(v) != b.point(v))
        return false;
    return true;
  };
  for(MD::Scheme scheme : {MD::Scheme::local, MD::Scheme::global})
    for(bool recompute : {true, false})
    {
      const auto np = params::scheme(scheme).recompute_weights(recompute);
      Mesh a = m, b = m, c = m, d = m;
      CHECK(MD::denoise_mesh(a, np));
      CHECK(MD::denoise_mesh(b, np.guidance(MD::Guidance::none).interleave_vertex_updates(false)));
      auto normals = c.add_property_map<Mesh::Face_index, Vector>("f:n").first;
      if(scheme == MD::Scheme::local)
        CHECK(MD::filter_face_normals_local(c, normals, np));
      else
        CHECK(MD::filter_face_normals_global(c, normals, np));
      CHECK(MD::update_vertex_positions(c, normals, np));
      CHECK(MD::denoise_mesh(d, np.number_of_iterations(1)));
      Mesh e = m;
      CHECK(MD::denoise_mesh(e, np.number_of_iterations(1).interleave_vertex_updates(true)));
      CHECK(same(a, b));
      CHECK(same(a, c));
      CHECK(scheme == MD::Scheme::global || !same(a, d)); // K was read
      // one round: the same steps; the whole weights are measured at once where they are
      // recomputed, so only the fixed-weight and global runs are the same to the bit
      if(!recompute || scheme == MD::Scheme::global)
        CHECK(same(d, e));
    }
  return 0;
}

// The radius neighbourhood against a plain breadth-first search over shared vertices; the
// symmetric form of the global scheme.
TEST_CASE(radius_neighborhood)
{
  const Mesh m = load(shipped + "/fandisk_noisy.off");
  const auto np = params::face_neighborhood(MD::Face_neighborhood::radius);
  const MD::internal::Settings s = MD::internal::read_settings(np);
  const MD::internal::Problem p = MD::internal::read_problem(m, s, np, true);
  const MD::internal::Flat_mesh& fm = p.mesh;
  const MD::internal::Csr& nb = p.field.neighbors;
  const MD::Automatic_sigmas a = MD::automatic_sigmas(m);
  CHECK(std::abs(p.radius - 2 * a.sigma_c) < 1e-15 * a.sigma_c);
  const MD::internal::Csr vertex_nb = MD::internal::face_neighbors(fm, true);
  std::size_t wrong = 0, total = 0;
  for(std::size_t i = 0; i < fm.number_of_faces(); ++i)
  {
    std::vector<MD::internal::Index> found{MD::internal::Index(i)}, queue{MD::internal::Index(i)};
    while(!queue.empty())
    {
      const auto f = queue.back();
      queue.pop_back();
      for(auto k = vertex_nb.begin(f); k < vertex_nb.end(f); ++k)
      {
        const auto j = vertex_nb.items[k];
        if(std::find(found.begin(), found.end(), j) == found.end() &&
           squared_length(p.field.centroids[j] - p.field.centroids[i]) <= p.radius * p.radius)
        {
          found.push_back(j);
          queue.push_back(j);
        }
      }
    }
    std::sort(found.begin(), found.end());
    const std::vector<MD::internal::Index> row(nb.items.begin() + nb.begin(i), nb.items.begin() + nb.end(i));
    wrong += row == found ? 0 : 1;
    total += row.size();
  }
  std::cout << "  radius " << p.radius << ": " << double(total) / double(fm.number_of_faces())
            << " faces per neighbourhood, " << wrong << " rows differ from the search" << std::endl;
  CHECK(wrong == 0);
  CHECK(total > 5 * fm.number_of_faces());

  const MD::internal::Csr sym = MD::internal::radius_neighbors(fm, vertex_nb, p.field.centroids, p.radius, false, true);
  bool symmetric = true, no_self = true;
  for(std::size_t i = 0; i < sym.rows(); ++i)
    for(auto k = sym.begin(i); k < sym.end(i); ++k)
    {
      const auto j = sym.items[k];
      no_self = no_self && j != i;
      symmetric = symmetric && std::binary_search(sym.items.begin() + sym.begin(j), sym.items.begin() + sym.end(j),
                                                  MD::internal::Index(i));
    }
  CHECK(symmetric);
  CHECK(no_self);
  return 0;
}

// The guided method at its defaults improves the shipped fandisk, in both schemes, with unit
// normals and no NaN.
TEST_CASE(guided_filter_improves)
{
  const Mesh truth = load(shipped + "/fandisk.off");
  const Mesh noisy = load(shipped + "/fandisk_noisy.off");
  const auto guided = params::guidance(MD::Guidance::patch);
  check_improves("fandisk_noisy guided", noisy, truth, guided, MD::Scheme::local, 0.3, 0.3);
  check_improves("fandisk_noisy guided", noisy, truth, guided, MD::Scheme::global, 0.4, 0.4);
  check_improves("fandisk_noisy guided, vertex", noisy, truth,
                 guided.face_neighborhood(MD::Face_neighborhood::vertex), MD::Scheme::local, 0.4, 0.4);
  check_improves("fandisk_noisy guided, not interleaved, K=10", noisy, truth,
                 guided.interleave_vertex_updates(false).number_of_iterations(10), MD::Scheme::local, 0.4, 0.4);
  check_improves("fandisk_noisy guided, fixed weights", noisy, truth,
                 guided.recompute_weights(false), MD::Scheme::local, 0.4, 0.4);
  check_improves("fandisk_noisy plain, interleaved", noisy, truth,
                 params::interleave_vertex_updates(true).number_of_iterations(3), MD::Scheme::local, 0.4, 0.4);
  return 0;
}

// Joint filtering: with the ground truth's normals as the guidance (an oracle), the guided
// method's settings give a far smaller error than the same settings without guidance, and
// patch guidance comes in between.
TEST_CASE(oracle_guidance)
{
  if(!have_shared_data())
    return test::skipped;
  for(const char* name : {"fandisk_gd-0.7", "fandisk_gd-0.3"})
  {
    const Mesh truth = load(shared + "/clean/fandisk.obj");
    const Mesh noisy = load(shared + "/noisy/" + std::string(name) + ".obj");
    std::vector<Vector> gt;
    for(auto f : faces(truth))
    {
      const auto h = halfedge(f, truth);
      gt.push_back(CGAL::unit_normal(truth.point(source(h, truth)), truth.point(target(h, truth)),
                                     truth.point(target(next(h, truth), truth))));
    }
    const auto same_settings = params::guidance(MD::Guidance::none).sigma_s(MD::internal::guided_sigma_s)
                                 .number_of_iterations(MD::internal::guided_normal_iterations)
                                 .face_neighborhood(MD::Face_neighborhood::radius)
                                 .number_of_vertex_iterations(MD::internal::guided_vertex_iterations)
                                 .interleave_vertex_updates(true);
    Mesh with_oracle = noisy, without = noisy, patch = noisy;
    CHECK(MD::denoise_mesh(with_oracle, params::guidance_normal_map(CGAL::make_property_map(gt))));
    CHECK(MD::denoise_mesh(without, same_settings));
    CHECK(MD::denoise_mesh(patch, params::guidance(MD::Guidance::patch)));
    const double mel = MD::mean_edge_length(truth);
    const double e_oracle = MD::vertex_error<Kernel>(with_oracle, truth) / mel,
                 e_none = MD::vertex_error<Kernel>(without, truth) / mel,
                 e_patch = MD::vertex_error<Kernel>(patch, truth) / mel;
    std::cout << "  " << name << ": E_v/mel oracle guidance " << e_oracle << ", patch guidance "
              << e_patch << ", no guidance " << e_none << std::endl;
    CHECK(e_oracle <= (std::string(name) == "fandisk_gd-0.7" ? 0.6 : 0.9) * e_none);
    CHECK(e_oracle < e_patch && e_patch < e_none);
  }
  return 0;
}

int main(int argc, char** argv) { return test::main(argc, argv); }

// A flat grid with one vertex pushed through its ring, and the true normals as targets: the
// update of Sun et al. is at rest (every face is orthogonal to its target), so only the fold-over
// repair unfolds it, in the plane.
TEST_CASE(fold_over_is_unfolded)
{
  Mesh grid;
  CGAL::make_grid(10, 10, grid, true);
  Mesh::Vertex_index pushed;
  for(auto v : vertices(grid))
    if(grid.point(v) == Point(5, 5, 0))
      pushed = v;
  CHECK(pushed != Mesh::null_vertex());
  grid.point(pushed) = Point(6.6, 5.3, 0); // past its neighbour at (6, 5)
  const std::size_t folded = MD::count_folded_faces(grid);
  CHECK(folded > 0);
  // folded_face_map marks those faces, all of them around the pushed vertex
  auto marked = grid.add_property_map<Mesh::Face_index, bool>("f:folded", false).first;
  CHECK(MD::count_folded_faces(grid, params::folded_face_map(marked)) == folded);
  std::size_t marked_count = 0, marked_elsewhere = 0;
  for(auto f : faces(grid))
    if(marked[f])
    {
      ++marked_count;
      bool around = false;
      for(auto v : CGAL::vertices_around_face(halfedge(f, grid), grid))
        around = around || v == pushed;
      marked_elsewhere += around ? 0 : 1;
    }
  CHECK(marked_count == folded && marked_elsewhere == 0);
  grid.remove_property_map(marked);
  auto up = grid.add_property_map<Mesh::Face_index, Vector>("f:up", Vector(0, 0, 1)).first;

  Mesh kept = grid, repaired = grid;
  CHECK(MD::update_vertex_positions(kept, up, params::repair_fold_overs(false)));
  CHECK(MD::update_vertex_positions(repaired, up)); // the repair is on by default
  std::size_t kept_moved = 0;
  double off_plane = 0, border_move = 0;
  for(auto v : vertices(grid))
  {
    kept_moved += kept.point(v) == grid.point(v) ? 0 : 1;
    off_plane = std::max(off_plane, std::abs(repaired.point(v).z()));
    if(CGAL::is_border(v, grid))
      border_move = std::max(border_move, std::sqrt(CGAL::squared_distance(repaired.point(v), grid.point(v))));
  }
  std::cout << "  folded faces: " << folded << " pushed, " << MD::count_folded_faces(kept)
            << " without the repair, " << MD::count_folded_faces(repaired) << " with it; pushed vertex at "
            << repaired.point(pushed) << std::endl;
  CHECK(kept_moved == 0);
  CHECK(MD::count_folded_faces(kept) == folded);
  CHECK(MD::count_folded_faces(repaired) == 0);
  CHECK(off_plane == 0 && border_move == 0);
  // back inside the ring it was pushed out of (only so far: the grid is clean, its noise level 0,
  // and the tangential steps that do not unfold are bounded by it)
  CHECK(std::abs(repaired.point(pushed).x() - 5) < 1 && std::abs(repaired.point(pushed).y() - 5) < 1);

  // Targets that agree with the fold (each face's own normal, folded ones pointing down), as the
  // bilateral filter leaves a cluster of faces folded together: the tangential term leaves faces
  // that agree with their targets as they are, the fold sweep gives the folded ones their
  // neighbours' targets and unfolds them, in the plane.
  auto own = grid.add_property_map<Mesh::Face_index, Vector>("f:own", Vector(0, 0, 1)).first;
  for(auto f : faces(grid))
    own[f] = CGAL::Polygon_mesh_processing::compute_face_normal(f, grid);
  Mesh agreeing_kept = grid, agreeing = grid;
  CHECK(MD::update_vertex_positions(agreeing_kept, own, params::repair_fold_overs(false)));
  CHECK(MD::update_vertex_positions(agreeing, own));
  for(auto v : vertices(grid))
    off_plane = std::max(off_plane, std::abs(agreeing.point(v).z()));
  std::cout << "  targets agreeing with the fold: " << MD::count_folded_faces(agreeing_kept)
            << " folded faces without the repair, " << MD::count_folded_faces(agreeing) << " with it"
            << std::endl;
  CHECK(MD::count_folded_faces(agreeing_kept) == folded);
  CHECK(MD::count_folded_faces(agreeing) == 0);
  CHECK(off_plane == 0);

  // the same in the whole pipeline, on the shipped noisy fandisk: folded faces of the output
  // far fewer than the input's, and fewer than without the repair
  const Mesh noisy = load(shipped + "/fandisk_noisy.off");
  const std::size_t input = MD::count_folded_faces(noisy);
  for(MD::Guidance guidance : {MD::Guidance::none, MD::Guidance::patch})
    for(MD::Scheme scheme : {MD::Scheme::local, MD::Scheme::global})
    {
      Mesh with = noisy, without = noisy;
      CHECK(MD::denoise_mesh(with, params::guidance(guidance).scheme(scheme)));
      CHECK(MD::denoise_mesh(without, params::guidance(guidance).scheme(scheme).repair_fold_overs(false)));
      const std::size_t a = MD::count_folded_faces(with), b = MD::count_folded_faces(without);
      std::cout << "  fandisk_noisy, guidance " << int(guidance) << ", scheme " << int(scheme)
                << ": folded " << input << " -> " << a << " (" << b << " without the repair)" << std::endl;
      // at most a fifth of the input's with guidance, a third without: measured 2 and 0
      // guided, 26 and 27 plain (local, global; 23 and 22 before the tangential step was cut
      // where it would fold a face, which unfolds a little less here and folds far fewer faces
      // on scanner meshes)
      CHECK((guidance == MD::Guidance::patch ? 5 : 3) * a <= input);
      CHECK(a < b);
      CHECK(all_finite(with));
    }

  // A sliver folded across one of fandisk's creases, its corners on the crease: the directions
  // its targets leave free are the crease line, along which it cannot unfold, and the sweep moves
  // its vertices in the plane of their targets (shipped fandisk, Gaussian noise of 0.2 mean edge
  // lengths, seed 6, guided: 1 folded face left before, 0 now; E_v 1.0015 times that without the
  // repair, within the spread of the noise's draws: on the benchmark's fandisk gaussian-0.2 the
  // guided method's ratio has a standard deviation of 0.0025 over ten draws)
  const Mesh truth = load(shipped + "/fandisk.off");
  Mesh sliver = truth;
  MD::add_gaussian_noise(sliver, 0.2, 6);
  Mesh with = sliver, without = sliver;
  CHECK(MD::denoise_mesh(with, params::guidance(MD::Guidance::patch)));
  CHECK(MD::denoise_mesh(without, params::guidance(MD::Guidance::patch).repair_fold_overs(false)));
  const double ev_with = MD::vertex_error<Kernel>(with, truth), ev_without = MD::vertex_error<Kernel>(without, truth);
  const std::size_t folded_with = MD::count_folded_faces(with);
  std::cout << "  fandisk gaussian-0.2 seed 6, guided: folded " << MD::count_folded_faces(sliver) << " -> "
            << folded_with << " (" << MD::count_folded_faces(without)
            << " without the repair), E_v ratio " << ev_with / ev_without << std::endl;
  CHECK(folded_with == 0);
  CHECK(ev_with <= 1.005 * ev_without);
  return 0;
}

// maximum_displacement: no vertex ends farther than the bound from its input position, in every
// method (the guided one moves the vertices in many rounds, each measured from the input), on
// the shipped fandisk and on a public pair with impulsive noise; the bound costs E_v only where
// it bites, and the same bound on a scaled copy gives the scaled result.
TEST_CASE(maximum_displacement_holds)
{
  struct Input
  {
    std::string name;
    Mesh noisy, truth;
  };
  std::vector<Input> inputs;
  inputs.push_back({"fandisk_noisy", load(shipped + "/fandisk_noisy.off"), load(shipped + "/fandisk.off")});
  if(have_shared_data())
    inputs.push_back({"twelve_gd-0.5-impulsive", load(shared + "/noisy/twelve_gd-0.5-impulsive.obj"),
                      load(shared + "/clean/twelve.obj")});
  for(const Input& in : inputs)
  {
    const double mel = MD::mean_edge_length(in.truth);
    for(int method = 0; method < 3; ++method)
    {
      const auto base = method == 0   ? params::guidance(MD::Guidance::none).scheme(MD::Scheme::local)
                        : method == 1 ? params::guidance(MD::Guidance::patch).scheme(MD::Scheme::local)
                                      : params::guidance(MD::Guidance::none).scheme(MD::Scheme::global);
      Mesh free = in.noisy;
      CHECK(MD::denoise_mesh(free, base));
      double moved = 0;
      for(auto v : vertices(free))
        moved = std::max(moved, std::sqrt(CGAL::squared_distance(free.point(v), in.noisy.point(v))));
      for(double fraction : {0.5, 0.2})
      {
        const double d = fraction * mel;
        Mesh bounded = in.noisy;
        CHECK(MD::denoise_mesh(bounded, base.maximum_displacement(d)));
        double worst = 0;
        for(auto v : vertices(bounded))
          worst = std::max(worst, std::sqrt(CGAL::squared_distance(bounded.point(v), in.noisy.point(v))));
        const double e_free = MD::vertex_error<Kernel>(free, in.truth) / mel,
                     e_bounded = MD::vertex_error<Kernel>(bounded, in.truth) / mel;
        std::cout << "  " << in.name << ", method " << method << ", bound " << fraction
                  << " mel: largest move " << worst / mel << " mel (" << moved / mel
                  << " without the bound), E_v/mel " << e_bounded << " (" << e_free << ")" << std::endl;
        CHECK(worst <= d * (1 + 1e-12));
        CHECK(moved > d); // the bound bites
        CHECK(all_finite(bounded));
      }
    }
  }
  // the same bound, scaled with the mesh, gives the scaled result
  const Mesh& noisy = inputs.front().noisy;
  const double d = 0.3 * MD::mean_edge_length(noisy);
  Mesh a = noisy, b = noisy;
  for(auto v : vertices(b))
    b.point(v) = Point(8 * noisy.point(v).x(), 8 * noisy.point(v).y(), 8 * noisy.point(v).z());
  CHECK(MD::denoise_mesh(a, params::guidance(MD::Guidance::none).maximum_displacement(d)));
  CHECK(MD::denoise_mesh(b, params::guidance(MD::Guidance::none).maximum_displacement(8 * d)));
  double off = 0;
  for(auto v : vertices(a))
    off = std::max(off, std::sqrt(CGAL::squared_distance(Point(8 * a.point(v).x(), 8 * a.point(v).y(), 8 * a.point(v).z()), b.point(v))));
  std::cout << "  scaled by 8: results differ by " << off / (8 * d) << " of the bound" << std::endl;
  CHECK(off <= 1e-9 * 8 * d);
  return 0;
}

namespace {

// A flat grid of unit squares whose rows g0 + 1 .. g1 - 1 are missing, the gap bridged by one
// row of slivers from row g0 to row g1, as a scanner's triangulation bridges holes; every vertex
// off the border jittered in the plane. `gap` receives the vertices of rows g0 and g1.
Mesh bridged_grid(int n, int g0, int g1, std::vector<Mesh::Vertex_index>& gap)
{
  Mesh m;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  std::vector<std::vector<Mesh::Vertex_index>> v(n + 1, std::vector<Mesh::Vertex_index>(n + 1));
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
      if(j <= g0 || j >= g1)
      {
        const bool border = i == 0 || i == n || j == 0 || j == n;
        const double dx = border ? 0 : jitter(random), dy = border ? 0 : jitter(random);
        v[j][i] = m.add_vertex(Point(i + dx, j + dy, 0));
        if(j == g0 || j == g1)
          gap.push_back(v[j][i]);
      }
  auto quad = [&](int i, int j, int j1) {
    m.add_face(v[j][i], v[j][i + 1], v[j1][i + 1]);
    m.add_face(v[j][i], v[j1][i + 1], v[j1][i]);
  };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
      if(j < g0 || j >= g1)
        quad(i, j, j + 1);
  for(int i = 0; i < n; ++i)
    quad(i, g0, g1);
  return m;
}

} // namespace

// The vertices of faces that bridge a gap (an edge over 3 times the root mean square edge, and 8
// times as long as the face is high over it) take the repair's tangential step only to unfold a
// face, towards the centroids of their other faces: on a jittered plane with targets along its
// normal, the tangential term moves the other vertices in the plane and leaves those of the
// slivers where they are; pushed through its ring, one of them is unfolded.
TEST_CASE(gap_bridging_faces_keep_their_vertices)
{
  std::vector<Mesh::Vertex_index> gap;
  const Mesh grid = bridged_grid(24, 10, 22, gap); // slivers 1 wide and 12 long
  auto up = [](const Mesh& m) {
    return m.property_map<Mesh::Face_index, Vector>("f:up").first;
  };
  // the internal update, with the repair's noise bounds lifted (the grid is clean: they would
  // hold every vertex that unfolds nothing)
  namespace MDI = MD::internal;
  const MDI::Flat_mesh fm = MDI::read_problem(grid, MDI::Settings(), params::default_values(), false).mesh;
  MDI::Vertex_update u;
  u.iterations = 10;
  u.repair_fold_overs = true;
  u.tangential_bound = u.sweep_bound = HUGE_VAL;
  std::vector<MDI::Vec3> x = fm.points;
  CHECK(MDI::update_vertices(fm, std::vector<MDI::Vec3>(fm.number_of_faces(), MDI::Vec3{0, 0, 1}), u,
                             x, MDI::Progress{}));
  std::size_t gap_moved = 0, others_moved = 0;
  double off_plane = 0;
  for(auto v : vertices(grid))
  {
    const MDI::Vec3& y = x[fm.vertex(v.idx())];
    const bool moved = Point(y.x, y.y, y.z) != grid.point(v);
    const bool on_gap = std::find(gap.begin(), gap.end(), v) != gap.end();
    (on_gap ? gap_moved : others_moved) += moved ? 1 : 0;
    off_plane = std::max(off_plane, std::abs(y.z));
  }
  std::cout << "  bridged grid: " << gap_moved << " of " << gap.size()
            << " gap vertices moved, " << others_moved << " of " << num_vertices(grid) - gap.size()
            << " others" << std::endl;
  CHECK(gap_moved == 0);
  CHECK(others_moved > num_vertices(grid) / 2);
  CHECK(off_plane == 0);

  // a gap vertex pushed past its neighbour along the row folds its faces, and is unfolded
  Mesh pushed = grid;
  const Mesh::Vertex_index p = gap[5], q = gap[6]; // on row 10, columns 5 and 6
  pushed.point(p) = Point(pushed.point(q).x() + 0.5, pushed.point(p).y(), 0);
  const std::size_t folded = MD::count_folded_faces(pushed);
  CHECK(folded > 0);
  pushed.add_property_map<Mesh::Face_index, Vector>("f:up", Vector(0, 0, 1));
  CHECK(MD::update_vertex_positions(pushed, up(pushed)));
  std::cout << "  a gap vertex pushed through its ring: " << folded << " folded faces, "
            << MD::count_folded_faces(pushed) << " after the update" << std::endl;
  CHECK(MD::count_folded_faces(pushed) == 0);
  return 0;
}

// Raw range scans, whose triangulations bridge gaps with slivers of up to 35 mean edge lengths:
// the repair's tangential step, cut where it would fold a face and not taken at the slivers'
// vertices but to unfold (gap_bridging_faces_keep_their_vertices), adds no folds to speak of.
// Nor does it draw a vertex along a sliver, across the gap: no vertex ends farther from its
// input position than 2 mean edge lengths beyond the farthest of the update alone (the tangential
// term moves vertices along the surface by up to about one: 1.2 against 0.5 on rabbit). Measured
// on bunny-scan-bun000:
// 23 folded faces in the input, 19 in the output with the repair and 31 without it (60 with the
// repair before the slivers' vertices were held, 191 before the cut); the farthest vertex 4.2
// mean edge lengths from its input with the repair and without it (15.5 with the repair when the
// fold sweep still took the slivers' centroids); on rabbit, 0 folded faces either way (3 before).
TEST_CASE(scanner_mesh_gains_few_folds)
{
  for(const std::string name : {"bunny-scan-bun000.obj", "rabbit.obj"})
  {
    const std::string scan = shared + "/raw/" + name;
    if(!std::filesystem::exists(scan))
    {
      std::cout << "  skipped: " << scan << " is not there" << std::endl;
      return test::skipped;
    }
    const Mesh input = load(scan);
    Mesh with = input, without = input;
    CHECK(MD::denoise_mesh(with));
    CHECK(MD::denoise_mesh(without, params::repair_fold_overs(false)));
    const std::size_t folded = MD::count_folded_faces(input), a = MD::count_folded_faces(with),
                      b = MD::count_folded_faces(without);
    double farthest_with = 0, farthest_without = 0;
    for(auto v : vertices(input))
    {
      farthest_with = std::max(farthest_with, CGAL::squared_distance(with.point(v), input.point(v)));
      farthest_without =
        std::max(farthest_without, CGAL::squared_distance(without.point(v), input.point(v)));
    }
    farthest_with = std::sqrt(farthest_with);
    farthest_without = std::sqrt(farthest_without);
    std::cout << "  " << name << ": folded " << folded << " -> " << a << " (" << b
              << " without the repair); farthest move " << farthest_with << " ("
              << farthest_without << " without the repair)" << std::endl;
    CHECK(a <= b);
    CHECK(farthest_with <= farthest_without + 2 * MD::mean_edge_length(input));
    CHECK(all_finite(with));
  }
  return 0;
}

namespace {

// A cube [0, 1]^3 of n x n squares per side, each split into two triangles, facing outwards.
// Returns the integer lattice coordinates (0..n) of every vertex in `lattice`.
Mesh lattice_cube(int n, std::vector<std::array<int, 3>>& lattice)
{
  Mesh m;
  std::map<std::array<int, 3>, Mesh::Vertex_index> index;
  auto vertex = [&](std::array<int, 3> p) {
    auto it = index.find(p);
    if(it != index.end())
      return it->second;
    const Mesh::Vertex_index v = m.add_vertex(Point(double(p[0]) / n, double(p[1]) / n, double(p[2]) / n));
    lattice.push_back(p);
    return index[p] = v;
  };
  // origin, u, v with u x v the outward normal
  const int sides[6][9] = {{n, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0, 0, 0, 1, 0, 1, 0},
                           {0, n, 0, 0, 0, 1, 1, 0, 0}, {0, 0, 0, 1, 0, 0, 0, 0, 1},
                           {0, 0, n, 1, 0, 0, 0, 1, 0}, {0, 0, 0, 0, 1, 0, 1, 0, 0}};
  for(const auto& s : sides)
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < n; ++j)
      {
        auto at = [&](int a, int b) {
          return vertex({s[0] + a * s[3] + b * s[6], s[1] + a * s[4] + b * s[7], s[2] + a * s[5] + b * s[8]});
        };
        const auto p = at(i, j), q = at(i + 1, j), r = at(i + 1, j + 1), t = at(i, j + 1);
        m.add_face(p, q, r);
        m.add_face(p, r, t);
      }
  return m;
}

} // namespace

// A noisy cube keeps its corners and edges where they are: the fold-over repair moves a vertex
// on an edge only along it and a corner not at all. Measured at 0.2 mel of Gaussian noise, in
// mean edge lengths, without and with the repair: plain filter, corners 0.19 / 0.19 from their
// place and edge vertices 0.23 / 0.22 from their lines; guided, corners 0.65 / 0.88 (the guided
// rounds see the relaxed faces and round the corners more), edge vertices 0.18 / 0.21. The
// tolerances: with the repair, corners within 0.25 (plain) and 1.0 (guided), edge vertices
// within 0.25; and no worse than without it by more than 0.02 (plain), 0.3 (guided corners) and
// 0.05 (guided edge vertices).
TEST_CASE(cube_keeps_edges_and_corners)
{
  const int n = 16;
  std::vector<std::array<int, 3>> lattice;
  const Mesh cube = lattice_cube(n, lattice);
  CHECK(CGAL::is_closed(cube) && num_faces(cube) == 6 * 2 * n * n);
  Mesh noisy = cube;
  MD::add_noise(noisy, MD::Noise::gaussian, 0.2, 5);
  const double mel = 1.0 / n;
  for(MD::Guidance guidance : {MD::Guidance::none, MD::Guidance::patch})
  {
    double kept_corner = 0, kept_edge = 0;
    for(bool repair : {false, true})
    {
      Mesh m = noisy;
      CHECK(MD::denoise_mesh(m, params::guidance(guidance).repair_fold_overs(repair)));
      double corner = 0, edge = 0;
      for(std::size_t i = 0; i < lattice.size(); ++i)
      {
        const auto& l = lattice[i];
        const Point& p = m.point(Mesh::Vertex_index(std::uint32_t(i)));
        const double x[3] = {p.x(), p.y(), p.z()};
        int on = 0; // coordinates on a face of the cube
        double d2 = 0;
        for(int k = 0; k < 3; ++k)
          if(l[k] == 0 || l[k] == n)
          {
            ++on;
            const double target = l[k] == 0 ? 0.0 : 1.0;
            d2 += (x[k] - target) * (x[k] - target);
          }
        if(on == 3)
          corner = std::max(corner, std::sqrt(d2) / mel);
        else if(on == 2)
          edge = std::max(edge, std::sqrt(d2) / mel);
      }
      std::cout << "  guidance " << int(guidance) << ", repair " << repair << ": folded "
                << MD::count_folded_faces(noisy) << " -> " << MD::count_folded_faces(m)
                << ", corners within " << corner << " mel, edge vertices within " << edge
                << " mel of their lines" << std::endl;
      CHECK(all_finite(m));
      const bool guided = guidance == MD::Guidance::patch;
      if(!repair)
      {
        kept_corner = corner;
        kept_edge = edge;
        continue;
      }
      CHECK(MD::count_folded_faces(m) == 0);
      CHECK(corner < (guided ? 1.0 : 0.25));
      CHECK(edge < 0.25);
      CHECK(corner < kept_corner + (guided ? 0.3 : 0.02));
      CHECK(edge < kept_edge + (guided ? 0.05 : 0.02));
    }
  }
  return 0;
}

// The caller's creases (edge_is_constrained_map) with Crease_motion::along: a cube whose 12
// edges are constrained and whose other vertices carry noise. Each corner stays exactly where it was, each edge vertex on
// its edge's line (within 1e-9 of the edge length), and E_v is below that of the same run
// without the constraint; for the plain and guided local filters and the global scheme, and
// with each of the three neighbourhoods.
TEST_CASE(cube_with_constrained_edges)
{
  const int n = 12;
  std::vector<std::array<int, 3>> lattice;
  const Mesh cube = lattice_cube(n, lattice);
  // the coordinates of a lattice point on the cube's faces: bit 2k for l[k] == 0, 2k + 1 for n
  auto on = [&](Mesh::Vertex_index v) {
    unsigned b = 0;
    for(int k = 0; k < 3; ++k)
      b |= (lattice[v][k] == 0 ? 1u : 0u) << (2 * k) | (lattice[v][k] == n ? 1u : 0u) << (2 * k + 1);
    return b;
  };
  auto bits = [](unsigned b) { int c = 0; for(; b; b &= b - 1) ++c; return c; };
  Mesh noisy = cube;
  MD::add_noise(noisy, MD::Noise::gaussian, 0.3, 11);
  for(auto v : vertices(cube))
    if(bits(on(v)) >= 2)
      noisy.point(v) = cube.point(v); // no noise on the edges
  auto creases = noisy.add_property_map<Mesh::Edge_index, bool>("e:crease", false).first;
  std::size_t constrained = 0;
  for(auto e : edges(noisy))
    if(bits(on(source(halfedge(e, noisy), noisy)) & on(target(halfedge(e, noisy), noisy))) >= 2)
    {
      creases[e] = true;
      ++constrained;
    }
  CHECK(constrained == std::size_t(12 * n));
  const double mel = MD::mean_edge_length(cube);
  struct Run
  {
    const char* name;
    MD::Guidance guidance;
    MD::Scheme scheme;
    MD::Face_neighborhood neighborhood;
  };
  const Run runs[] = {{"plain, vertex", MD::Guidance::none, MD::Scheme::local, MD::Face_neighborhood::vertex},
                      {"plain, edge", MD::Guidance::none, MD::Scheme::local, MD::Face_neighborhood::edge},
                      {"plain, radius", MD::Guidance::none, MD::Scheme::local, MD::Face_neighborhood::radius},
                      {"guided", MD::Guidance::patch, MD::Scheme::local, MD::Face_neighborhood::radius},
                      {"global", MD::Guidance::none, MD::Scheme::global, MD::Face_neighborhood::vertex},
                      {"global guided", MD::Guidance::patch, MD::Scheme::global, MD::Face_neighborhood::radius}};
  for(const Run& r : runs)
  {
    const auto np = params::guidance(r.guidance).scheme(r.scheme).face_neighborhood(r.neighborhood);
    Mesh free = noisy, held = noisy;
    CHECK(MD::denoise_mesh(free, np));
    CHECK(MD::denoise_mesh(held, np.edge_is_constrained_map(creases).crease_motion(MD::Crease_motion::along)));
    CHECK(all_finite(held));
    bool corners_kept = true;
    double off_line = 0; // of the edge vertices, in edge lengths (1)
    for(auto v : vertices(held))
    {
      const unsigned b = on(v);
      if(bits(b) == 3)
        corners_kept = corners_kept && held.point(v) == cube.point(v);
      else if(bits(b) == 2)
      {
        const Point& p = held.point(v);
        const double x[3] = {p.x(), p.y(), p.z()};
        double d2 = 0;
        for(int k = 0; k < 3; ++k)
          if(b & (3u << (2 * k)))
          {
            const double target = (b & (1u << (2 * k))) ? 0.0 : 1.0;
            d2 += (x[k] - target) * (x[k] - target);
          }
        off_line = std::max(off_line, std::sqrt(d2));
      }
    }
    const double ev_free = MD::vertex_error<Kernel>(free, cube) / mel,
                 ev_held = MD::vertex_error<Kernel>(held, cube) / mel;
    std::cout << "  " << r.name << ": E_v " << ev_free << " -> " << ev_held
              << " with the creases; edge vertices within " << off_line << " of their lines, "
              << "folded " << MD::count_folded_faces(held) << std::endl;
    CHECK(corners_kept);
    CHECK(off_line <= 1e-9);
    CHECK(ev_held < ev_free);
  }
  // no edge constrained: the same bits as without the map
  {
    auto none = noisy.add_property_map<Mesh::Edge_index, bool>("e:none", false).first;
    Mesh a = noisy, b = noisy;
    CHECK(MD::denoise_mesh(a));
    CHECK(MD::denoise_mesh(b, params::edge_is_constrained_map(none)));
    CHECK(same_points(a, b));
  }
  return 0;
}

// block_gd-0.4 with its true creases: the edges whose faces meet at more than 60 degrees on the
// clean model, carried over to the noisy one by vertex index (the two files share their vertex
// order). E_v against the same run without the creases, plain, guided and global, with each
// crease motion. The crease vertices of this model carry the noise of the rest: kept on their
// noisy crease lines (Crease_motion::along) they stay noisy and E_v rises, which the test
// reports; fitted with the others (Crease_motion::fit), E_v drops below the unconstrained run's.
TEST_CASE(block_with_true_creases)
{
  if(!have_shared_data())
    return test::skipped;
  const Mesh truth = load(shared + "/clean/block.obj");
  const Mesh noisy = load(shared + "/noisy/block_gd-0.4.obj");
  CHECK(num_vertices(truth) == num_vertices(noisy) && num_faces(truth) == num_faces(noisy));
  const double cos_limit = std::cos(60.0 * CGAL_PI / 180.0);
  Mesh base = noisy;
  auto creases = base.add_property_map<Mesh::Edge_index, bool>("e:crease", false).first;
  std::size_t count = 0;
  for(auto e : edges(truth))
  {
    const auto h = halfedge(e, truth);
    if(is_border_edge(h, truth))
      continue;
    const Vector a = CGAL::Polygon_mesh_processing::compute_face_normal(face(h, truth), truth);
    const Vector b = CGAL::Polygon_mesh_processing::compute_face_normal(face(opposite(h, truth), truth), truth);
    if(a * b >= cos_limit)
      continue;
    const auto n = CGAL::halfedge(source(h, truth), target(h, truth), base); // same indices
    CHECK(n.second);
    if(n.second)
    {
      creases[edge(n.first, base)] = true;
      ++count;
    }
  }
  std::cout << "  " << count << " crease edges" << std::endl;
  CHECK(count > 500);
  const double mel = MD::mean_edge_length(truth);
  struct Run
  {
    const char* name;
    MD::Guidance guidance;
    MD::Scheme scheme;
  };
  for(const Run& r : {Run{"defaults", MD::Guidance::automatic, MD::Scheme::local},
                      Run{"plain", MD::Guidance::none, MD::Scheme::local},
                      Run{"guided", MD::Guidance::patch, MD::Scheme::local},
                      Run{"global", MD::Guidance::none, MD::Scheme::global}})
  {
    const auto np = params::guidance(r.guidance).scheme(r.scheme);
    Mesh free = base;
    CHECK(MD::denoise_mesh(free, np));
    const double ev_free = MD::vertex_error<Kernel>(free, truth) / mel;
    for(MD::Crease_motion motion : {MD::Crease_motion::along, MD::Crease_motion::fit})
    {
      Mesh held = base;
      CHECK(MD::denoise_mesh(held, np.edge_is_constrained_map(creases).crease_motion(motion)));
      CHECK(all_finite(held));
      const double ev_held = MD::vertex_error<Kernel>(held, truth) / mel;
      std::cout << "  " << r.name << (motion == MD::Crease_motion::fit ? ", fit" : ", along")
                << ": E_v " << ev_free << " -> " << ev_held << " (" << std::setprecision(3)
                << 100 * (ev_held / ev_free - 1) << std::setprecision(6) << "%), folded "
                << MD::count_folded_faces(free) << " -> " << MD::count_folded_faces(held)
                << std::endl;
      if(motion == MD::Crease_motion::fit)
        CHECK(ev_held < 0.97 * ev_free);
    }
  }
  return 0;
}

// A face range (denoise_mesh(faces, tm, np) and the filters): the faces of one half of the
// shipped fandisk. The vertices with a face outside (the region's border and everything beyond)
// keep their positions to the bit, and the filters give the faces outside their input normals;
// E_v drops; the whole mesh as the range gives the bits of the call without one; a face of
// another mesh is refused and the mesh is unchanged.
TEST_CASE(face_range_is_a_region)
{
  const Mesh truth = load(shipped + "/fandisk.off");
  const Mesh noisy = load(shipped + "/fandisk_noisy.off");
  const double mel = MD::mean_edge_length(truth);
  std::vector<double> xs;
  for(auto f : faces(noisy))
    xs.push_back(CGAL::centroid(noisy.point(source(halfedge(f, noisy), noisy)),
                                noisy.point(target(halfedge(f, noisy), noisy)),
                                noisy.point(target(next(halfedge(f, noisy), noisy), noisy))).x());
  std::vector<double> sorted = xs;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  std::vector<Mesh::Face_index> region;
  std::vector<char> inside(num_faces(noisy), 0);
  for(auto f : faces(noisy))
    if(xs[f.idx()] < median)
    {
      region.push_back(f);
      inside[f.idx()] = 1;
    }
  // the vertices that may move: all their faces inside
  std::vector<char> movable(num_vertices(noisy), 1);
  for(auto f : faces(noisy))
    if(!inside[f.idx()])
      for(auto v : vertices_around_face(halfedge(f, noisy), noisy))
        movable[v.idx()] = 0;
  struct Run
  {
    const char* name;
    MD::Guidance guidance;
    MD::Scheme scheme;
  };
  const double ev_input = MD::vertex_error<Kernel>(noisy, truth) / mel;
  for(const Run& r : {Run{"plain", MD::Guidance::none, MD::Scheme::local},
                      Run{"guided", MD::Guidance::patch, MD::Scheme::local},
                      Run{"global", MD::Guidance::none, MD::Scheme::global}})
  {
    const auto np = params::guidance(r.guidance).scheme(r.scheme);
    Mesh m = noisy, whole = noisy, all = noisy;
    CHECK(MD::denoise_mesh(region, m, np));
    CHECK(MD::denoise_mesh(whole, np));
    CHECK(MD::denoise_mesh(faces(all), all, np));
    bool outside_kept = true, all_same = true;
    std::size_t moved = 0;
    for(auto v : vertices(m))
    {
      if(!movable[v.idx()])
        outside_kept = outside_kept && m.point(v) == noisy.point(v);
      moved += m.point(v) != noisy.point(v) ? 1 : 0;
      all_same = all_same && all.point(v) == whole.point(v);
    }
    const double ev = MD::vertex_error<Kernel>(m, truth) / mel,
                 ev_whole = MD::vertex_error<Kernel>(whole, truth) / mel;
    std::cout << "  " << r.name << ": E_v " << ev_input << " -> " << ev << " with half the faces ("
              << ev_whole << " with all), " << moved << " vertices moved" << std::endl;
    CHECK(outside_kept);
    CHECK(all_same);
    CHECK(moved > num_vertices(noisy) / 3);
    CHECK(ev < ev_input && ev > ev_whole);
  }
  // the filters alone: the faces outside keep their normals
  for(bool global : {false, true})
  {
    Mesh m = noisy;
    auto out = m.add_property_map<Mesh::Face_index, Vector>("f:out").first;
    if(global)
      CHECK(MD::filter_face_normals_global(region, m, out));
    else
      CHECK(MD::filter_face_normals_local(region, m, out));
    bool kept = true, changed = false;
    for(auto f : faces(m))
    {
      const Vector n = CGAL::Polygon_mesh_processing::compute_face_normal(f, noisy);
      const double d = std::sqrt((out[f] - n).squared_length());
      if(!inside[f.idx()])
        kept = kept && d < 1e-12;
      else
        changed = changed || d > 1e-3;
    }
    CHECK(kept);
    CHECK(changed);
  }
  // a face of another mesh, whose index is past this one's
  {
    Mesh bigger = noisy;
    CGAL::make_triangle(Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), bigger);
    std::vector<Mesh::Face_index> stranger{*std::prev(faces(bigger).end())};
    Mesh m = noisy;
    CHECK_THROWS(MD::denoise_mesh(stranger, m), std::invalid_argument);
    CHECK(same_points(m, noisy));
  }
  return 0;
}

// The automatic parameters: automatic_parameters reports what denoise_mesh uses (the same bits
// when they are given by hand), the noise estimate follows the noise, ignores scale and threads,
// strength scales the amount of smoothing, and a bad strength is refused.
TEST_CASE(automatic_parameters_are_what_denoise_mesh_uses)
{
  const Mesh truth = load(shipped + "/fandisk.off");
  const Mesh noisy = load(shipped + "/fandisk_noisy.off");
  const double clean_level = MD::estimate_noise_level(truth);
  const double level = MD::estimate_noise_level(noisy);
  std::cout << "  noise level: clean " << clean_level << ", noisy " << level << "\n";
  CHECK(clean_level >= 0 && clean_level < 0.03);
  CHECK(level > 0.1 && level < 0.4); // 0.3 mel of Gaussian noise in random directions
  const Mesh scaled = scaled_about_origin(noisy, 1000.0);
  CHECK(std::abs(MD::estimate_noise_level(scaled) / level - 1) < 1e-9);
  CHECK(MD::estimate_noise_level<CGAL::Parallel_if_available_tag>(noisy) == level);
  {
    // the tail and the isolated outliers that choose K: the same at any scale and thread
    // count; the clean model's sharp edges make a long tail but no isolated outliers, impulses
    // make isolated outliers
    const MD::Automatic_parameters a = MD::automatic_parameters(noisy);
    const MD::Automatic_parameters b = MD::automatic_parameters(scaled);
    const MD::Automatic_parameters c = MD::automatic_parameters<CGAL::Parallel_if_available_tag>(noisy);
    CHECK(std::abs(b.noise_tail / a.noise_tail - 1) < 1e-9 && b.isolated_outliers == a.isolated_outliers);
    CHECK(c.noise_tail == a.noise_tail && c.isolated_outliers == a.isolated_outliers);
    CHECK(b.number_of_iterations == a.number_of_iterations);
    const MD::Automatic_parameters clean = MD::automatic_parameters(truth);
    Mesh impulsive = truth;
    MD::add_noise(impulsive, MD::Noise::impulsive, 0.5, 11, 0.1);
    const MD::Automatic_parameters imp = MD::automatic_parameters(impulsive);
    std::cout << "  tail / isolated outliers: clean " << clean.noise_tail << " / " << clean.isolated_outliers
              << ", Gaussian noise " << a.noise_tail << " / " << a.isolated_outliers
              << ", impulses " << imp.noise_tail << " / " << imp.isolated_outliers << "\n";
    CHECK(clean.noise_tail > 3 && clean.isolated_outliers < 0.01);
    CHECK(a.noise_tail > 1 && a.noise_tail < 1.5); // Gaussian residuals: about 1
    CHECK(imp.isolated_outliers > 1.2 * a.isolated_outliers && imp.noise_tail > 1.5);
    // impulses get more iterations than their noise level alone would give
    const auto plain = params::guidance(MD::Guidance::none);
    const MD::Automatic_parameters ip = MD::automatic_parameters(impulsive, plain);
    MD::internal::Noise_estimate level_alone;
    level_alone.level = ip.noise_level;
    CHECK(ip.number_of_iterations >
          MD::internal::automatic_normal_iterations(level_alone, 1.0, ip.filter_decay));
    // measured on a sample of the vertices (as on large meshes), and the neighbours of its
    // outliers: the same for any thread count, and close to the measure on every vertex
    const auto flat = MD::internal::read_problem(impulsive, MD::internal::Settings(),
                                                 params::default_values(), false).mesh;
    const std::size_t nv = flat.number_of_vertices();
    const MD::internal::Noise_estimate all = MD::internal::estimate_noise(flat, {}, nv);
    CHECK(all.level == imp.noise_level && all.isolated == imp.isolated_outliers);
    const MD::internal::Noise_estimate part = MD::internal::estimate_noise(flat, {}, nv / 3);
    const MD::internal::Noise_estimate part2 = MD::internal::estimate_noise(
      flat, MD::internal::execution_of<CGAL::Parallel_if_available_tag>(), nv / 3);
    CHECK(part.level == part2.level && part.tail == part2.tail && part.isolated == part2.isolated);
    CHECK(std::abs(part.level / all.level - 1) < 0.1 && std::abs(part.tail / all.tail - 1) < 0.1 &&
          std::abs(part.isolated - all.isolated) < 0.01);
  }

  for(MD::Scheme scheme : {MD::Scheme::local, MD::Scheme::global})
    for(MD::Guidance guidance : {MD::Guidance::none, MD::Guidance::patch, MD::Guidance::automatic})
    {
      // automatic: below 0.28 the plain filter, its K (7 here) going on from the guidance's trial
      const auto np = params::scheme(scheme).guidance(guidance);
      const MD::Automatic_parameters a = MD::automatic_parameters(noisy, np);
      CHECK(a.noise_level == level);
      Mesh automatic = noisy, by_hand = noisy;
      CHECK(MD::denoise_mesh(automatic, np));
      CHECK(MD::denoise_mesh(by_hand, np.sigma_s(a.sigma_s).sigma_c(a.sigma_c)
                                        .number_of_iterations(a.number_of_iterations)
                                        .lambda(a.lambda)
                                        .number_of_vertex_iterations(a.number_of_vertex_iterations)
                                        .face_neighborhood(a.face_neighborhood)
                                        .interleave_vertex_updates(a.interleave_vertex_updates)));
      double worst = 0;
      for(auto v : vertices(noisy))
        worst = std::max(worst, std::sqrt(CGAL::squared_distance(automatic.point(v), by_hand.point(v))));
      CHECK(worst == 0);
      CHECK(errors(automatic, truth).ev < 0.6 * errors(noisy, truth).ev);
      // empty std::optional values count as not given, and chosen_parameters reports what the
      // call chose: the same run and the same report as automatic_parameters
      {
        MD::Automatic_parameters chosen;
        chosen.number_of_iterations = 12345;
        Mesh forwarded = noisy;
        CHECK(MD::denoise_mesh(forwarded, np.sigma_s(std::optional<double>())
                                            .sigma_c(std::optional<double>())
                                            .number_of_iterations(std::optional<long>())
                                            .lambda(std::optional<double>())
                                            .number_of_vertex_iterations(std::optional<int>())
                                            .face_neighborhood(std::optional<MD::Face_neighborhood>())
                                            .neighborhood_radius(std::optional<double>())
                                            .interleave_vertex_updates(std::optional<bool>())
                                            .maximum_displacement(std::optional<double>())
                                            .chosen_parameters(&chosen)));
        CHECK(same_points(forwarded, automatic));
        CHECK(chosen.noise_level == a.noise_level && chosen.noise_tail == a.noise_tail &&
              chosen.filter_decay == a.filter_decay && chosen.guidance == a.guidance &&
              chosen.scheme == a.scheme && chosen.face_neighborhood == a.face_neighborhood &&
              chosen.neighborhood_radius == a.neighborhood_radius && chosen.sigma_s == a.sigma_s &&
              chosen.sigma_c == a.sigma_c && chosen.number_of_iterations == a.number_of_iterations &&
              chosen.lambda == a.lambda &&
              chosen.number_of_vertex_iterations == a.number_of_vertex_iterations &&
              chosen.interleave_vertex_updates == a.interleave_vertex_updates &&
              chosen.recompute_weights == a.recompute_weights &&
              chosen.repair_fold_overs == a.repair_fold_overs &&
              chosen.planar_share == a.planar_share &&
              chosen.piecewise_planar == a.piecewise_planar);
        // a std::optional that holds a value is that value, checked as such
        Mesh held = noisy, plain_value = noisy;
        CHECK(MD::denoise_mesh(held, np.number_of_iterations(std::optional<long>(2))
                                       .sigma_s(std::optional<double>(0.5))));
        CHECK(MD::denoise_mesh(plain_value, np.number_of_iterations(2).sigma_s(0.5)));
        CHECK(same_points(held, plain_value));
        CHECK_THROWS(MD::denoise_mesh(held, np.sigma_s(std::optional<double>(-1.0))), std::invalid_argument);
        CHECK_THROWS(MD::denoise_mesh(held, np.number_of_iterations(std::optional<long>(-3))), std::invalid_argument);
      }
      // strength: more smoothing for s > 1, less for s < 1
      const MD::Automatic_parameters more = MD::automatic_parameters(noisy, np.strength(2.0));
      const MD::Automatic_parameters less = MD::automatic_parameters(noisy, np.strength(0.5));
      if(scheme == MD::Scheme::local)
      {
        CHECK(more.number_of_iterations > a.number_of_iterations);
        CHECK(less.number_of_iterations < a.number_of_iterations);
      }
      else
      {
        CHECK(more.lambda < a.lambda);
        CHECK(less.lambda > a.lambda);
      }
      // a value given is returned as given
      CHECK(MD::automatic_parameters(noisy, np.number_of_iterations(7)).number_of_iterations == 7);
      CHECK(MD::automatic_parameters(noisy, np.lambda(0.5)).lambda == 0.5);
    }
  {
    // at low noise the plain filter's decay scales K: measured there, the same at any scale and
    // thread count, and not measured at the shipped mesh's level or with K given
    const auto plain = params::guidance(MD::Guidance::none);
    Mesh low = truth;
    MD::add_noise(low, MD::Noise::gaussian, 0.1, 17);
    const Mesh low_scaled = scaled_about_origin(low, 1000.0);
    const MD::Automatic_parameters a = MD::automatic_parameters(low, plain);
    const MD::Automatic_parameters b = MD::automatic_parameters(low_scaled, plain);
    const MD::Automatic_parameters c = MD::automatic_parameters<CGAL::Parallel_if_available_tag>(low, plain);
    std::cout << "  filter decay at 0.1 mel of noise: " << a.filter_decay << " (level "
              << a.noise_level << ", K " << a.number_of_iterations << ")\n";
    CHECK(a.noise_level < MD::internal::decay_none_above);
    CHECK(a.filter_decay > 0 && a.filter_decay < MD::internal::decay_reference); // a CAD model settles
    CHECK(std::abs(b.filter_decay / a.filter_decay - 1) < 1e-4 &&
          b.number_of_iterations == a.number_of_iterations);
    CHECK(c.filter_decay == a.filter_decay && c.number_of_iterations == a.number_of_iterations);
    const MD::internal::Noise_estimate n = noise_of(a);
    CHECK(a.number_of_iterations == MD::internal::automatic_normal_iterations(n, 1.0, a.filter_decay));
    CHECK(a.number_of_iterations > MD::internal::automatic_normal_iterations(n, 1.0));
    // the run reuses the measurement's iterations: the same bits as K given by hand, on any
    // number of threads
    Mesh automatic = low, by_hand = low, parallel = low;
    CHECK(MD::denoise_mesh(automatic, plain));
    CHECK(MD::denoise_mesh(by_hand, plain.sigma_s(a.sigma_s).sigma_c(a.sigma_c)
                                      .number_of_iterations(a.number_of_iterations)));
    CHECK(MD::denoise_mesh<CGAL::Parallel_if_available_tag>(parallel, plain));
    CHECK(same_points(automatic, by_hand));
    CHECK(same_points(automatic, parallel));
    // measured wherever sigma_s is automatic too below 0.28 (the trial of the shares)
    CHECK(MD::automatic_parameters(noisy, plain).filter_decay > 0);
    CHECK(MD::automatic_parameters(noisy, plain.sigma_s(0.4)).filter_decay == -1);
    CHECK(MD::automatic_parameters(low, plain.number_of_iterations(3)).filter_decay == -1);
    CHECK(MD::automatic_parameters(low, params::scheme(MD::Scheme::global)).filter_decay == -1);
  }
  // the plain Scheme I defaults: more iterations on more noise
  Mesh noisier = truth;
  MD::add_noise(noisier, MD::Noise::gaussian, 0.8, 7);
  const auto plain = params::guidance(MD::Guidance::none);
  CHECK(MD::automatic_parameters(noisier, plain).number_of_iterations >
        MD::automatic_parameters(noisy, plain).number_of_iterations);
  // Guidance::automatic, the default: the plain filter below a noise level of 0.28, the guided
  // method from it on (local scheme) where the noise in random directions folds many faces, with
  // the bits of the method chosen given by hand; the global scheme stays plain
  for(const Mesh* input : std::initializer_list<const Mesh*>{&noisy, &noisier})
  {
    const MD::Automatic_parameters a = MD::automatic_parameters(*input);
    const bool high = a.noise_level >= 0.28;
    std::cout << "  automatic guidance: noise level " << a.noise_level << ", folded share "
              << a.folded_share << ", " << (a.guidance == MD::Guidance::patch ? "patch" : "none")
              << "\n";
    CHECK(a.guidance == (high ? MD::Guidance::patch : MD::Guidance::none));
    CHECK(high ? a.folded_share >= MD::internal::guided_plain_folded_below && a.planar_share == -1
               : a.folded_share == -1);
    CHECK(MD::automatic_parameters(*input, params::scheme(MD::Scheme::global)).guidance ==
          MD::Guidance::none);
    Mesh automatic = *input, by_hand = *input;
    CHECK(MD::denoise_mesh(automatic));
    CHECK(MD::denoise_mesh(by_hand, params::guidance(a.guidance)));
    CHECK(same_points(automatic, by_hand));
    CHECK(errors(automatic, truth).ev < 0.6 * errors(*input, truth).ev);
  }
  CHECK(MD::automatic_parameters(noisy).noise_level < 0.28);
  CHECK(MD::automatic_parameters(noisier).noise_level >= 0.28);
  // and the guided rounds: more on more noise, at least 3 on a clean mesh
  const auto patch = params::guidance(MD::Guidance::patch);
  CHECK(MD::automatic_parameters(noisier, patch).number_of_iterations >
        MD::automatic_parameters(noisy, patch).number_of_iterations);
  CHECK(MD::automatic_parameters(truth, patch).number_of_iterations == 3);
  for(double bad : {0.0, -1.0, 1000.0, std::numeric_limits<double>::quiet_NaN()})
  {
    Mesh m = noisy;
    bool threw = false;
    try { MD::denoise_mesh(m, params::strength(bad)); }
    catch(const std::invalid_argument&) { threw = true; }
    CHECK(threw);
    CHECK(m.point(*vertices(m).begin()) == noisy.point(*vertices(noisy).begin()));
  }
  return 0;
}

namespace {

// A spherical cap over a disk sampled in rings whose spacing grows with the radius, so that the
// faces near the rim are some 20 times the size of those near the centre (a hole there).
Mesh uneven_cap(bool flat = false) // flat: the same rings in the plane z = 0, an annulus
{
  Mesh m;
  const int around = 64, rings = 32;
  const double grow = 1.0 + 2.0 * CGAL_PI / around;
  std::vector<Mesh::Vertex_index> v;
  double r = 0.05;
  for(int k = 0; k < rings; ++k, r *= grow)
    for(int a = 0; a < around; ++a)
    {
      const double t = (2.0 * CGAL_PI * (a + 0.5 * (k % 2))) / around, x = r * std::cos(t),
                   y = r * std::sin(t);
      v.push_back(m.add_vertex(Point(x, y, flat ? 0.0 : std::sqrt(4.0 - x * x - y * y))));
    }
  for(int k = 0; k + 1 < rings; ++k)
    for(int a = 0; a < around; ++a)
    {
      const int b = (a + 1) % around, s = k % 2; // odd rings are turned by half a step
      const auto p = v[k * around + a], q = v[k * around + b];
      const auto p1 = v[(k + 1) * around + a], q1 = v[(k + 1) * around + b];
      if(s == 0)
      {
        m.add_face(p, q, p1);
        m.add_face(q, q1, p1);
      }
      else
      {
        m.add_face(p, q, q1);
        m.add_face(p, q1, p1);
      }
    }
  return m;
}

} // namespace

// adaptive_sigma_c(true): on a mesh whose faces differ much in size, one spatial width barely smooths
// the large faces (their neighbours lie several widths away); scaling it by the local spacing
// smooths them as the small ones. On the locally refined cylinder of the shared data at 0.1 mel
// of Gaussian noise, Scheme I's defaults measured 0.0484 mel with one width and 0.0341 adaptive
// (doc/results.md, "Adaptive sigma_c"); checked below, both schemes below 0.8 times, and the
// defaults choose it there. Here, on a cap whose faces grow 20-fold towards the rim, the
// contract: a given width is scaled the same, the defaults choose from the spacing (on for this
// cap, most of whose area is in its large faces; off on an even mesh), and a radius
// neighbourhood keeps one width.
// At low noise the level alone cannot tell fine organic detail from a CAD model: the filter's
// decay gives the organic model fewer iterations and the CAD model more, and each comes out
// closer to its ground truth than with the level's K alone.
TEST_CASE(low_noise_iterations_follow_the_filter_decay)
{
  if(!have_shared_data())
    return test::skipped;
  const auto plain = params::guidance(MD::Guidance::none);
  for(const auto& [name, seed, organic] : {std::tuple{"bunny", 5, true}, std::tuple{"fandisk", 17, false}})
  {
    const Mesh truth = load(shared + "/clean/" + name + ".obj");
    Mesh noisy = truth;
    MD::add_noise(noisy, MD::Noise::gaussian, 0.1, seed);
    const MD::Automatic_parameters a = MD::automatic_parameters(noisy, plain);
    const MD::internal::Noise_estimate n = noise_of(a);
    const unsigned level_alone = MD::internal::automatic_normal_iterations(n, 1.0);
    Mesh with_decay = noisy, without = noisy;
    CHECK(MD::denoise_mesh(with_decay, plain));
    CHECK(MD::denoise_mesh(without, plain.number_of_iterations(level_alone)));
    const double ev = errors(with_decay, truth).ev, ev_alone = errors(without, truth).ev;
    std::cout << "  " << name << " at 0.1 mel: decay " << a.filter_decay << ", K "
              << a.number_of_iterations << " (level alone " << level_alone << "), E_v " << ev
              << " (" << ev_alone << ")\n";
    CHECK(organic ? a.filter_decay > MD::internal::decay_reference
                  : a.filter_decay < MD::internal::decay_reference);
    CHECK(organic ? a.number_of_iterations < level_alone : a.number_of_iterations > level_alone);
    CHECK(ev < ev_alone);
  }
  return 0;
}

// Strong noise (a noise level from 0.28 to 0.45) along the normals of an organic model: few
// folded faces and, in the plain filter's trial, a planar share under 0.2, so the defaults keep
// the plain filter, closer to the ground truth than the guided method; the same bits as
// Guidance::none, and the same choice at another scale. Noise in random directions of the same
// level folds many faces and gets the guided method without a trial; twelve, with noise along
// its normals, reads a larger planar share and is guided too; and with K given, the guided
// method runs without measuring.
TEST_CASE(strong_noise_along_organic_normals_keeps_the_plain_filter)
{
  if(!have_shared_data())
    return test::skipped;
  const Mesh truth = load(shared + "/clean/bunny.obj");
  Mesh noisy = truth;
  MD::add_noise(noisy, MD::Noise::gaussian_normal, 0.3, 3);
  const MD::Automatic_parameters a = MD::automatic_parameters(noisy);
  Mesh automatic = noisy, plain = noisy, guided = noisy;
  CHECK(MD::denoise_mesh(automatic));
  CHECK(MD::denoise_mesh(plain, params::guidance(MD::Guidance::none)));
  CHECK(MD::denoise_mesh(guided, params::guidance(MD::Guidance::patch)));
  const double e_auto = errors(automatic, truth).ev, e_guided = errors(guided, truth).ev;
  std::cout << std::setprecision(4) << "  bunny, 0.3 along the normals: noise level "
            << a.noise_level << ", folded share " << a.folded_share << ", planar share "
            << a.planar_share << "; E_v/mel defaults " << e_auto << ", guided " << e_guided
            << std::endl;
  CHECK(a.noise_level >= MD::internal::guided_from_noise_level &&
        a.noise_level < MD::internal::guided_any_from);
  CHECK(a.folded_share >= 0 && a.folded_share < MD::internal::guided_plain_folded_below);
  CHECK(a.planar_share >= 0 && a.planar_share < MD::internal::guided_plain_planar_below);
  CHECK(a.guidance == MD::Guidance::none && !a.piecewise_planar);
  CHECK(same_points(automatic, plain));
  CHECK(all_finite(automatic));
  CHECK(e_auto < 0.9 * e_guided);
  const MD::Automatic_parameters scaled = MD::automatic_parameters(scaled_about_origin(noisy, 1000.0));
  CHECK(scaled.guidance == MD::Guidance::none && scaled.folded_share == a.folded_share &&
        std::abs(scaled.planar_share - a.planar_share) < 1e-9);
  // K given: the guided method, nothing measured for the choice
  const MD::Automatic_parameters given = MD::automatic_parameters(noisy, params::number_of_iterations(10));
  CHECK(given.guidance == MD::Guidance::patch && given.folded_share == -1 && given.planar_share == -1);
  // random directions at about the same level: many folded faces, guided, no trial
  Mesh random = truth;
  MD::add_noise(random, MD::Noise::gaussian, 0.8, 3);
  const MD::Automatic_parameters r = MD::automatic_parameters(random);
  std::cout << "  bunny, Gaussian 0.8: noise level " << r.noise_level << ", folded share "
            << r.folded_share << std::endl;
  CHECK(r.noise_level >= MD::internal::guided_from_noise_level &&
        r.noise_level < MD::internal::guided_any_from);
  CHECK(r.folded_share >= MD::internal::guided_plain_folded_below);
  CHECK(r.guidance == MD::Guidance::patch && r.planar_share == -1);
  // a piecewise planar model along its normals: the trial runs, and finds it planar enough
  Mesh twelve = load(shared + "/clean/twelve.obj");
  MD::add_noise(twelve, MD::Noise::gaussian_normal, 0.4, 3);
  const MD::Automatic_parameters t = MD::automatic_parameters(twelve);
  std::cout << "  twelve, 0.4 along the normals: noise level " << t.noise_level
            << ", folded share " << t.folded_share << ", planar share " << t.planar_share
            << std::endl;
  CHECK(t.folded_share >= 0 && t.folded_share < MD::internal::guided_plain_folded_below);
  CHECK(t.planar_share >= MD::internal::guided_plain_planar_below);
  CHECK(t.guidance == MD::Guidance::patch && !t.piecewise_planar);
  return 0;
}

// A CAD model whose trial finds it mostly planar (a planar share of 0.5 or more, below the
// piecewise planar test) and whose noise has few isolated outliers runs the plain filter at a
// narrower range with more iterations: the same bits as those values given by hand, at any scale
// and thread count; impulsive noise on the same model keeps the plain defaults.
TEST_CASE(mostly_planar_inputs_get_a_narrower_range)
{
  const Mesh noisy = load(shipped + "/fandisk_noisy.off");
  const MD::Automatic_parameters a = MD::automatic_parameters(noisy);
  const MD::internal::Noise_estimate n = noise_of(a);
  const unsigned plain_k = MD::internal::automatic_normal_iterations(n, 1.0, a.filter_decay);
  std::cout << "  shipped fandisk_noisy: planar share " << a.planar_share << ", isolated outliers "
            << a.isolated_outliers << ", sigma_s " << a.sigma_s << ", K " << a.number_of_iterations
            << " (plain rule " << plain_k << ")" << std::endl;
  CHECK(a.mostly_planar && !a.piecewise_planar && a.guidance == MD::Guidance::none);
  CHECK(a.planar_share >= MD::internal::mostly_planar_share &&
        a.isolated_outliers < MD::internal::mostly_planar_isolated);
  CHECK(a.sigma_s == MD::internal::mostly_planar_sigma_s);
  CHECK(a.number_of_iterations ==
        MD::internal::nearest_on_ladder(plain_k * MD::internal::mostly_planar_factor(a.noise_level)));
  CHECK(a.number_of_iterations > plain_k);
  const Mesh scaled = scaled_about_origin(noisy, 1000.0);
  const MD::Automatic_parameters b = MD::automatic_parameters(scaled);
  const MD::Automatic_parameters c = MD::automatic_parameters<CGAL::Parallel_if_available_tag>(noisy);
  CHECK(b.mostly_planar && b.number_of_iterations == a.number_of_iterations && b.sigma_s == a.sigma_s);
  CHECK(c.mostly_planar && c.number_of_iterations == a.number_of_iterations);
  Mesh automatic = noisy, by_hand = noisy, parallel = noisy;
  CHECK(MD::denoise_mesh(automatic));
  CHECK(MD::denoise_mesh(by_hand, params::guidance(MD::Guidance::none).sigma_s(a.sigma_s)
                                    .number_of_iterations(a.number_of_iterations)));
  CHECK(MD::denoise_mesh<CGAL::Parallel_if_available_tag>(parallel));
  CHECK(same_points(automatic, by_hand) && same_points(automatic, parallel));
  CHECK(all_finite(automatic));
  // a sigma_s given, or K given: not mostly planar
  CHECK(!MD::automatic_parameters(noisy, params::sigma_s(0.4)).mostly_planar);
  CHECK(!MD::automatic_parameters(noisy, params::number_of_iterations(7)).mostly_planar);
  // impulses: isolated outliers, the plain defaults
  Mesh impulses = load(shipped + "/fandisk.off");
  MD::add_noise(impulses, MD::Noise::impulsive, 0.5, 11, 0.1);
  const MD::Automatic_parameters i = MD::automatic_parameters(impulses);
  std::cout << "  fandisk with impulses: isolated outliers " << i.isolated_outliers << std::endl;
  CHECK(i.isolated_outliers >= MD::internal::mostly_planar_isolated && !i.mostly_planar &&
        i.sigma_s == 0.4);
  return 0;
}

// On block_sn-n1, a scan of a machined block, the mostly planar defaults come closer to the
// ground truth than the plain filter's defaults.
TEST_CASE(mostly_planar_defaults_on_a_scanned_block)
{
  if(!have_shared_data())
    return test::skipped;
  const Mesh truth = load(shared + "/clean/block.obj");
  const Mesh noisy = load(shared + "/noisy/block_sn-n1.obj");
  const MD::Automatic_parameters a = MD::automatic_parameters(noisy);
  const MD::internal::Noise_estimate n = noise_of(a);
  const unsigned plain_k = MD::internal::automatic_normal_iterations(n, 1.0, a.filter_decay);
  Mesh automatic = noisy, plain = noisy;
  CHECK(MD::denoise_mesh(automatic));
  CHECK(MD::denoise_mesh(plain, params::guidance(MD::Guidance::none).sigma_s(0.4)
                                  .number_of_iterations(plain_k)));
  const double e_auto = errors(automatic, truth).ev, e_plain = errors(plain, truth).ev;
  std::cout << std::setprecision(4) << "  block_sn-n1: K " << a.number_of_iterations << " at sigma_s "
            << a.sigma_s << ", E_v/mel " << e_auto << " (plain defaults, K " << plain_k << ": "
            << e_plain << ")" << std::endl;
  CHECK(a.mostly_planar);
  CHECK(e_auto < 0.97 * e_plain);
  return 0;
}

TEST_CASE(adaptive_sigma_c_follows_the_spacing)
{
  const Mesh cap = uneven_cap();
  CHECK(CGAL::is_valid_polygon_mesh(cap) && num_faces(cap) == 2 * 64 * 31);
  Mesh noisy = cap;
  MD::add_gaussian_noise(noisy, 0.2, 3);
  for(MD::Scheme scheme : {MD::Scheme::local, MD::Scheme::global})
  {
    const auto np = params::scheme(scheme).guidance(MD::Guidance::none);
    Mesh adaptive = noisy, uniform = noisy, given = noisy, automatic = noisy;
    CHECK(MD::denoise_mesh(adaptive, np.adaptive_sigma_c(true)));
    CHECK(MD::denoise_mesh(uniform, np.adaptive_sigma_c(false)));
    CHECK(MD::denoise_mesh(automatic, np)); // chosen from the spacing: on, for this cap
    CHECK(MD::automatic_parameters(noisy, np).adaptive_sigma_c && same_points(automatic, adaptive));
    CHECK(!MD::automatic_parameters(noisy, np.adaptive_sigma_c(false)).adaptive_sigma_c);
    CHECK(!MD::automatic_parameters(load(shipped + "/fandisk_noisy.off"), np).adaptive_sigma_c);
    const MD::Automatic_parameters a = MD::automatic_parameters(noisy, np.adaptive_sigma_c(true));
    CHECK(a.adaptive_sigma_c && a.sigma_c == MD::automatic_sigmas(noisy).sigma_c);
    CHECK(MD::denoise_mesh(given, np.adaptive_sigma_c(true).sigma_c(a.sigma_c)));
    CHECK(same_points(given, adaptive) && !same_points(uniform, adaptive));
    CHECK(all_finite(adaptive));
    const double ea = errors(adaptive, cap).ev, eu = errors(uniform, cap).ev;
    // the spacing changes gradually here, and the adaptive width gains nothing (results page)
    std::cout << std::setprecision(4) << "  cap, " << (scheme == MD::Scheme::local ? "local " : "global")
              << ": E_v/mel " << errors(noisy, cap).ev << " -> " << eu << " with one width, " << ea
              << " adaptive" << std::endl;
    CHECK(ea < 0.6 * errors(noisy, cap).ev);
  }
  // a radius neighbourhood keeps one width: the switch changes nothing there
  const auto radius = params::face_neighborhood(MD::Face_neighborhood::radius).guidance(MD::Guidance::none);
  Mesh r1 = noisy, r2 = noisy;
  CHECK(MD::denoise_mesh(r1, radius));
  CHECK(MD::denoise_mesh(r2, radius.adaptive_sigma_c(true)));
  CHECK(!MD::automatic_parameters(noisy, radius.adaptive_sigma_c(true)).adaptive_sigma_c);
  CHECK(same_points(r1, r2));
  return 0;
}

TEST_CASE(adaptive_sigma_c_on_a_refined_cylinder)
{
  if(!std::filesystem::exists(shared + "/clean/cylinder-refined.off"))
  {
    std::cout << "  skipped: " << shared << "/clean/cylinder-refined.off is not there" << std::endl;
    return test::skipped;
  }
  const Mesh truth = load(shared + "/clean/cylinder-refined.off");
  Mesh refined = truth;
  MD::add_gaussian_noise(refined, 0.1, 13);
  for(MD::Scheme scheme : {MD::Scheme::local, MD::Scheme::global})
  {
    const auto np = params::scheme(scheme).guidance(MD::Guidance::none);
    Mesh adaptive = refined, uniform = refined, automatic = refined;
    CHECK(MD::denoise_mesh(adaptive, np.adaptive_sigma_c(true)));
    CHECK(MD::denoise_mesh(uniform, np.adaptive_sigma_c(false)));
    CHECK(MD::denoise_mesh(automatic, np)); // the defaults choose the adaptive width here
    CHECK(same_points(automatic, adaptive));
    const double ea = errors(adaptive, truth).ev, eu = errors(uniform, truth).ev;
    std::cout << std::setprecision(4) << "  refined cylinder, "
              << (scheme == MD::Scheme::local ? "local " : "global") << ": E_v/mel "
              << errors(refined, truth).ev << " -> " << eu << " with one width, " << ea
              << " adaptive" << std::endl;
    CHECK(ea < 0.8 * eu);
  }
  return 0;
}

// The repair's tangential steps are taken where they unfold a face only: their bound is 0 but at
// a vertex with a face folded against its target, whatever the noise level, which bounds the fold
// sweep (1.5 mean edge lengths per unit). On the flat annulus of uneven_cap, whose faces grow
// 20-fold outwards, jittered, with targets along its normal (so that only the tangential term
// moves anything), no vertex moves, where without the bound they move by a fifth of a mean edge
// length or more; a vertex pushed through its ring is unfolded all the same. A clean jittered
// plane keeps every vertex where it is.
TEST_CASE(the_repair_bounds_the_tangential_steps)
{
  namespace MDI = MD::internal;
  // jittered in the plane by up to a fifth of the spacing of its ring (the rings but the first
  // and last, whose vertices are on the border)
  Mesh grid = uneven_cap(true);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  for(auto v : vertices(grid))
    if(!is_border(v, grid))
    {
      const Point& p = grid.point(v);
      const double spacing = 2.0 * CGAL_PI / 64.0 * std::sqrt(p.x() * p.x() + p.y() * p.y());
      grid.point(v) = Point(p.x() + spacing * jitter(random), p.y() + spacing * jitter(random), 0);
    }
  auto flat = [](const Mesh& m) {
    return MDI::read_problem(m, MDI::Settings(), params::default_values(), false).mesh;
  };
  const MDI::Flat_mesh fm = flat(grid);
  // the faces across edges read from the halfedges (Flat_mesh::across, for the fold sweep) are
  // those the vertex fans give, on this open annulus and on the shipped fandisk
  {
    std::size_t compared = 0, differ = 0, borders = 0;
    for(const MDI::Flat_mesh& g : {fm, flat(load(shipped + "/fandisk_noisy.off"))})
    {
      CHECK(g.across.size() == g.number_of_faces());
      for(std::size_t f = 0; f < g.number_of_faces() && f < g.across.size(); ++f)
      {
        const std::array<MDI::Index, 3> found = MDI::faces_across_edges(g, f);
        ++compared;
        differ += g.across[f] == found ? 0 : 1;
        for(MDI::Index h : g.across[f])
          borders += h == MDI::no_face ? 1 : 0;
      }
    }
    std::cout << "  faces across edges: " << compared << " faces compared, " << differ
              << " differ, " << borders << " border edges" << std::endl;
    CHECK(compared > 10000 && differ == 0 && borders > 0);
  }
  const double mel = MDI::mean_edge_length(fm, fm.points); // as the repair measures it
  CHECK(MDI::repair_bounds(fm, fm.points, 1.0).tangential == 0);
  CHECK(std::abs(MDI::repair_bounds(fm, fm.points, 1.0).sweep - 1.5 * mel) < 1e-9 * mel);
  CHECK(std::abs(MDI::repair_bounds(fm, fm.points, 0.01).sweep - 0.015 * mel) < 1e-9 * mel);
  const MDI::Flat_mesh fandisk = flat(load(shipped + "/fandisk_noisy.off"));
  CHECK(MDI::repair_bounds(fandisk, fandisk.points, -1).tangential == 0);
  CHECK(MDI::repair_bounds(fandisk, fandisk.points, -1).sweep == HUGE_VAL);
  auto farthest = [&](const std::vector<MDI::Vec3>& x) {
    double d = 0;
    for(std::size_t v = 0; v < x.size(); ++v)
      d = std::max(d, std::sqrt(squared_length(x[v] - fm.points[v])));
    return d;
  };
  // the update with the repair, its bounds from a noise level of 1 and 0.01, and the tangential
  // bound lifted; the targets are the annulus' own normal
  const double side =
    CGAL::Polygon_mesh_processing::compute_face_normal(*faces(grid).first, grid).z() > 0 ? 1.0 : -1.0;
  const std::vector<MDI::Vec3> up(fm.number_of_faces(), MDI::Vec3{0, 0, side});
  MDI::Vertex_update u;
  u.iterations = 10;
  u.repair_fold_overs = true;
  u.noise_level = 1.0;
  std::vector<MDI::Vec3> bounded = fm.points, low = fm.points, free = fm.points;
  CHECK(MDI::update_vertices(fm, up, u, bounded, MDI::Progress{}));
  u.noise_level = 0.01;
  CHECK(MDI::update_vertices(fm, up, u, low, MDI::Progress{}));
  u.tangential_bound = u.sweep_bound = HUGE_VAL;
  CHECK(MDI::update_vertices(fm, up, u, free, MDI::Progress{}));
  std::cout << std::setprecision(4) << "  annulus: farthest tangential move " << farthest(bounded)
            << " and " << farthest(low) << " at noise levels 1 and 0.01, " << farthest(free)
            << " without the bound (" << farthest(free) / mel << " mean edge lengths)" << std::endl;
  CHECK(farthest(bounded) == 0);
  CHECK(farthest(low) == 0);
  CHECK(farthest(free) > 0.2 * mel);
  for(const MDI::Vec3& p : free)
    CHECK(p.z == 0);
  // the public call measures the noise level (0 here: the annulus is flat), as the internal one
  // does when it is not given, and nothing moves
  u.noise_level = -1;
  u.tangential_bound = u.sweep_bound = -1;
  std::vector<MDI::Vec3> measured = fm.points;
  CHECK(MDI::update_vertices(fm, up, u, measured, MDI::Progress{}));
  CHECK(farthest(measured) == 0);
  Mesh repaired = grid;
  auto normal = [&](Mesh& m) {
    return m.add_property_map<Mesh::Face_index, Vector>("f:up", Vector(0, 0, side)).first;
  };
  CHECK(MD::update_vertex_positions(repaired, normal(repaired)));
  for(auto v : vertices(repaired))
    CHECK(repaired.point(v) == Point(measured[fm.vertex(v.idx())].x, measured[fm.vertex(v.idx())].y, 0));

  // a vertex pushed through its ring folds its faces, and is unfolded, the bound notwithstanding
  Mesh pushed = grid;
  const Mesh::Vertex_index p(20 * 64), q(21 * 64); // rings 20 and 21, on the x axis
  pushed.point(p) = Point(1.05 * pushed.point(q).x(), pushed.point(p).y(), 0);
  const std::size_t folded = MD::count_folded_faces(pushed);
  CHECK(folded > 0);
  CHECK(MD::update_vertex_positions(pushed, normal(pushed)));
  std::cout << "  annulus, a vertex pushed through its ring: " << folded
            << " folded faces, " << MD::count_folded_faces(pushed) << " after the update" << std::endl;
  CHECK(MD::count_folded_faces(pushed) == 0);

  // With the bound 0 (the default), only the vertices of faces folded against their targets
  // gather what they need of their faces' records, made from the positions; the others take the
  // normal term alone. On the shipped fandisk (105 folded faces) with the plain
  // filter's normals, that gives what the general path gives with a bound too small to move a
  // vertex (1e-300), to rounding at that bound, and moves the vertices of folded faces.
  {
    const Mesh noisy = load(shipped + "/fandisk_noisy.off");
    Mesh copy = noisy;
    auto targets = copy.add_property_map<Mesh::Face_index, Vector>("f:n").first;
    CHECK(MD::filter_face_normals_local(copy, targets));
    const MDI::Flat_mesh fn = flat(copy);
    std::vector<MDI::Vec3> n(fn.number_of_faces());
    for(auto f : faces(copy))
      n[fn.face(f.idx())] = MDI::Vec3{targets[f].x(), targets[f].y(), targets[f].z()};
    MDI::Vertex_update w;
    w.iterations = 10;
    w.repair_fold_overs = true;
    w.noise_level = 0.2;
    std::vector<MDI::Vec3> own = fn.points, general = fn.points, none = fn.points;
    w.tangential_bound = 0;
    CHECK(MDI::update_vertices(fn, n, w, own, MDI::Progress{}));
    w.tangential_bound = 1e-300;
    CHECK(MDI::update_vertices(fn, n, w, general, MDI::Progress{}));
    w.repair_fold_overs = false;
    CHECK(MDI::update_vertices(fn, n, w, none, MDI::Progress{}));
    double apart = 0, moved = 0;
    for(std::size_t v = 0; v < own.size(); ++v)
    {
      apart = std::max(apart, std::sqrt(squared_length(own[v] - general[v])));
      moved = std::max(moved, std::sqrt(squared_length(own[v] - none[v])));
    }
    const double fmel = MDI::mean_edge_length(fn, fn.points);
    std::cout << "  fandisk_noisy, bound 0 against 1e-300: " << apart / fmel
              << " mean edge lengths apart; against no repair: " << moved / fmel << std::endl;
    CHECK(apart <= 1e-12 * fmel);
    CHECK(moved > 0.1 * fmel);
  }

  // a clean plane, jittered (faces of even size): the defaults with the repair keep it as it is,
  // where the umbrella step alone would even it out
  Mesh plane;
  {
    const int n = 40;
    std::vector<Mesh::Vertex_index> w;
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < n; ++j)
      {
        const bool inner = i > 0 && j > 0 && i + 1 < n && j + 1 < n;
        w.push_back(plane.add_vertex(
          Point(i + (inner ? jitter(random) : 0.0), j + (inner ? jitter(random) : 0.0), 0)));
      }
    for(int i = 0; i + 1 < n; ++i)
      for(int j = 0; j + 1 < n; ++j)
      {
        plane.add_face(w[i * n + j], w[(i + 1) * n + j], w[(i + 1) * n + j + 1]);
        plane.add_face(w[i * n + j], w[(i + 1) * n + j + 1], w[i * n + j + 1]);
      }
  }
  Mesh kept = plane;
  CHECK(MD::denoise_mesh(kept));
  double moved = 0;
  for(auto v : vertices(plane))
    moved = std::max(moved, std::sqrt(CGAL::squared_distance(plane.point(v), kept.point(v))));
  const MDI::Flat_mesh fp = flat(plane);
  MDI::Vertex_update even;
  even.iterations = 10;
  even.repair_fold_overs = true;
  even.tangential_bound = even.sweep_bound = HUGE_VAL;
  std::vector<MDI::Vec3> evened = fp.points;
  CHECK(MDI::update_vertices(fp, std::vector<MDI::Vec3>(fp.number_of_faces(), MDI::Vec3{0, 0, 1}),
                             even, evened, MDI::Progress{}));
  double evening = 0;
  for(std::size_t v = 0; v < evened.size(); ++v)
    evening = std::max(evening, std::sqrt(squared_length(evened[v] - fp.points[v])));
  std::cout << "  clean jittered plane: farthest move " << moved << " with the defaults, " << evening
            << " with the umbrella step unbounded" << std::endl;
  CHECK(moved <= 1e-12);
  CHECK(evening > 0.05);
  return 0;
}

// A piecewise planar input: the automatic guidance's trial (the plain filter's first five
// iterations) finds most of the area on a few planes, and the defaults run the guided method
// with the planar settings (60 rounds of 20 vertex iterations, sigma_s 0.12). On the shipped
// noisy L-block that beats the plain filter's defaults by far (0.61 times their E_v); the test
// is the same at any scale and thread
// count, is not made where K is given, and does not fire on the shipped fandisk, whose curved
// faces hold a third of its area. Where the automatic K of the plain filter is longer than the
// trial, its run goes on from the trial: automatic_parameters_are_what_denoise_mesh_uses checks
// that against a run by hand, bit for bit.
TEST_CASE(piecewise_planar_inputs_get_the_planar_defaults)
{
  const Mesh block = load(shipped + "/lblock.off");
  const Mesh noisy = load(shipped + "/lblock_noisy.off");
  const MD::Automatic_parameters a = MD::automatic_parameters(noisy);
  std::cout << "  L-block at 0.2 mel: planar share " << a.planar_share << ", noise level "
            << a.noise_level << std::endl;
  CHECK(a.piecewise_planar && a.planar_share >= MD::internal::planar_share_threshold);
  CHECK(a.guidance == MD::Guidance::patch && a.number_of_iterations == 60 &&
        a.number_of_vertex_iterations == 20 && a.sigma_s == 0.12 && a.interleave_vertex_updates);
  CHECK(a.filter_decay > 0);
  CHECK(MD::automatic_parameters(noisy, params::strength(0.5)).number_of_iterations == 30);
  // scale and threads
  const Mesh scaled = scaled_about_origin(noisy, 1000.0);
  const MD::Automatic_parameters b = MD::automatic_parameters(scaled);
  const MD::Automatic_parameters c = MD::automatic_parameters<CGAL::Parallel_if_available_tag>(noisy);
  CHECK(b.piecewise_planar && std::abs(b.planar_share - a.planar_share) < 1e-9);
  CHECK(c.piecewise_planar && c.planar_share == a.planar_share);
  // the defaults against the plain filter's and against the same values given by hand
  Mesh automatic = noisy, plain = noisy, by_hand = noisy;
  MD::Automatic_parameters chosen;
  CHECK(MD::denoise_mesh(automatic, params::chosen_parameters(&chosen)));
  CHECK(chosen.piecewise_planar && chosen.planar_share == a.planar_share &&
        chosen.number_of_iterations == 60);
  CHECK(MD::denoise_mesh(plain, params::guidance(MD::Guidance::none)));
  CHECK(MD::denoise_mesh(by_hand, params::guidance(MD::Guidance::patch).sigma_s(0.12)
                                    .number_of_iterations(60).number_of_vertex_iterations(20)));
  CHECK(same_points(automatic, by_hand));
  CHECK(all_finite(automatic));
  const double e_auto = errors(automatic, block).ev, e_plain = errors(plain, block).ev;
  std::cout << std::setprecision(4) << "  E_v/mel: input " << errors(noisy, block).ev
            << ", plain defaults " << e_plain << ", planar defaults " << e_auto << "; folded "
            << MD::count_folded_faces(noisy) << " -> " << MD::count_folded_faces(automatic)
            << std::endl;
  CHECK(e_auto < 0.7 * e_plain);
  CHECK(MD::count_folded_faces(automatic) <= MD::count_folded_faces(plain));
  // K given: no trial, the plain filter below 0.28
  const MD::Automatic_parameters given = MD::automatic_parameters(noisy, params::number_of_iterations(5));
  CHECK(given.planar_share == -1 && !given.piecewise_planar && given.guidance == MD::Guidance::none);
  // curved faces: not planar
  const MD::Automatic_parameters fandisk = MD::automatic_parameters(load(shipped + "/fandisk_noisy.off"));
  std::cout << "  shipped fandisk_noisy: planar share " << fandisk.planar_share << std::endl;
  CHECK(fandisk.planar_share >= 0 && fandisk.planar_share < 0.75 && !fandisk.piecewise_planar &&
        fandisk.guidance == MD::Guidance::none);
  CHECK(a.curved_share >= 0 && a.curved_share < MD::internal::curved_share_below);
  return 0;
}

// A part mostly of planes, with a cylindrical boss and a hole: its planar share alone would take
// it as piecewise planar, and the guided method at the planar defaults would cut the boss and
// the hole into facets. The curved share keeps it on the plain filter, closer to the ground
// truth, at any scale and thread count.
// Sharp edges few for the resolution: on the shipped cylinder (open, its sides faceted, no edge
// sharper than 30 degrees), the automatic K is the rule's times sparse_creases_factor, and that
// comes closer to the ground truth than the rule's K alone; on the shipped bored block, whose
// sharp edges are few but some, 20 vertex iterations come closer than 10; the shipped fandisk, a
// tenth of whose area lies along its sharp edges, and the plate keep the rule's K.
TEST_CASE(sparse_creases_get_more_iterations)
{
  const Mesh cylinder = load(shipped + "/cylinder.off");
  for(const double level : {0.2, 0.3})
  {
    Mesh noisy = cylinder;
    MD::add_noise(noisy, MD::Noise::gaussian, level, 19);
    const MD::Automatic_parameters a = MD::automatic_parameters(noisy);
    const unsigned plain_k =
      MD::internal::automatic_normal_iterations(noise_of(a), 1.0, a.filter_decay);
    const unsigned rule_k =
      a.mostly_planar ? MD::internal::nearest_on_ladder(
                          plain_k * MD::internal::mostly_planar_factor(a.noise_level))
                      : plain_k;
    Mesh automatic = noisy, rule = noisy, parallel = noisy, by_hand = noisy;
    CHECK(MD::denoise_mesh(automatic));
    CHECK(MD::denoise_mesh(rule, params::guidance(MD::Guidance::none).sigma_s(a.sigma_s)
                                   .number_of_iterations(rule_k)));
    CHECK(MD::denoise_mesh(by_hand, params::guidance(MD::Guidance::none).sigma_s(a.sigma_s)
                                      .number_of_iterations(a.number_of_iterations)));
    CHECK(same_points(automatic, by_hand));
    CHECK(MD::denoise_mesh<CGAL::Parallel_if_available_tag>(parallel));
    const double e_auto = errors(automatic, cylinder).ev, e_rule = errors(rule, cylinder).ev;
    std::cout << std::setprecision(4) << "  cylinder at " << level << " mel: planar share "
              << a.planar_share << ", crease share " << a.crease_share << ", K "
              << a.number_of_iterations << " (rule " << rule_k << "); E_v/mel: input "
              << errors(noisy, cylinder).ev << ", defaults " << e_auto << ", rule's K " << e_rule
              << std::endl;
    CHECK(a.sparse_creases && a.guidance == MD::Guidance::none);
    CHECK(a.planar_share >= MD::internal::sparse_creases_from_share &&
          a.crease_share >= 0 && a.crease_share < MD::internal::crease_share_reference);
    CHECK(a.number_of_iterations ==
          MD::internal::nearest_on_ladder(rule_k * MD::internal::sparse_creases_factor(a.crease_share)));
    CHECK(a.number_of_iterations > rule_k);
    // no sharp edge at all: the vertex iterations stay the default
    CHECK(a.crease_share < MD::internal::sparse_creases_vertex_from &&
          a.number_of_vertex_iterations == MD::internal::default_vertex_iterations);
    CHECK(all_finite(automatic) && same_points(automatic, parallel));
    CHECK(e_auto < e_rule);
    // invariant to scale; guidance none chooses the same; a sigma_s or K given: no factor
    const Mesh scaled = scaled_about_origin(noisy, 1000.0);
    const MD::Automatic_parameters b = MD::automatic_parameters(scaled);
    CHECK(b.sparse_creases && b.number_of_iterations == a.number_of_iterations &&
          std::abs(b.crease_share - a.crease_share) < 1e-9);
    const MD::Automatic_parameters n = MD::automatic_parameters(noisy, params::guidance(MD::Guidance::none));
    CHECK(n.sparse_creases && n.number_of_iterations == a.number_of_iterations);
    CHECK(!MD::automatic_parameters(noisy, params::sigma_s(0.4)).sparse_creases);
    CHECK(MD::automatic_parameters(noisy, params::number_of_iterations(3)).number_of_iterations == 3);
  }
  // a part with some sharp edges, few for its resolution: 20 vertex iterations as well
  const Mesh block = load(shipped + "/bored_block.off");
  for(const double level : {0.1, 0.3})
  {
    Mesh noisy = block;
    MD::add_noise(noisy, MD::Noise::gaussian, level, 23);
    const MD::Automatic_parameters a = MD::automatic_parameters(noisy);
    Mesh automatic = noisy, ten = noisy, by_hand = noisy;
    CHECK(MD::denoise_mesh(automatic));
    CHECK(MD::denoise_mesh(ten, params::number_of_vertex_iterations(10)));
    CHECK(MD::denoise_mesh(by_hand, params::guidance(MD::Guidance::none).sigma_s(a.sigma_s)
                                      .number_of_iterations(a.number_of_iterations)
                                      .number_of_vertex_iterations(a.number_of_vertex_iterations)));
    const double e_auto = errors(automatic, block).ev, e_ten = errors(ten, block).ev;
    std::cout << std::setprecision(4) << "  bored block at " << level << " mel: crease share "
              << a.crease_share << ", K " << a.number_of_iterations << ", T "
              << a.number_of_vertex_iterations << "; E_v/mel: input " << errors(noisy, block).ev
              << ", defaults " << e_auto << ", with T 10 " << e_ten << std::endl;
    CHECK(a.sparse_creases && a.crease_share >= MD::internal::sparse_creases_vertex_from);
    CHECK(a.number_of_vertex_iterations == MD::internal::sparse_creases_vertex_iterations);
    CHECK(MD::automatic_parameters(noisy, params::number_of_vertex_iterations(10))
            .number_of_vertex_iterations == 10);
    CHECK(all_finite(automatic) && same_points(automatic, by_hand));
    CHECK(e_auto < e_ten);
  }
  for(const char* name : {"/fandisk_noisy.off", "/plate.off"})
  {
    Mesh m = load(shipped + name);
    if(std::string(name) == "/plate.off")
      MD::add_noise(m, MD::Noise::gaussian, 0.2, 7);
    const MD::Automatic_parameters a = MD::automatic_parameters(m);
    std::cout << "  " << name + 1 << ": crease share " << a.crease_share << std::endl;
    CHECK(a.crease_share >= MD::internal::crease_share_reference && !a.sparse_creases);
  }
  return 0;
}

TEST_CASE(curved_parts_keep_the_plain_filter)
{
  const Mesh plate = load(shipped + "/plate.off");
  for(const double level : {0.1, 0.2})
  {
    Mesh noisy = plate;
    MD::add_noise(noisy, MD::Noise::gaussian, level, 7);
    const MD::Automatic_parameters a = MD::automatic_parameters(noisy);
    const Mesh scaled = scaled_about_origin(noisy, 1000.0);
    const MD::Automatic_parameters b = MD::automatic_parameters(scaled);
    const MD::Automatic_parameters c = MD::automatic_parameters<CGAL::Parallel_if_available_tag>(noisy);
    Mesh automatic = noisy, planar = noisy;
    CHECK(MD::denoise_mesh(automatic));
    CHECK(MD::denoise_mesh(planar, params::guidance(MD::Guidance::patch).sigma_s(0.12)
                                     .number_of_iterations(60).number_of_vertex_iterations(20)));
    const double e_auto = errors(automatic, plate).ev, e_planar = errors(planar, plate).ev;
    std::cout << std::setprecision(4) << "  plate at " << level << " mel: planar share "
              << a.planar_share << ", curved share " << a.curved_share << "; E_v/mel: input "
              << errors(noisy, plate).ev << ", defaults " << e_auto << ", planar defaults "
              << e_planar << std::endl;
    CHECK(a.planar_share >= MD::internal::planar_share_threshold);
    CHECK(a.curved_share >= MD::internal::curved_share_below);
    CHECK(!a.piecewise_planar && a.guidance == MD::Guidance::none);
    CHECK(std::abs(b.curved_share - a.curved_share) < 1e-9 && !b.piecewise_planar);
    CHECK(c.curved_share == a.curved_share && !c.piecewise_planar);
    CHECK(all_finite(automatic));
    CHECK(e_auto < 0.85 * e_planar);
  }
  return 0;
}
