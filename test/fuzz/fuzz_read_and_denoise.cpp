// libFuzzer target: bytes -> the command-line tool's read-and-validate path -> both schemes, plain
// and guided, on the mesh, if it is small. Anything but a clean rejection (std::invalid_argument
// from the reader or the library, std::runtime_error from a failed solve) or a finite result is a
// finding.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Mesh_denoising/denoise_mesh.h>

#include "../../examples/cli/read_input.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace cli = mesh_denoising_cli;
namespace params = CGAL::Mesh_denoising::parameters;

namespace {

// The format a file of these bytes most likely has, so that one target reaches all four readers.
cli::Format guess_format(const std::string& s)
{
  if(s.compare(0, 3, "ply") == 0)
    return cli::Format::ply;
  std::istringstream in(s);
  std::string first;
  in >> first;
  if(cli::internal::is_off_keyword(first))
    return cli::Format::off;
  if(first == "solid")
    return cli::Format::stl;
  if(s.size() >= 84)
  {
    std::uint32_t count = 0;
    std::memcpy(&count, s.data() + 80, 4);
    if(cli::internal::is_binary_stl_size(count, std::streamoff(s.size())))
      return cli::Format::stl;
  }
  return cli::Format::obj;
}

void check_finite(const Mesh& m)
{
  for(auto v : vertices(m))
    if(!std::isfinite(m.point(v).x()) || !std::isfinite(m.point(v).y()) ||
       !std::isfinite(m.point(v).z()))
      std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size > (1u << 16))
    return 0;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::istringstream in(bytes, std::ios::binary);
  Mesh mesh;
  try
  {
    cli::read_triangle_mesh(in, guess_format(bytes), "input", mesh);
  }
  catch(const std::invalid_argument&)
  {
    return 0;
  }
  if(num_faces(mesh) > 3000)
    return 0;
  for(const auto guidance : {CGAL::Mesh_denoising::Guidance::none, CGAL::Mesh_denoising::Guidance::patch})
  for(const auto scheme : {CGAL::Mesh_denoising::Scheme::local, CGAL::Mesh_denoising::Scheme::global})
  {
    Mesh m = mesh;
    try
    {
      // the guided rounds, fewer than the defaults' 30: the same code, a quarter of the time
      if(guidance == CGAL::Mesh_denoising::Guidance::patch)
        CGAL::Mesh_denoising::denoise_mesh(m, params::scheme(scheme).guidance(guidance).number_of_iterations(8));
      else
        CGAL::Mesh_denoising::denoise_mesh(m, params::scheme(scheme));
    }
    catch(const std::invalid_argument&)
    {
      continue;
    }
    catch(const std::runtime_error&)
    {
      continue;
    }
    check_finite(m);
  }
  return 0;
}
