// Scheme I on a CGAL::Polyhedron_3 that has no vertex or face ids: the package indexes the
// elements itself. Vertices given in a property map are kept fixed.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Mesh_denoising/denoise_mesh.h>

#include <iostream>
#include <set>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;
using vertex_descriptor = boost::graph_traits<Polyhedron>::vertex_descriptor;
namespace MD = CGAL::Mesh_denoising;

int main(int argc, char** argv)
{
  const std::string in = argc > 1 ? argv[1] : CGAL_MESH_DENOISING_DATA "/fandisk_noisy.off";
  const std::string out = argc > 2 ? argv[2] : "fandisk_polyhedron.off";

  Polyhedron poly;
  if(!CGAL::IO::read_polygon_mesh(in, poly) || !CGAL::is_triangle_mesh(poly))
  {
    std::cerr << "cannot read a triangle mesh from " << in << "\n";
    return 1;
  }

  // keep the first vertex where it is
  std::set<vertex_descriptor> fixed{*vertices(poly).begin()};
  auto is_fixed = CGAL::make_boolean_property_map(fixed);

  MD::denoise_mesh(poly, MD::parameters::vertex_is_constrained_map(is_fixed)
                           .face_neighborhood(MD::Face_neighborhood::vertex));

  if(!CGAL::IO::write_polygon_mesh(out, poly, CGAL::parameters::stream_precision(17)))
    return 1;
  std::cout << "wrote " << out << "\n";
  return 0;
}
