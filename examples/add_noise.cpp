// Adds seeded Gaussian noise to a mesh: add_noise INPUT OUTPUT LEVEL SEED
// LEVEL is a fraction of the mean edge length. The shipped data/fandisk_noisy.off was made with
//   add_noise data/fandisk.off data/fandisk_noisy.off 0.3 2011
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Mesh_denoising/add_noise.h>

#include <iostream>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  if(argc != 5)
  {
    std::cerr << "usage: add_noise INPUT OUTPUT LEVEL SEED\n";
    return 2;
  }
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(argv[1], mesh))
  {
    std::cerr << "cannot read " << argv[1] << "\n";
    return 1;
  }
  CGAL::Mesh_denoising::add_gaussian_noise(mesh, std::stod(argv[3]), std::stoull(argv[4]));
  if(!CGAL::IO::write_polygon_mesh(argv[2], mesh, CGAL::parameters::stream_precision(17)))
    return 1;
  return 0;
}
