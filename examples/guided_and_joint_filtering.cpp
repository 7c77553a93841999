// Guided mesh normal filtering on a CAD part, and joint filtering with normals from elsewhere
// (here the part's clean model, standing in for a CAD model or a learned normal predictor).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>

#include <CGAL/Mesh_denoising/denoise_mesh.h>
#include <CGAL/Mesh_denoising/add_noise.h>
#include <CGAL/Mesh_denoising/metrics.h>

#include <iostream>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace MD = CGAL::Mesh_denoising;

int main()
{
  Mesh noisy, cad;
  if(!CGAL::IO::read_polygon_mesh(CGAL_MESH_DENOISING_DATA "/fandisk_noisy.off", noisy) ||
     !CGAL::IO::read_polygon_mesh(CGAL_MESH_DENOISING_DATA "/fandisk.off", cad))
  {
    std::cerr << "cannot read the shipped meshes\n";
    return 1;
  }

  // the guided method with its own defaults: patch guidance, radius neighbourhood, interleaved
  Mesh guided = noisy;
  MD::denoise_mesh(guided, MD::parameters::guidance(MD::Guidance::patch));

  // joint filtering: the range term on the normals of another model of the same part, with the
  // faces in the same order (a map from this mesh's faces to unit vectors)
  auto cad_normals = noisy.add_property_map<Mesh::Face_index, Kernel::Vector_3>("f:cad").first;
  for(auto f : faces(noisy))
    cad_normals[f] = CGAL::Polygon_mesh_processing::compute_face_normal(f, cad);
  Mesh joint = noisy;
  MD::denoise_mesh(joint, MD::parameters::guidance_normal_map(cad_normals));

  Mesh plain = noisy;
  MD::denoise_mesh(plain);

  const double mel = MD::mean_edge_length(cad);
  std::cout << "E_v / mean edge length against the clean part:\n"
            << "  input   " << MD::vertex_error<Kernel>(noisy, cad) / mel << "\n"
            << "  plain   " << MD::vertex_error<Kernel>(plain, cad) / mel << "\n"
            << "  guided  " << MD::vertex_error<Kernel>(guided, cad) / mel << "\n"
            << "  joint   " << MD::vertex_error<Kernel>(joint, cad) / mel << "\n";
  return CGAL::IO::write_polygon_mesh("fandisk_guided.off", guided,
                                      CGAL::parameters::stream_precision(17)) ? 0 : 1;
}
