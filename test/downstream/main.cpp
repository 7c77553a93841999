#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <CGAL/Mesh_denoising/add_noise.h>
#include <CGAL/Mesh_denoising/denoise_mesh.h>

#include <iostream>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace MD = CGAL::Mesh_denoising;

int main()
{
  Mesh mesh;
  CGAL::make_icosahedron(mesh, Kernel::Point_3(0, 0, 0), 1.0);
  MD::add_gaussian_noise(mesh, 0.1, 1);
  if(!MD::denoise_mesh(mesh) ||
     !MD::denoise_mesh(mesh, MD::parameters::scheme(MD::Scheme::global)))
    return 1;
  std::cout << "downstream: " << num_faces(mesh) << " faces denoised" << std::endl;
  return 0;
}
