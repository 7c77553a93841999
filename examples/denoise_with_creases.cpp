// Denoising a CAD part with creases that must stay sharp: the sharp edges are detected on a
// lightly denoised copy (CGAL's detect_sharp_edges), then the original is denoised with them as
// constrained edges. No face neighbourhood reaches across a constrained edge, so no normal is
// averaged over a crease.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>

#include <CGAL/Mesh_denoising/denoise_mesh.h>
#include <CGAL/Mesh_denoising/add_noise.h>
#include <CGAL/Mesh_denoising/metrics.h>

#include <cstdlib>
#include <iostream>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace MD = CGAL::Mesh_denoising;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char** argv)
{
  const char* input = argc > 1 ? argv[1] : CGAL_MESH_DENOISING_DATA "/fandisk_noisy.off";
  const double angle = argc > 2 ? std::atof(argv[2]) : 45.0; // degrees between face normals
  Mesh noisy;
  if(!CGAL::IO::read_polygon_mesh(input, noisy) || num_faces(noisy) == 0)
  {
    std::cerr << "cannot read " << input << "\n";
    return 1;
  }

  // 1. a lightly denoised copy, on which the sharp edges stand out from the noise; it has the
  //    same vertex, edge and face indices as the original
  Mesh light = noisy;
  MD::denoise_mesh(light, MD::parameters::strength(0.5));
  auto sharp = light.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  PMP::detect_sharp_edges(light, angle, sharp);

  // 2. the same edges on the original
  auto creases = noisy.add_property_map<Mesh::Edge_index, bool>("e:crease", false).first;
  std::size_t count = 0;
  for(auto e : edges(noisy))
    count += (creases[e] = sharp[e]) ? 1 : 0;

  // 3. the original denoised with them as constraints. Their vertices carry the noise of the
  //    rest, so they fit the filtered normals like the others (Crease_motion::fit, the default);
  //    for creases whose positions are exact, Crease_motion::along keeps them on their lines.
  Mesh result = noisy;
  MD::denoise_mesh(result, MD::parameters::edge_is_constrained_map(creases));

  Mesh plain = noisy;
  MD::denoise_mesh(plain);
  std::cout << count << " sharp edges over " << angle << " degrees\n";
  if(argc <= 1) // the shipped part has its clean model beside it
  {
    Mesh clean;
    if(CGAL::IO::read_polygon_mesh(CGAL_MESH_DENOISING_DATA "/fandisk.off", clean))
    {
      const double mel = MD::mean_edge_length(clean);
      std::cout << "E_v / mean edge length against the clean part:\n"
                << "  input          " << MD::vertex_error<Kernel>(noisy, clean) / mel << "\n"
                << "  defaults       " << MD::vertex_error<Kernel>(plain, clean) / mel << "\n"
                << "  with creases   " << MD::vertex_error<Kernel>(result, clean) / mel << "\n";
    }
  }
  noisy.remove_property_map(creases);
  return CGAL::IO::write_polygon_mesh("denoised_with_creases.off", result,
                                      CGAL::parameters::stream_precision(17)) ? 0 : 1;
}
