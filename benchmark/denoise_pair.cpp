// Denoises a noisy mesh and compares it with its clean version (same vertices and faces):
//   denoise_pair NOISY CLEAN [--scheme local|global] [--sigma-s S (automatic)] [--normal-iterations K]
//                [--vertex-iterations T] [--lambda L] [--strength S] [--neighborhood vertex|edge]
//                [--recompute-weights | --fixed-weights] [--prevent-inversions]
//                [--solver cg|eigen-cg|ldlt] [--repeat N] [--guidance none|patch|automatic|oracle]
//                [--neighborhood vertex|edge|radius] [--radius R] [--interleave 0|1]
//                [--keep-fold-overs] [--write OUT] [--cgal-relaxation N [--cgal-sharp-angle A]]
//                [--max-displacement X] [--creases true|detected [--crease-angle A]
//                [--crease-motion along|fit]] [--region half] [--sigma-c F] [--adaptive-sigma-c]
//   Without --guidance, the plain filter with the options given; with --guidance patch, the
//   guided method's defaults for what is not given; automatic: the guidance that the library's
//   defaults choose for NOISY (then as none or patch); oracle: the clean mesh's normals as the
//   guidance field (guidance_normal_map), with the guided defaults.
//   cg: the default (matrix-free); eigen-cg: the same method through the solver traits, on the
//   assembled matrix with Eigen's ConjugateGradient; ldlt: Eigen's SimplicialLDLT
//   --cgal-relaxation N: then N passes of CGAL's Polygon_mesh_processing::tangential_relaxation
//   (open-boundary vertices constrained; with --cgal-sharp-angle A, the edges whose dihedral
//   angle exceeds A degrees too, from detect_sharp_edges), the alternative to the fold-over
//   repair that doc/results.md compares it with.
//   --sigma-c F: sigma_c of F times the automatic one. --adaptive-sigma-c: adaptive_sigma_c(true).
//   --max-displacement X: maximum_displacement of X mean edge lengths of NOISY.
//   --creases: edge_is_constrained_map with the edges whose faces meet at more than A degrees
//   (45 by default): `true`, on CLEAN, carried over by vertex index; `detected`, by
//   detect_sharp_edges on a copy of NOISY denoised at strength 0.5 (outside the time).
//   --region half: denoise_mesh(faces, tm, np) on the faces whose centroid has x below the
//   median; also prints the mean distance to CLEAN (in mean edge lengths) of the region's moving
//   vertices within three rings of its border, and of the others.
// Prints the noise level estimate; the output's flipped faces by cause (where the ground truth is
// folded itself, against the area-weighted mean of its faces around its vertices; where the face
// took the ground-truth normal of a face around its vertices, within 18 degrees, as across a sharp
// crease; others); then one line: E_v / mean edge length, MSAE, mean angle, flipped faces, folded
// faces (count_folded_faces), and the median wall time of the library call (no I/O) over N runs.
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>

#include <CGAL/Mesh_denoising/add_noise.h>
#include <CGAL/Mesh_denoising/denoise_mesh.h>
#include <CGAL/Mesh_denoising/metrics.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace MD = CGAL::Mesh_denoising;
using Cholesky = CGAL::Eigen_solver_traits<
  Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType>>;
// A type of its own, so that the package does not recognise it and goes through the traits.
struct Assembled_cg : CGAL::Mesh_denoising::Eigen_conjugate_gradient_traits
{
  using Eigen_conjugate_gradient_traits::Eigen_conjugate_gradient_traits;
};

int main(int argc, char** argv)
{
  if(argc < 3)
  {
    std::fprintf(stderr, "usage: denoise_pair NOISY CLEAN [options]\n");
    return 2;
  }
  Mesh noisy, clean;
  if(!CGAL::IO::read_polygon_mesh(argv[1], noisy) || !CGAL::IO::read_polygon_mesh(argv[2], clean))
  {
    std::fprintf(stderr, "cannot read the meshes\n");
    return 1;
  }
  std::string scheme = "local", neighborhood = "vertex", solver = "cg";
  double sigma_s = 0, lambda = MD::internal::default_lambda; // sigma_s 0: automatic
  int K = MD::internal::default_normal_iterations, T = MD::internal::default_vertex_iterations;
  int repeat = 1, interleave = -1; // -1: the default
  std::string guidance = "none", output;
  bool adaptive = false;
  double radius = 0, sigma_c_factor = 0, sharp_angle = 0, max_displacement_mel = 0; // the bound in mean edge lengths of NOISY
  int relaxation = 0;
  bool k_given = false, t_given = false, sigma_given = false, nb_given = false, lambda_given = false;
  double strength = 1, crease_angle = 45;
  std::string creases, crease_motion = "fit", region_kind;
  bool recompute = MD::internal::default_recompute_weights, prevent = false, repair = true;
  for(int i = 3; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if(a == "--scheme") scheme = next();
    else if(a == "--sigma-s") { sigma_s = std::atof(next().c_str()); sigma_given = true; }
    else if(a == "--normal-iterations") { K = std::atoi(next().c_str()); k_given = true; }
    else if(a == "--guidance") guidance = next();
    else if(a == "--radius") radius = std::atof(next().c_str());
    else if(a == "--sigma-c") sigma_c_factor = std::atof(next().c_str());
    else if(a == "--adaptive-sigma-c") adaptive = true;
    else if(a == "--interleave") interleave = std::atoi(next().c_str());
    else if(a == "--vertex-iterations") { T = std::atoi(next().c_str()); t_given = true; }
    else if(a == "--lambda") { lambda = std::atof(next().c_str()); lambda_given = true; }
    else if(a == "--strength") strength = std::atof(next().c_str());
    else if(a == "--neighborhood") { neighborhood = next(); nb_given = true; }
    else if(a == "--recompute-weights") recompute = true;
    else if(a == "--fixed-weights") recompute = false;
    else if(a == "--prevent-inversions") prevent = true;
    else if(a == "--keep-fold-overs") repair = false;
    else if(a == "--write") output = next();
    else if(a == "--cgal-relaxation") relaxation = std::atoi(next().c_str());
    else if(a == "--cgal-sharp-angle") sharp_angle = std::atof(next().c_str());
    else if(a == "--solver") solver = next();
    else if(a == "--max-displacement") max_displacement_mel = std::atof(next().c_str());
    else if(a == "--creases") creases = next();
    else if(a == "--region") region_kind = next();
    else if(a == "--crease-angle") crease_angle = std::atof(next().c_str());
    else if(a == "--crease-motion") crease_motion = next();
    else if(a == "--repeat") repeat = std::max(1, std::atoi(next().c_str()));
    else { std::fprintf(stderr, "unknown option %s\n", a.c_str()); return 2; }
  }
  // the library's own choices for this mesh and the method asked for (automatic: the guidance
  // its defaults choose), for what is not given
  const MD::Automatic_parameters d = MD::automatic_parameters(
    noisy, MD::parameters::guidance(guidance == "automatic" ? MD::Guidance::automatic
                                    : guidance == "none"    ? MD::Guidance::none
                                                            : MD::Guidance::patch)
             .scheme(scheme == "global" ? MD::Scheme::global : MD::Scheme::local)
             .strength(strength));
  if(guidance == "automatic")
    guidance = d.guidance == MD::Guidance::patch ? "patch" : "none";
  const bool guided = guidance != "none";
  if(!(sigma_given && sigma_s > 0))
    sigma_s = d.sigma_s;
  if(!k_given)
    K = int(d.number_of_iterations);
  if(!lambda_given)
    lambda = d.lambda;
  if(!t_given)
    T = int(d.number_of_vertex_iterations);
  if(!nb_given)
    neighborhood = d.face_neighborhood == MD::Face_neighborhood::radius ? "radius"
                   : d.face_neighborhood == MD::Face_neighborhood::edge ? "edge" : "vertex";
  if(interleave < 0)
    interleave = d.interleave_vertex_updates ? 1 : 0;
  std::printf("noise level %.4f, tail %.3f, isolated outliers %.4f\n", d.noise_level, d.noise_tail,
              d.isolated_outliers);
  std::vector<Kernel::Vector_3> oracle;
  for(auto f : faces(clean))
  {
    const auto h = halfedge(f, clean);
    const auto n = CGAL::normal(clean.point(source(h, clean)), clean.point(target(h, clean)),
                                clean.point(target(next(h, clean), clean)));
    oracle.push_back(n / std::sqrt(n.squared_length()));
  }
  // the caller's creases, on NOISY's edges
  auto crease = noisy.add_property_map<Mesh::Edge_index, bool>("e:crease", false).first;
  std::size_t crease_count = 0;
  if(creases == "true")
  {
    for(auto e : edges(clean))
    {
      const auto h = halfedge(e, clean);
      if(CGAL::is_border_edge(h, clean))
        continue;
      const auto a = CGAL::Polygon_mesh_processing::compute_face_normal(face(h, clean), clean);
      const auto b = CGAL::Polygon_mesh_processing::compute_face_normal(face(opposite(h, clean), clean), clean);
      const auto same = CGAL::halfedge(source(h, clean), target(h, clean), noisy);
      if(a * b < std::cos(crease_angle * CGAL_PI / 180.0) && same.second)
        crease[edge(same.first, noisy)] = true;
    }
  }
  else if(creases == "detected")
  {
    Mesh light = noisy;
    MD::denoise_mesh(light, MD::parameters::strength(0.5));
    auto sharp = light.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
    CGAL::Polygon_mesh_processing::detect_sharp_edges(light, crease_angle, sharp);
    for(auto e : edges(noisy))
      crease[e] = sharp[e];
  }
  else if(!creases.empty())
  {
    std::fprintf(stderr, "--creases takes true or detected\n");
    return 2;
  }
  for(auto e : edges(noisy))
    crease_count += crease[e] ? 1 : 0;
  if(!creases.empty())
    std::printf("%zu constrained edges (%s, over %g degrees), crease motion %s\n", crease_count,
                creases.c_str(), crease_angle, crease_motion.c_str());
  // the region: the faces whose centroid has x below the median
  std::vector<Mesh::Face_index> region;
  std::vector<int> ring(num_vertices(noisy), 1000); // rings from the region's border
  if(!region_kind.empty())
  {
    if(region_kind != "half")
    {
      std::fprintf(stderr, "--region takes half\n");
      return 2;
    }
    std::vector<double> xs;
    for(auto f : faces(noisy))
    {
      const auto h = halfedge(f, noisy);
      xs.push_back(CGAL::centroid(noisy.point(source(h, noisy)), noisy.point(target(h, noisy)),
                                  noisy.point(target(next(h, noisy), noisy))).x());
    }
    std::vector<double> sorted = xs;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double median = sorted[sorted.size() / 2];
    for(auto f : faces(noisy))
      if(xs[f.idx()] < median)
        region.push_back(f);
      else
        for(auto v : vertices_around_face(halfedge(f, noisy), noisy))
          ring[v.idx()] = 0;
    for(int r = 1; r <= 3; ++r)
      for(auto v : vertices(noisy))
        if(ring[v.idx()] == r - 1)
          for(auto w : vertices_around_target(halfedge(v, noisy), noisy))
            ring[w.idx()] = std::min(ring[w.idx()], r);
  }
  const auto nb = neighborhood == "edge" ? MD::Face_neighborhood::edge
                  : neighborhood == "radius" ? MD::Face_neighborhood::radius
                                             : MD::Face_neighborhood::vertex;
  const auto base = MD::parameters::sigma_s(sigma_s)
                    .number_of_iterations(K)
                    .number_of_vertex_iterations(T)
                    .lambda(lambda)
                    .recompute_weights(recompute)
                    .prevent_face_inversions(prevent)
                    .repair_fold_overs(repair)
                    .adaptive_sigma_c(adaptive)
                    .face_neighborhood(nb)
                    .interleave_vertex_updates(interleave == 1)
                    .guidance(guidance == "patch" ? MD::Guidance::patch : MD::Guidance::none)
                    .scheme(scheme == "global" ? MD::Scheme::global : MD::Scheme::local);
  auto denoise = [&](Mesh& m, const auto& np) {
    auto call = [&](const auto& q) {
      if(region_kind.empty())
        MD::denoise_mesh(m, q);
      else
        MD::denoise_mesh(region, m, q);
    };
    auto bounded = [&](const auto& q) {
      if(max_displacement_mel > 0)
        call(q.maximum_displacement(max_displacement_mel * MD::mean_edge_length(noisy)));
      else
        call(q);
    };
    auto with_creases = [&](const auto& q) {
      if(!creases.empty())
        bounded(q.edge_is_constrained_map(crease).crease_motion(
          crease_motion == "along" ? MD::Crease_motion::along : MD::Crease_motion::fit));
      else
        bounded(q);
    };
    auto with_sigma_c = [&](const auto& q) {
      if(sigma_c_factor > 0)
        with_creases(q.sigma_c(sigma_c_factor * d.sigma_c));
      else
        with_creases(q);
    };
    auto with_radius = [&](const auto& q) {
      if(radius > 0)
        with_sigma_c(q.neighborhood_radius(radius));
      else
        with_sigma_c(q);
    };
    if(guidance == "oracle")
      with_radius(np.guidance_normal_map(CGAL::make_property_map(oracle)));
    else
      with_radius(np);
  };
  std::vector<double> times;
  Mesh m;
  for(int r = 0; r < repeat; ++r)
  {
    m = noisy;
    const auto t = std::chrono::steady_clock::now();
    if(solver == "ldlt")
      denoise(m, base.sparse_linear_solver(Cholesky()));
    else if(solver == "eigen-cg")
      denoise(m, base.sparse_linear_solver(Assembled_cg()));
    else
      denoise(m, base);
    if(relaxation > 0)
    {
      namespace PMP = CGAL::Polygon_mesh_processing;
      auto fixed = m.add_property_map<Mesh::Vertex_index, bool>("v:fixed", false).first;
      auto sharp = m.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
      for(auto v : vertices(m))
        fixed[v] = bool(CGAL::is_border(v, m));
      if(sharp_angle > 0)
        PMP::detect_sharp_edges(m, sharp_angle, sharp);
      PMP::tangential_relaxation(m, CGAL::parameters::number_of_iterations(unsigned(relaxation))
                                      .vertex_is_constrained_map(fixed)
                                      .edge_is_constrained_map(sharp));
      m.remove_property_map(fixed);
      m.remove_property_map(sharp);
    }
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count());
  }
  std::sort(times.begin(), times.end());
  if(!output.empty() && !CGAL::IO::write_polygon_mesh(output, m, CGAL::parameters::stream_precision(17)))
  {
    std::fprintf(stderr, "cannot write %s\n", output.c_str());
    return 1;
  }
  const double mel = MD::mean_edge_length(clean);
  if(!region_kind.empty())
  {
    using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
    Tree truth(faces(clean).first, faces(clean).second, clean);
    truth.accelerate_distance_queries();
    double band = 0, inner = 0;
    std::size_t in_band = 0, in_inner = 0;
    for(auto v : vertices(m))
    {
      const int r = ring[v.idx()];
      if(r == 0)
        continue;
      const double d = std::sqrt(CGAL::to_double(truth.squared_distance(m.point(v)))) / mel;
      (r <= 3 ? band : inner) += d;
      ++(r <= 3 ? in_band : in_inner);
    }
    std::printf("region of %zu faces: within three rings of its border %.4f, further in %.4f\n",
                region.size(), band / double(std::max<std::size_t>(in_band, 1)),
                inner / double(std::max<std::size_t>(in_inner, 1)));
  }
  // The output's flipped faces by cause: the ground truth is folded there itself (its normal
  // points away from the area-weighted mean ground-truth normal of the faces that share a vertex
  // with it), or the face took the ground-truth normal of such a neighbour (within 18 degrees:
  // across a sharp crease, the other side's), or neither.
  {
    std::vector<Kernel::Vector_3> truth(num_faces(clean)), mine(num_faces(m));
    auto area_normal = [](const Mesh& tm, Mesh::Face_index f) {
      const auto h = tm.halfedge(f);
      const auto& a = tm.point(tm.source(h));
      const auto& b = tm.point(tm.target(h));
      const auto& c = tm.point(tm.target(tm.next(h)));
      return CGAL::cross_product(b - a, c - a); // twice the area, along the normal
    };
    for(auto f : faces(clean))
      truth[f.idx()] = area_normal(clean, f);
    for(auto f : faces(m))
      mine[f.idx()] = area_normal(m, f);
    auto unit = [](const Kernel::Vector_3& v) {
      const double l = std::sqrt(CGAL::to_double(v.squared_length()));
      return l > 0 ? v / l : v;
    };
    std::size_t folded_truth = 0, other_normal = 0, rest = 0;
    for(auto f : faces(m))
    {
      const Kernel::Vector_3 nt = unit(truth[f.idx()]), no = unit(mine[f.idx()]);
      if(!(nt * no < 0))
        continue;
      Kernel::Vector_3 ring = CGAL::NULL_VECTOR;
      double closest = -1;
      std::set<std::size_t> around;
      for(auto h : CGAL::halfedges_around_face(m.halfedge(f), m))
        for(auto g : CGAL::faces_around_target(h, m))
          if(g != Mesh::null_face() && g != f)
            around.insert(g.idx());
      for(std::size_t g : around)
      {
        ring = ring + truth[g];
        closest = std::max(closest, CGAL::to_double(no * unit(truth[g])));
      }
      if(ring * nt < 0)
        ++folded_truth;
      else if(closest >= 0.95)
        ++other_normal;
      else
        ++rest;
    }
    std::printf("flipped faces of the output: %zu where the ground truth is folded, %zu with a "
                "neighbour's ground-truth normal, %zu others\n", folded_truth, other_normal, rest);
  }
  const MD::Normal_error before = MD::normal_error<Kernel>(noisy, clean);
  const MD::Normal_error after = MD::normal_error<Kernel>(m, clean);
  std::printf("%s faces=%zu scheme=%s solver=%s guidance=%s interleave=%d sigma_s=%g K=%d T=%d lambda=%g nb=%s recompute=%d prevent=%d repair=%d: "
              "E_v/mel %.4f -> %.4f, MSAE %.5f -> %.5f, angle %.2f -> %.2f deg, flips %zu -> %zu, folded %zu -> %zu, "
              "time %.3f s\n",
              argv[1], num_faces(m), scheme.c_str(), solver.c_str(), guidance.c_str(), interleave, sigma_s, K, T, lambda,
              neighborhood.c_str(), int(recompute), int(prevent), int(repair), MD::vertex_error<Kernel>(noisy, clean) / mel,
              MD::vertex_error<Kernel>(m, clean) / mel, before.msae, after.msae, before.mean_angle,
              after.mean_angle, before.flipped, after.flipped, MD::count_folded_faces(noisy), MD::count_folded_faces(m), times[times.size() / 2]);
  return 0;
}
