// Scheme II (global) with a solver of your choice: here Eigen's sparse Cholesky (LDLT) through
// CGAL's solver traits. Any model of SparseLinearAlgebraWithFactorTraits_d works.
#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Mesh_denoising/denoise_mesh.h>

#include <iostream>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace MD = CGAL::Mesh_denoising;

using Cholesky = CGAL::Eigen_solver_traits<
  Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType>>;

int main(int argc, char** argv)
{
  const std::string in = argc > 1 ? argv[1] : CGAL_MESH_DENOISING_DATA "/fandisk_noisy.off";
  const std::string out = argc > 2 ? argv[2] : "fandisk_global.off";

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(in, mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "cannot read a triangle mesh from " << in << "\n";
    return 1;
  }

  MD::denoise_mesh(mesh, MD::parameters::scheme(MD::Scheme::global)
                           .lambda(0.07)
                           .sparse_linear_solver(Cholesky())
                           .sigma_s(0.35));

  if(!CGAL::IO::write_polygon_mesh(out, mesh, CGAL::parameters::stream_precision(17)))
    return 1;
  std::cout << "wrote " << out << "\n";
  return 0;
}
