// Scheme I (local) on a CGAL::Surface_mesh: read, denoise with the parameters chosen for this
// mesh (automatic_parameters tells which), write, and count the folded faces before and after
// (the vertex update unfolds them by default; repair_fold_overs(false) keeps the plain update of
// Sun et al.).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Mesh_denoising/denoise_mesh.h>
#include <CGAL/Mesh_denoising/folded_faces.h>

#include <iostream>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace MD = CGAL::Mesh_denoising;

int main(int argc, char** argv)
{
  const std::string in = argc > 1 ? argv[1] : CGAL_MESH_DENOISING_DATA "/fandisk_noisy.off";
  const std::string out = argc > 2 ? argv[2] : "fandisk_denoised.off";

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(in, mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "cannot read a triangle mesh from " << in << "\n";
    return 1;
  }

  const std::size_t folded = MD::count_folded_faces(mesh);
  // what the defaults choose for this mesh, from its estimated noise level; a parameter given,
  // e.g. MD::parameters::number_of_iterations(10), or strength(2) for more smoothing, overrides
  const MD::Automatic_parameters a = MD::automatic_parameters(mesh);
  std::cout << "noise level " << a.noise_level << " mean edge lengths: "
            << (a.guidance == MD::Guidance::patch ? "guided" : "plain") << " filter, sigma_s " << a.sigma_s
            << ", " << a.number_of_iterations << " normal iterations, "
            << a.number_of_vertex_iterations << " vertex iterations\n";
  MD::denoise_mesh(mesh);

  if(!CGAL::IO::write_polygon_mesh(out, mesh, CGAL::parameters::stream_precision(17)))
    return 1;
  std::cout << "folded faces: " << folded << " in the input, " << MD::count_folded_faces(mesh)
            << " in the output\nwrote " << out << "\n";
  return 0;
}
