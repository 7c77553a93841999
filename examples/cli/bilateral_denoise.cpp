// bilateral_denoise: denoise a triangle mesh file by bilateral normal filtering.
// Exit codes: 0 success, 1 bad input or failed run, 2 usage error.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Mesh_denoising/denoise_mesh.h>

#include "read_input.h"

#if defined(CGAL_LINKED_WITH_TBB)
#include <tbb/global_control.h>
#endif

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;
namespace MD = CGAL::Mesh_denoising;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
// TBB, if the tool was built with it, runs the kernels on all cores; the result does not change.
using Concurrency = CGAL::Parallel_if_available_tag;

namespace {

struct Options
{
  std::string input, output;
  MD::Scheme scheme = MD::Scheme::local;
  std::optional<double> sigma_s, sigma_c;
  long normal_iterations = MD::internal::default_normal_iterations;
  long vertex_iterations = MD::internal::default_vertex_iterations;
  double lambda = MD::internal::default_lambda;
  MD::Face_neighborhood neighborhood = MD::internal::default_neighborhood;
  bool recompute_weights = MD::internal::default_recompute_weights;
  long threads = 0; // 0: all the machine's
};

void print_help(std::ostream& os)
{
  const Options d;
  os << "Usage: bilateral_denoise INPUT OUTPUT [options]\n"
        "Denoise a triangle mesh by bilateral normal filtering (Zheng et al. 2011).\n"
        "Formats by extension: .off .obj .ply .stl. The input is repaired where that needs no\n"
        "guessing, and each repair is reported: coincident vertices are merged, faces with\n"
        "repeated vertices dropped, non-manifold vertices and edges split, flipped faces turned\n"
        "to their component's majority orientation, polygons triangulated.\n"
        "\nOptions (default in brackets):\n"
        "  --scheme local|global     normal filter: iterative (Scheme I) or one global solve\n"
        "                            (Scheme II) [local]\n"
        "  --sigma-s S               range width on normal differences, > 0\n"
        "                            [automatic: 0.8 x mean normal difference of edge-adjacent\n"
        "                            faces + 0.1, clamped to [0.2, 0.6]]\n"
        "  --sigma-c C               spatial width, in mesh units, > 0\n"
        "                            [automatic: mean centroid distance of edge-adjacent faces]\n"
        "  --normal-iterations K     normal iterations of the local scheme [" << d.normal_iterations << "]\n"
        "  --vertex-iterations T     vertex update iterations [" << d.vertex_iterations << "]\n"
        "  --lambda L                data weight of the global scheme, in (0, 1] [" << d.lambda << "]\n"
        "  --neighborhood vertex|edge  faces sharing a vertex or an edge [vertex]\n"
        "  --recompute-weights       recompute the range weights every iteration [on]\n"
        "  --fixed-weights           measure the range weights once, on the input (the paper)\n"
        "  --threads N               threads to use, >= 1 [all; the result is the same for any N]\n"
        "  -h, --help                show this help\n"
        "\nExit status: 0 success, 1 bad input or failed run, 2 usage error.\n"
        "The output is written to a temporary file and renamed, so a failed run writes nothing.\n";
}

struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

double parse_double(const std::string& flag, const std::string& s)
{
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if(s.empty() || *end != '\0')
    throw Usage_error(flag + " expects a number, got '" + s + "'");
  return v;
}

long parse_long(const std::string& flag, const std::string& s)
{
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if(s.empty() || *end != '\0')
    throw Usage_error(flag + " expects a whole number, got '" + s + "'");
  return v;
}

auto parameters_of(const Options& o, double sigma_s, double sigma_c)
{
  return MD::parameters::sigma_s(sigma_s)
    .sigma_c(sigma_c)
    .face_neighborhood(o.neighborhood)
    .number_of_iterations(o.normal_iterations)
    .number_of_vertex_iterations(o.vertex_iterations)
    .recompute_weights(o.recompute_weights)
    .lambda(o.lambda);
}

// Returns nullopt when --help was asked for.
std::optional<Options> parse(int argc, char** argv)
{
  Options o;
  std::vector<std::string> positional;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc)
        throw Usage_error(a + " needs a value");
      return argv[++i];
    };
    if(a == "-h" || a == "--help")
      return std::nullopt;
    else if(a == "--scheme")
    {
      const std::string v = value();
      if(v == "local") o.scheme = MD::Scheme::local;
      else if(v == "global") o.scheme = MD::Scheme::global;
      else throw Usage_error("--scheme expects local or global, got '" + v + "'");
    }
    else if(a == "--sigma-s") o.sigma_s = parse_double(a, value());
    else if(a == "--sigma-c") o.sigma_c = parse_double(a, value());
    else if(a == "--normal-iterations") o.normal_iterations = parse_long(a, value());
    else if(a == "--vertex-iterations") o.vertex_iterations = parse_long(a, value());
    else if(a == "--lambda") o.lambda = parse_double(a, value());
    else if(a == "--neighborhood")
    {
      const std::string v = value();
      if(v == "vertex") o.neighborhood = MD::Face_neighborhood::vertex;
      else if(v == "edge") o.neighborhood = MD::Face_neighborhood::edge;
      else throw Usage_error("--neighborhood expects vertex or edge, got '" + v + "'");
    }
    else if(a == "--recompute-weights") o.recompute_weights = true;
    else if(a == "--fixed-weights") o.recompute_weights = false;
    else if(a == "--threads")
    {
      o.threads = parse_long(a, value());
      if(o.threads < 1 || o.threads > 4096)
        throw Usage_error("--threads expects a number from 1 to 4096");
    }
    else if(a.size() > 1 && a[0] == '-')
      throw Usage_error("unknown option " + a);
    else
      positional.push_back(a);
  }
  if(positional.size() != 2)
    throw Usage_error("expected INPUT and OUTPUT, got " + std::to_string(positional.size()) +
                      " file name(s)");
  o.input = positional[0];
  o.output = positional[1];
  try
  {
    MD::internal::read_settings(parameters_of(o, o.sigma_s.value_or(1.0), o.sigma_c.value_or(1.0)));
  }
  catch(const std::invalid_argument& e)
  {
    throw Usage_error(e.what());
  }
  return o;
}

bool supported_extension(const fs::path& p)
{
  return mesh_denoising_cli::format_of(p.string()).has_value();
}

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t)
{
  return std::chrono::duration<double>(Clock::now() - t).count();
}

int run(const Options& o)
{
#if defined(CGAL_LINKED_WITH_TBB)
  std::optional<tbb::global_control> limit;
  if(o.threads > 0)
    limit.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(o.threads));
#else
  if(o.threads > 1)
    std::cout << "note       built without TBB: --threads " << o.threads << " runs on one thread\n";
#endif
  const fs::path in(o.input), out(o.output);
  if(!supported_extension(in))
    throw std::invalid_argument("unsupported input format '" + in.extension().string() +
                                "' (use .off, .obj, .ply or .stl)");
  if(!supported_extension(out))
    throw std::invalid_argument("unsupported output format '" + out.extension().string() +
                                "' (use .off, .obj, .ply or .stl)");
  std::error_code ec;
  if(!fs::exists(in, ec))
    throw std::invalid_argument("cannot open " + o.input + ": no such file");
  if(fs::exists(out, ec) && fs::equivalent(in, out, ec))
    throw std::invalid_argument("OUTPUT is the same file as INPUT; choose another path");

  auto t = Clock::now();
  Mesh mesh;
  std::ifstream file(o.input, std::ios::binary);
  if(!file)
    throw std::invalid_argument("cannot open " + o.input);
  const mesh_denoising_cli::Read_report report =
    mesh_denoising_cli::read_triangle_mesh(file, *mesh_denoising_cli::format_of(o.input), o.input, mesh);
  const double t_read = seconds_since(t);
  std::cout << "input      " << o.input << ": " << report.points << " vertices, " << report.polygons
            << " faces (" << std::fixed << std::setprecision(3) << t_read << " s)\n";
  const std::vector<std::string> notes = report.notes();
  for(const std::string& note : notes)
    std::cout << "repaired   " << note << "\n";
  if(!notes.empty())
    std::cout << "mesh       " << num_vertices(mesh) << " vertices, " << num_faces(mesh)
              << " triangles\n";

  t = Clock::now();
  const MD::Automatic_sigmas automatic = MD::automatic_sigmas<Concurrency>(mesh);
  const double sigma_s = o.sigma_s ? *o.sigma_s : automatic.sigma_s;
  const double sigma_c = o.sigma_c ? *o.sigma_c : automatic.sigma_c;
  const double t_sigma = seconds_since(t);
  const bool local = o.scheme == MD::Scheme::local;
  std::cout << std::defaultfloat << std::setprecision(6)
            << "scheme     " << (local ? "local (Scheme I)" : "global (Scheme II)") << "\n"
            << "parameters sigma_s=" << sigma_s << (o.sigma_s ? "" : " (automatic)")
            << " sigma_c=" << sigma_c
            << (o.sigma_c ? "" : " (automatic)")
            << " neighborhood=" << (o.neighborhood == MD::Face_neighborhood::vertex ? "vertex" : "edge");
  if(local)
    std::cout << " normal_iterations=" << o.normal_iterations
              << " recompute_weights=" << (o.recompute_weights ? "yes" : "no");
  else
    std::cout << " lambda=" << o.lambda;
  std::cout << " vertex_iterations=" << o.vertex_iterations << "\n";

  // no two faces share an edge: the spatial term is irrelevant, any width will do
  const auto common = parameters_of(o, sigma_s, sigma_c > 0 ? sigma_c : 1.0);

  auto normals = mesh.add_property_map<Mesh::Face_index, Kernel::Vector_3>("f:filtered_normal").first;
  t = Clock::now();
  if(local)
    MD::filter_face_normals_local<Concurrency>(mesh, normals, common);
  else
    MD::filter_face_normals_global<Concurrency>(mesh, normals, common);
  const double t_normals = seconds_since(t);

  t = Clock::now();
  MD::update_vertex_positions<Concurrency>(mesh, normals, common);
  const double t_vertices = seconds_since(t);
  mesh.remove_property_map(normals);

  // Write next to the output and rename, so that a failed write leaves no partial file.
  t = Clock::now();
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  const fs::path tmp = dir / ("." + out.stem().string() + ".tmp" + std::to_string(::getpid()) +
                              out.extension().string());
  const bool written = CGAL::IO::write_polygon_mesh(tmp.string(), mesh,
                                                    CGAL::parameters::stream_precision(17));
  if(!written)
  {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write " + o.output);
  }
  fs::rename(tmp, out, ec);
  if(ec)
  {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write " + o.output);
  }
  const double t_write = seconds_since(t);

  std::cout << std::fixed << std::setprecision(3)
            << "time       read " << t_read << " s, automatic sigmas " << t_sigma << " s, normal filter "
            << t_normals << " s, vertex update " << t_vertices << " s, write " << t_write
            << " s\n"
            << "output     " << o.output << "\n";
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  std::optional<Options> o;
  try
  {
    o = parse(argc, argv);
  }
  catch(const Usage_error& e)
  {
    std::cerr << "bilateral_denoise: " << e.what() << "\nTry 'bilateral_denoise --help'.\n";
    return 2;
  }
  if(!o)
  {
    print_help(std::cout);
    return 0;
  }
  try
  {
    return run(*o);
  }
  catch(const std::exception& e)
  {
    std::cerr << "bilateral_denoise: " << e.what() << "\n";
    return 1;
  }
}
