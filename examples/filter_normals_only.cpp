// Filtering face normals without moving the vertices, e.g. for shading or feature detection.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Mesh_denoising/filter_face_normals.h>

#include <iostream>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace MD = CGAL::Mesh_denoising;

int main(int argc, char** argv)
{
  const std::string in = argc > 1 ? argv[1] : CGAL_MESH_DENOISING_DATA "/fandisk_noisy.off";

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(in, mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "cannot read a triangle mesh from " << in << "\n";
    return 1;
  }

  auto normals = mesh.add_property_map<Mesh::Face_index, Kernel::Vector_3>("f:normal").first;
  MD::filter_face_normals_local(mesh, normals, MD::parameters::number_of_iterations(10)
                                                 .recompute_weights(true)
                                                 .sigma_s(0.35));

  const Mesh::Face_index f = *faces(mesh).begin();
  std::cout << "filtered normal of face " << f << ": " << normals[f] << "\n";
  return 0;
}
