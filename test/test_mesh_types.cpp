// Genericity: the same result on Surface_mesh, Polyhedron_3 (with and without ids) and OpenMesh;
// two solvers agree; parameter packs in any order; packs passed on to CGAL functions.
#include "check.h"

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#if defined(MESH_DENOISING_HAS_OPENMESH)
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>
#endif

#include <CGAL/Mesh_denoising/denoise_mesh.h>

#if defined(CGAL_LINKED_WITH_TBB)
#include <tbb/global_control.h>
#endif

#include <cmath>
#include <map>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Surface_mesh = CGAL::Surface_mesh<Point>;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;
using Polyhedron_with_id = CGAL::Polyhedron_3<Kernel, CGAL::Polyhedron_items_with_id_3>;
namespace MD = CGAL::Mesh_denoising;
namespace params = CGAL::Mesh_denoising::parameters;

#if defined(MESH_DENOISING_HAS_OPENMESH)
struct Double_traits : public OpenMesh::DefaultTraits
{
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
using Open_mesh = OpenMesh::TriMesh_ArrayKernelT<Double_traits>;

// CGAL 5.5's own point map for OpenMesh writes through float; this one keeps the doubles.
struct Open_mesh_point_map
{
  using key_type = boost::graph_traits<Open_mesh>::vertex_descriptor;
  using value_type = Point;
  using reference = Point;
  using category = boost::read_write_property_map_tag;
  Open_mesh* mesh;

  friend Point get(const Open_mesh_point_map& m, key_type v)
  {
    const auto& p = m.mesh->point(v);
    return Point(p[0], p[1], p[2]);
  }
  friend void put(const Open_mesh_point_map& m, key_type v, const Point& p)
  {
    m.mesh->set_point(v, OpenMesh::Vec3d(p.x(), p.y(), p.z()));
  }
};
#endif

// The point map a test uses: the mesh's own, except for OpenMesh.
template <typename Mesh>
auto point_map(Mesh& m)
{
  return get(CGAL::vertex_point, m);
}
#if defined(MESH_DENOISING_HAS_OPENMESH)
template <>
auto point_map<Open_mesh>(Open_mesh& m)
{
  return Open_mesh_point_map{&m};
}
#endif

namespace {

Surface_mesh reference_mesh()
{
  Surface_mesh m;
  const std::string path = std::string(MESH_DENOISING_DATA_DIR) + "/fandisk_noisy.off";
  if(!CGAL::IO::read_polygon_mesh(path, m))
  {
    std::cerr << "cannot read " << path << std::endl;
    std::exit(1);
  }
  return m;
}

// Positions in vertex order, then the filtered normals in face order.
struct Result
{
  std::vector<Point> points;
  std::vector<Vector> normals;
};

double max_difference(const Result& a, const Result& b)
{
  if(a.points.size() != b.points.size() || a.normals.size() != b.normals.size())
    return 1e300;
  double d = 0;
  for(std::size_t i = 0; i < a.points.size(); ++i)
    d = std::max(d, std::sqrt(CGAL::squared_distance(a.points[i], b.points[i])));
  for(std::size_t i = 0; i < a.normals.size(); ++i)
    d = std::max(d, std::sqrt((a.normals[i] - b.normals[i]).squared_length()));
  return d;
}

// Copies the reference mesh into `Mesh`, denoises it and collects the result. With `creases`,
// the edges sharper than 30 degrees (PMP::detect_sharp_edges) are given as constrained.
template <typename Mesh, typename NP>
Result run(const NP& np, bool creases = false, bool region = false)
{
  using face_descriptor = typename boost::graph_traits<Mesh>::face_descriptor;
  Mesh m;
  const auto vpm = point_map(m);
  CGAL::copy_face_graph(reference_mesh(), m, CGAL::parameters::default_values(),
                        CGAL::parameters::vertex_point_map(vpm));
  std::map<face_descriptor, Vector> normal_of;
  const auto full = np.face_normal_map(boost::make_assoc_property_map(normal_of)).vertex_point_map(vpm);
  auto sharp = get(CGAL::dynamic_edge_property_t<int>(), m); // bool: not for OpenMesh
  for(auto e : edges(m))
    put(sharp, e, 0);
  if(creases)
    CGAL::Polygon_mesh_processing::detect_sharp_edges(m, 30.0, sharp,
                                                      CGAL::parameters::vertex_point_map(vpm));
  if(region) // the first half of the faces, in the order of the copy
  {
    std::vector<face_descriptor> half(faces(m).begin(), faces(m).end());
    half.resize(half.size() / 2);
    CHECK(MD::denoise_mesh(half, m, full.edge_is_constrained_map(sharp)));
  }
  else
    CHECK(MD::denoise_mesh(m, full.edge_is_constrained_map(sharp)));
  Result r;
  for(auto v : vertices(m))
  {
    const auto& p = get(vpm, v);
    r.points.emplace_back(p.x(), p.y(), p.z());
  }
  for(auto f : faces(m))
    r.normals.push_back(normal_of.at(f));
  return r;
}

template <typename NP>
void check_all_mesh_types_agree(const char* label, const NP& np, bool creases = false,
                                bool region = false)
{
  const Result sm = run<Surface_mesh>(np, creases, region);
  const double poly = max_difference(sm, run<Polyhedron>(np, creases, region));
  const double poly_id = max_difference(sm, run<Polyhedron_with_id>(np, creases, region));
  std::cout << "  " << label << ": Polyhedron_3 " << poly << ", with ids " << poly_id;
  CHECK(poly < 1e-9);
  CHECK(poly_id < 1e-9);
#if defined(MESH_DENOISING_HAS_OPENMESH)
  const double om = max_difference(sm, run<Open_mesh>(np, creases, region));
  std::cout << ", OpenMesh " << om;
  CHECK(om < 1e-9);
#endif
  std::cout << std::endl;
}

} // namespace

TEST_CASE(mesh_types_agree)
{
#if !defined(MESH_DENOISING_HAS_OPENMESH)
  std::cout << "  OpenMesh not found at configure time: comparing CGAL meshes only" << std::endl;
#endif
  check_all_mesh_types_agree("local", params::scheme(MD::Scheme::local));
  check_all_mesh_types_agree("local, edge, recomputed",
                             params::face_neighborhood(MD::Face_neighborhood::edge).recompute_weights(true));
  check_all_mesh_types_agree("global", params::scheme(MD::Scheme::global).lambda(0.01));
  check_all_mesh_types_agree("guided", params::guidance(MD::Guidance::patch).number_of_iterations(6));
  check_all_mesh_types_agree("guided global", params::guidance(MD::Guidance::patch).scheme(MD::Scheme::global));
  check_all_mesh_types_agree("local, bounded", params::scheme(MD::Scheme::local).maximum_displacement(0.004));
  check_all_mesh_types_agree("local, creases", params::scheme(MD::Scheme::local), true);
  check_all_mesh_types_agree("guided, creases fitted",
                             params::guidance(MD::Guidance::patch).crease_motion(MD::Crease_motion::fit), true);
  check_all_mesh_types_agree("global, creases", params::scheme(MD::Scheme::global), true);
  check_all_mesh_types_agree("local, region", params::scheme(MD::Scheme::local), false, true);
  check_all_mesh_types_agree("guided global, region",
                             params::guidance(MD::Guidance::patch).scheme(MD::Scheme::global), false, true);
  return 0;
}

namespace {

// Runs denoise(mesh, tag) with CGAL::Sequential_tag, then with Parallel_if_available_tag on 1 and
// on 2 threads; returns the larger number of vertices in which a parallel run differs.
template <typename Denoise>
std::size_t thread_differences(const Surface_mesh& input, const Denoise& denoise)
{
  Surface_mesh sequential = input;
  denoise(sequential, CGAL::Sequential_tag());
  std::size_t worst = 0;
  for(int threads : {1, 2})
  {
#if defined(CGAL_LINKED_WITH_TBB)
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
#endif
    Surface_mesh parallel = input;
    denoise(parallel, CGAL::Parallel_if_available_tag());
    std::size_t different = 0;
    for(auto v : vertices(input))
      different += parallel.point(v) == sequential.point(v) ? 0 : 1;
    worst = std::max(worst, different);
  }
  return worst;
}

} // namespace

// The parallel kernels give the sequential result to the last bit, with 1 and with 2 threads.
TEST_CASE(parallel_matches_sequential)
{
#if defined(CGAL_LINKED_WITH_TBB)
  std::cout << "TBB is linked: comparing Parallel_tag runs with 1 and 2 threads" << std::endl;
#else
  std::cout << "TBB is not linked: Parallel_if_available_tag runs sequentially" << std::endl;
#endif
  Surface_mesh noisy;
  CHECK(CGAL::IO::read_polygon_mesh(std::string(MESH_DENOISING_DATA_DIR) + "/fandisk_noisy.off", noisy));
  // two copies side by side: more faces than one block of work, so that the work is split
  Surface_mesh input = noisy;
  {
    Surface_mesh shifted = noisy;
    for(auto v : vertices(shifted))
      shifted.point(v) = shifted.point(v) + Vector(3, 0, 0);
    input.join(shifted);
  }
  // denoise_mesh with `np`, on the whole mesh or on a face range
  auto whole = [](const auto& np) {
    return [np](Surface_mesh& m, auto tag) { MD::denoise_mesh<decltype(tag)>(m, np); };
  };
  for(const MD::Guidance guidance : {MD::Guidance::none, MD::Guidance::patch})
  for(const MD::Scheme scheme : {MD::Scheme::local, MD::Scheme::global})
    for(const bool recompute : {true, false})
    {
      const std::size_t different = thread_differences(
        input, whole(params::scheme(scheme).recompute_weights(recompute).number_of_iterations(8)
                       .guidance(guidance)));
      if(different > 0)
        std::cerr << "guidance " << int(guidance) << ", scheme " << int(scheme) << ", recompute "
                  << recompute << ": " << different << " vertices differ" << std::endl;
      CHECK(different == 0);
    }
  // with a displacement bound that bites (the guided method moves vertices up to 1.6 mel here)
  for(const MD::Guidance guidance : {MD::Guidance::none, MD::Guidance::patch})
    CHECK(thread_differences(input, whole(params::guidance(guidance).maximum_displacement(0.004))) == 0);
  // with constrained edges (those sharper than 30 degrees), both crease motions
  {
    auto sharp = input.add_property_map<Surface_mesh::Edge_index, bool>("e:sharp", false).first;
    CGAL::Polygon_mesh_processing::detect_sharp_edges(input, 30.0, sharp);
    for(const MD::Guidance guidance : {MD::Guidance::none, MD::Guidance::patch})
      for(const MD::Crease_motion motion : {MD::Crease_motion::along, MD::Crease_motion::fit})
        CHECK(thread_differences(input, whole(params::guidance(guidance).crease_motion(motion)
                                                .edge_is_constrained_map(sharp))) == 0);
    input.remove_property_map(sharp);
  }
  // a region: the first half of the faces
  {
    std::vector<Surface_mesh::Face_index> half(faces(input).begin(), faces(input).end());
    half.resize(half.size() / 2);
    for(const MD::Guidance guidance : {MD::Guidance::none, MD::Guidance::patch})
    {
      const auto np = params::guidance(guidance);
      CHECK(thread_differences(input, [&](Surface_mesh& m, auto tag) {
              MD::denoise_mesh<decltype(tag)>(half, m, np);
            }) == 0);
    }
  }
  // the other public functions take the tag too
  Surface_mesh a = input, b = input;
  auto na = a.add_property_map<Surface_mesh::Face_index, Vector>("f:n").first;
  auto nb = b.add_property_map<Surface_mesh::Face_index, Vector>("f:n").first;
  MD::filter_face_normals_local<CGAL::Parallel_if_available_tag>(a, na);
  MD::filter_face_normals_local(b, nb);
  MD::update_vertex_positions<CGAL::Parallel_if_available_tag>(a, na);
  MD::update_vertex_positions(b, nb);
  bool same = true;
  for(auto v : vertices(a))
    same = same && a.point(v) == b.point(v);
  CHECK(same);
  CHECK(MD::automatic_sigmas<CGAL::Parallel_if_available_tag>(input).sigma_s ==
        MD::automatic_sigmas(input).sigma_s);
  return 0;
}

TEST_CASE(solvers_agree)
{
  using Cholesky = CGAL::Eigen_solver_traits<
    Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType>>;
  using Eigen_cg = CGAL::Eigen_solver_traits<
    Eigen::ConjugateGradient<CGAL::Eigen_sparse_matrix<double>::EigenType, Eigen::Lower | Eigen::Upper>>;
  for(double lambda : {0.1, 0.001})
  {
    const auto np = params::scheme(MD::Scheme::global).lambda(lambda);
    const Result ldlt = run<Surface_mesh>(np.sparse_linear_solver(Cholesky()));
    const Result cg_default = run<Surface_mesh>(np);
    const Result cg_tight = run<Surface_mesh>(np.sparse_linear_solver(MD::Eigen_conjugate_gradient_traits(1e-12)));
    Eigen_cg eigen_cg;
    eigen_cg.solver().setTolerance(1e-12);
    const Result cg_cgal = run<Surface_mesh>(np.sparse_linear_solver(eigen_cg));
    const double d_default = max_difference(ldlt, cg_default);
    const double d_tight = max_difference(ldlt, cg_tight);
    const double d_cgal = max_difference(ldlt, cg_cgal);
    std::cout << "  lambda " << lambda << ": |LDLT - CG(1e-6)| " << d_default
              << ", |LDLT - CG(1e-12)| " << d_tight << ", |LDLT - CGAL traits CG| " << d_cgal
              << std::endl;
    // positions are in units of the mesh: its bounding box is about 0.1 wide
    CHECK(d_default < 1e-4);
    CHECK(d_tight < 1e-8);
    CHECK(d_cgal < 1e-8);
  }
  // the guided global scheme: a radius neighbourhood made symmetric, assembled or matrix-free
  {
    const auto np = params::guidance(MD::Guidance::patch).scheme(MD::Scheme::global);
    const double d = max_difference(run<Surface_mesh>(np.sparse_linear_solver(Cholesky())),
                                    run<Surface_mesh>(np.sparse_linear_solver(MD::Eigen_conjugate_gradient_traits(1e-12))));
    std::cout << "  guided: |LDLT - CG(1e-12)| " << d << std::endl;
    CHECK(d < 1e-8);
  }
  return 0;
}

TEST_CASE(parameter_order_does_not_matter)
{
  std::set<int> none;
  auto constrained = CGAL::make_boolean_property_map(none);
  const Result a = run<Surface_mesh>(params::sigma_s(0.4)
                                       .number_of_iterations(7)
                                       .face_neighborhood(MD::Face_neighborhood::edge)
                                       .vertex_is_constrained_map(constrained)
                                       .number_of_vertex_iterations(12)
                                       .recompute_weights(true));
  const Result b = run<Surface_mesh>(params::recompute_weights(true)
                                       .number_of_vertex_iterations(12)
                                       .vertex_is_constrained_map(constrained)
                                       .face_neighborhood(MD::Face_neighborhood::edge)
                                       .number_of_iterations(7)
                                       .sigma_s(0.4));
  const Result c = run<Surface_mesh>(params::number_of_iterations(7)
                                       .sigma_s(0.4)
                                       .recompute_weights(true)
                                       .face_neighborhood(MD::Face_neighborhood::edge)
                                       .number_of_vertex_iterations(12));
  const Result defaults = run<Surface_mesh>(params::default_values());
  CHECK(max_difference(a, b) == 0.0);
  CHECK(max_difference(a, c) == 0.0);
  CHECK(max_difference(a, defaults) > 1e-6); // the parameters were read at all

  // a plain CGAL pack works too, and so does ours given to a CGAL function
  const Result d = run<Surface_mesh>(CGAL::parameters::number_of_iterations(7));
  const Result e = run<Surface_mesh>(params::number_of_iterations(7));
  CHECK(max_difference(d, e) == 0.0);

  Surface_mesh m = reference_mesh();
  auto fnormals = m.add_property_map<Surface_mesh::Face_index, Vector>("f:pmp").first;
  CGAL::Polygon_mesh_processing::compute_face_normals(
    m, fnormals, params::sigma_s(0.3).geom_traits(Kernel()).lambda(0.5));
  const auto f0 = *faces(m).begin();
  CHECK(std::abs(fnormals[f0].squared_length() - 1.0) < 1e-12);
  return 0;
}

int main(int argc, char** argv) { return test::main(argc, argv); }
