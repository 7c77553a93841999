// bilateral_denoise: denoise a triangle mesh file by bilateral normal filtering.
// Exit codes: 0 success, 1 bad input or failed run, 2 usage error.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>

#include <CGAL/Mesh_denoising/denoise_mesh.h>
#include <CGAL/Mesh_denoising/add_noise.h>
#include <CGAL/Mesh_denoising/folded_faces.h>

#include "read_input.h"
#include "write_output.h"

#if defined(CGAL_LINKED_WITH_TBB)
#include <tbb/global_control.h>
#endif

#include <chrono>
#include <condition_variable>
#include <cmath>
#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <initializer_list>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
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
  MD::Guidance guidance = MD::Guidance::automatic;
  // unset: the default of the method (plain or guided), or automatic
  std::optional<double> sigma_s, sigma_c, radius;
  std::optional<long> normal_iterations;
  std::optional<long> vertex_iterations;
  std::optional<double> lambda;
  double strength = 1;
  std::optional<MD::Face_neighborhood> neighborhood;
  std::optional<bool> interleave;
  bool recompute_weights = MD::internal::default_recompute_weights;
  bool repair_fold_overs = MD::internal::default_repair_fold_overs;
  std::optional<bool> adaptive_sigma_c; // unset: chosen from the mesh's spacing
  // --max-displacement: the bound, in mesh units or (in_mel) in mean edge lengths of the input
  std::optional<double> max_displacement;
  bool max_displacement_in_mel = false;
  // --creases: constrain the edges sharper than this many degrees, detected on a lightly
  // denoised copy
  std::optional<double> crease_angle;
  MD::Crease_motion crease_motion = MD::Crease_motion::fit;
  long threads = 0; // 0: all the machine's
  // what the tool prints on stdout: nothing (errors only), the report, or the report with each
  // repair of the input on a line of its own
  enum class Report { quiet, normal, verbose } report = Report::normal;
  bool mark_folded = false; // --mark-folded: face colours in the output, folded faces red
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
        "  --sigma-s S               range width on normal (or guidance) differences, > 0\n"
        "                            [automatic: 0.4, or 0.6 from a noise level of 0.5 on;\n"
        "                            mostly planar (planar share at least " << MD::internal::mostly_planar_share << ", isolated\n"
        "                            outliers under " << MD::internal::mostly_planar_isolated << ") " << MD::internal::mostly_planar_sigma_s << ";\n"
        "                            guided "
     << MD::internal::guided_sigma_s << ", piecewise planar " << MD::internal::planar_sigma_s << "]\n"
        "  --sigma-c C               spatial width, in mesh units, > 0\n"
        "                            [automatic: mean centroid distance of edge-adjacent faces]\n"
        "  --adaptive-sigma-c, --no-adaptive-sigma-c\n"
        "                            each face's spatial width is sigma_c times its local\n"
        "                            spacing (its mean centroid distance to its neighbours\n"
        "                            against the mesh's; not with a radius neighbourhood), for\n"
        "                            meshes whose faces differ much in size, or one width\n"
        "                            [automatic: adaptive where at least half of the area is in\n"
        "                            faces spaced more than twice the mean centroid distance;\n"
        "                            one width with --sigma-c]\n"
        "  --guidance none|patch|automatic\n"
        "                            range term on the normals (the bilateral filter of\n"
        "                            Zheng et al.) or on a patch guidance (guided filtering,\n"
        "                            Zhang et al. 2015; best on CAD models with strong noise).\n"
        "                            'patch' alone runs the guided method with its defaults,\n"
        "                            given as 'guided' below; 'automatic': patch in the local\n"
        "                            scheme from a noise level v of " << MD::internal::guided_from_noise_level << " on, but where\n"
        "                            v < " << MD::internal::guided_any_from << ", K is automatic, under " << MD::internal::guided_plain_folded_below << " of the faces\n"
        "                            are folded (printed) and the planar share (below) is under\n"
        "                            " << MD::internal::guided_plain_planar_below << " (an organic shape, its noise along the normals);\n"
        "                            below " << MD::internal::guided_from_noise_level << " where K is automatic and the input is\n"
        "                            piecewise planar: at least " << MD::internal::planar_share_threshold << " of its area has its\n"
        "                            normals, after five iterations of the plain filter, within\n"
        "                            4 + 10 v degrees of one of " << MD::internal::planar_planes << " directions (the planar\n"
        "                            share, printed), and under " << MD::internal::curved_share_below << " of it is smoothly\n"
        "                            curved, its neighbours' normals turning evenly around a\n"
        "                            face's (the curved share, printed) [automatic]\n"
        "  --normal-iterations K     normal iterations of the local scheme; interleaved: rounds\n"
        "                            [automatic: from the noise level v, tail t and isolated\n"
        "                            outliers i (printed), the value of 1 2 3 5 7 10 14 20 30\n"
        "                            40 nearest to 34 x S x v^1.2 x t^(2 min(1, i/0.06)),\n"
        "                            times (d/0.055)^(-0.5 w) below v = 0.11, with d how\n"
        "                            quickly the filter settles (printed) and w from 1 at\n"
        "                            v = 0.09 to 0 at v = 0.11; mostly planar: that times\n"
        "                            min(2, max(1, 1 + 5 (v - 0.06))), to the nearest value;\n"
        "                            sparse creases (sigma_s automatic, v at least " << MD::internal::sparse_creases_from_noise << ",\n"
        "                            planar share at least " << MD::internal::sparse_creases_from_share << ", one width, under " << MD::internal::crease_share_reference << " of\n"
        "                            the area along edges sharper than 30 degrees: the crease\n"
        "                            share c, printed): that times min(4, (0.09/c)^2.4);\n"
        "                            guided: nearest to S x max(3, 30 (v/0.28)^2);\n"
        "                            piecewise planar: " << MD::internal::planar_rounds << " x S]\n"
        "  --vertex-iterations T     vertex update iterations (per round, interleaved)\n"
        "                            [" << MD::internal::default_vertex_iterations << "; guided, local scheme "
     << MD::internal::guided_vertex_iterations << "; piecewise planar " << MD::internal::planar_vertex_iterations << "; sparse creases,\n"
        "                            crease share at least " << MD::internal::sparse_creases_vertex_from << ": " << MD::internal::sparse_creases_vertex_iterations << "]\n"
        "  --lambda L                data weight of the global scheme, in (0, 1]\n"
        "                            [automatic: 0.0003 / (S x v^2) within [0.0003, 0.1];\n"
        "                            guided " << MD::internal::default_lambda << " / S]\n"
        "  --strength S              more (S > 1) or less (S < 1) smoothing than the automatic\n"
        "                            amount: scales K, or divides lambda, in (0, 100] [1]\n"
        "  --neighborhood vertex|edge|radius  faces sharing a vertex, an edge, or within a radius\n"
        "                            [vertex; guided radius]\n"
        "  --radius R                radius of --neighborhood radius, in mesh units, > 0\n"
        "                            [" << MD::internal::guided_radius_factor << " x the mean centroid distance of edge-adjacent faces]\n"
        "  --interleave              each normal iteration followed by the vertex update, on the\n"
        "                            moved mesh [off; guided, local scheme: on]\n"
        "  --no-interleave           the normal filter, then the vertex update\n"
        "  --recompute-weights       recompute the range weights every iteration [on]\n"
        "  --fixed-weights           measure the range weights once, on the input (the paper)\n"
        "  --keep-fold-overs         turn off the fold-over repair, the vertex update's tangential\n"
        "                            term that unfolds folded faces and keeps features in place\n"
        "                            [repair on]\n"
        "  --max-displacement D      no vertex ends farther than D from its input position:\n"
        "                            D in mesh units, or 'Xmel' for X mean edge lengths of the\n"
        "                            input, e.g. 0.5mel [no bound]\n"
        "  --creases A               keep the creases sharp: the edges whose faces meet at more\n"
        "                            than A degrees on a copy denoised at strength 0.5 (CGAL's\n"
        "                            detect_sharp_edges) become constrained edges, which no\n"
        "                            neighbourhood crosses [none]\n"
        "  --crease-motion fit|along how the crease vertices move: fit the filtered normals like\n"
        "                            the others, or only along their crease lines [fit]\n"
        "  --threads N               threads to use, >= 1 [all; the result is the same for any N]\n"
        "  --mark-folded             colour the output's faces (OFF and PLY): folded ones red,\n"
        "                            the others grey\n"
        "  -q, --quiet               print errors only\n"
        "  -v, --verbose             also print each repair of the input, one line each\n"
        "  -h, --help                show this help\n"
        "\nThe tool reports the folded faces of the input and of the output: a face is folded\n"
        "when its normal points away from the area-weighted mean normal of its edge neighbours.\n"
        "\nWhen stderr is a terminal and the run lasts more than half a second, the stage and\n"
        "its progress are shown there on one line, updated in place (the environment variable\n"
        "BILATERAL_DENOISE_PROGRESS_DELAY sets the delay, in seconds); nothing otherwise.\n"
        "\nExit status: 0 success, 1 bad input or failed run, 2 usage error.\n"
        "Whether the output can be created is checked before the input is read. The output is\n"
        "written to a temporary file and renamed, so a failed run writes nothing.\n";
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

// The value of `choices` named `s`; otherwise a usage error that lists the names.
template <typename T>
T parse_choice(const std::string& flag, const std::string& s,
               std::initializer_list<std::pair<const char*, T>> choices)
{
  std::string names; // "a, b or c"
  std::size_t k = 0;
  for(const auto& c : choices)
  {
    if(s == c.first)
      return c.second;
    names += std::string(k == 0 ? "" : (k + 1 == choices.size() ? " or " : ", ")) + c.first;
    ++k;
  }
  throw Usage_error(flag + " expects " + names + ", got '" + s + "'");
}

long parse_long(const std::string& flag, const std::string& s)
{
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if(s.empty() || *end != '\0')
    throw Usage_error(flag + " expects a whole number, got '" + s + "'");
  return v;
}

// The neighbourhood the options and the method's defaults give.
MD::Face_neighborhood neighborhood_of(const Options& o)
{
  return o.neighborhood.value_or(
    MD::internal::read_settings(MD::parameters::guidance(o.guidance).scheme(o.scheme)).neighborhood);
}

// The library's parameters for the options: those the user did not give stay empty, and the
// library chooses them for the mesh (and reports them through chosen_parameters).
auto parameters_of(const Options& o, std::optional<double> max_displacement)
{
  return MD::parameters::guidance(o.guidance)
    .scheme(o.scheme)
    .strength(o.strength)
    .sigma_s(o.sigma_s)
    .sigma_c(o.sigma_c)
    .face_neighborhood(o.neighborhood)
    .neighborhood_radius(o.radius)
    .number_of_iterations(o.normal_iterations)
    .number_of_vertex_iterations(o.vertex_iterations)
    .lambda(o.lambda)
    .interleave_vertex_updates(o.interleave)
    .recompute_weights(o.recompute_weights)
    .repair_fold_overs(o.repair_fold_overs)
    .adaptive_sigma_c(o.adaptive_sigma_c)
    .maximum_displacement(max_displacement);
}

const char* name_of(MD::Face_neighborhood n)
{
  return n == MD::Face_neighborhood::vertex ? "vertex"
         : n == MD::Face_neighborhood::edge ? "edge" : "radius";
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
      o.scheme = parse_choice<MD::Scheme>(
        a, value(), {{"local", MD::Scheme::local}, {"global", MD::Scheme::global}});
    else if(a == "--sigma-s") o.sigma_s = parse_double(a, value());
    else if(a == "--sigma-c") o.sigma_c = parse_double(a, value());
    else if(a == "--normal-iterations") o.normal_iterations = parse_long(a, value());
    else if(a == "--vertex-iterations") o.vertex_iterations = parse_long(a, value());
    else if(a == "--lambda") o.lambda = parse_double(a, value());
    else if(a == "--strength") o.strength = parse_double(a, value());
    else if(a == "--neighborhood")
      o.neighborhood = parse_choice<MD::Face_neighborhood>(
        a, value(), {{"vertex", MD::Face_neighborhood::vertex},
                     {"edge", MD::Face_neighborhood::edge},
                     {"radius", MD::Face_neighborhood::radius}});
    else if(a == "--guidance")
      o.guidance = parse_choice<MD::Guidance>(
        a, value(), {{"none", MD::Guidance::none}, {"patch", MD::Guidance::patch}, {"automatic", MD::Guidance::automatic}});
    else if(a == "--radius") o.radius = parse_double(a, value());
    else if(a == "--interleave") o.interleave = true;
    else if(a == "--no-interleave") o.interleave = false;
    else if(a == "--recompute-weights") o.recompute_weights = true;
    else if(a == "--fixed-weights") o.recompute_weights = false;
    else if(a == "--keep-fold-overs") o.repair_fold_overs = false;
    else if(a == "--adaptive-sigma-c") o.adaptive_sigma_c = true;
    else if(a == "--no-adaptive-sigma-c") o.adaptive_sigma_c = false;
    else if(a == "--creases")
    {
      const std::string v = value();
      o.crease_angle = parse_double(a, v);
      if(!(*o.crease_angle > 0 && *o.crease_angle < 180))
        throw Usage_error("--creases takes an angle in degrees, in (0, 180) (got " + v + ")");
    }
    else if(a == "--crease-motion")
      o.crease_motion = parse_choice<MD::Crease_motion>(a, value(), {{"fit", MD::Crease_motion::fit}, {"along", MD::Crease_motion::along}});
    else if(a == "--max-displacement")
    {
      std::string v = value();
      o.max_displacement_in_mel = v.size() > 3 && v.compare(v.size() - 3, 3, "mel") == 0;
      if(o.max_displacement_in_mel)
        v.resize(v.size() - 3);
      o.max_displacement = parse_double(a, v);
      if(!(*o.max_displacement > 0) || !std::isfinite(*o.max_displacement))
        throw Usage_error("--max-displacement must be positive and finite (got " + v + ")");
    }
    else if(a == "--mark-folded") o.mark_folded = true;
    else if(a == "-q" || a == "--quiet") o.report = Options::Report::quiet;
    else if(a == "-v" || a == "--verbose") o.report = Options::Report::verbose;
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
  if(o.mark_folded)
  {
    const auto f = mesh_denoising_cli::format_of(o.output);
    if(f && *f != mesh_denoising_cli::Format::off && *f != mesh_denoising_cli::Format::ply)
      throw Usage_error("--mark-folded needs an .off or .ply output, which can hold face colours");
  }
  try
  {
    if(o.radius && (!(*o.radius > 0) || !std::isfinite(*o.radius)))
      throw Usage_error("--radius must be positive and finite (got " + std::to_string(*o.radius) + ")");
    if(o.radius && neighborhood_of(o) != MD::Face_neighborhood::radius)
      throw Usage_error("--radius needs --neighborhood radius (or --guidance patch)");
    MD::internal::read_settings(parameters_of(o, std::nullopt));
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

// The stage and its progress on one line of stderr, redrawn in place, when stderr is a terminal
// and the run has lasted more than `delay` seconds; nothing otherwise. A thread of its own draws
// the stage when the delay is up, so that a long stage with no progress to report (reading a
// large file) shows too; afterwards the calls redraw it.
class Progress_line
{
public:
  Progress_line(bool on, double delay)
    : m_on(on), m_delay(delay), m_start(Clock::now())
  {
    if(m_on)
      m_ticker = std::thread([this] {
        std::unique_lock<std::mutex> lock(m_mutex);
        const auto deadline = m_start + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(m_delay));
        if(!m_wake.wait_until(lock, deadline, [this] { return m_stop; }) && m_active)
          draw(m_fraction);
      });
  }
  ~Progress_line()
  {
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_stop = true;
    }
    m_wake.notify_all();
    if(m_ticker.joinable())
      m_ticker.join();
    clear();
  }
  Progress_line(const Progress_line&) = delete;
  Progress_line& operator=(const Progress_line&) = delete;

  void stage(const char* name)
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_stage = name;
    m_active = true;
    m_fraction = -1;
    draw(-1);
  }
  // fraction in [0, 1] of the current stage; true: go on
  bool operator()(double fraction)
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_fraction = fraction;
    draw(fraction);
    return true;
  }
  // erases the line, until the next stage
  void clear()
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_active = false;
    if(m_drawn)
      std::cerr << "\r\033[K" << std::flush;
    m_drawn = false;
  }

private:
  void draw(double fraction) // with m_mutex held
  {
    if(!m_on || seconds_since(m_start) < m_delay)
      return;
    const int percent = fraction < 0 ? -1 : int(std::min(1.0, fraction) * 100);
    if(m_drawn && percent == m_percent && m_stage == m_drawn_stage)
      return;
    std::cerr << "\r\033[K" << m_stage;
    if(percent >= 0)
      std::cerr << " " << percent << "%";
    std::cerr << std::flush;
    m_drawn = true;
    m_percent = percent;
    m_drawn_stage = m_stage;
  }

  bool m_on;
  double m_delay;
  Clock::time_point m_start;
  std::mutex m_mutex;
  std::condition_variable m_wake;
  std::thread m_ticker;
  bool m_stop = false;
  bool m_active = false;
  double m_fraction = -1;
  const char* m_stage = "";
  const char* m_drawn_stage = nullptr;
  int m_percent = -2;
  bool m_drawn = false;
};

double progress_delay()
{
  const char* v = std::getenv("BILATERAL_DENOISE_PROGRESS_DELAY");
  if(v == nullptr || *v == '\0')
    return 0.5;
  char* end = nullptr;
  const double d = std::strtod(v, &end);
  return *end == '\0' && d >= 0 ? d : 0.5;
}

// The temporary file next to the output that the run writes into, created before any work so that
// an output that cannot be written is reported at once; removed unless committed by a rename.
class Output_file
{
public:
  explicit Output_file(const fs::path& out) : m_out(out)
  {
    std::error_code ec;
    if(fs::is_directory(out, ec))
      throw std::invalid_argument("cannot write " + out.string() + ": it is a directory");
    if(fs::exists(out, ec) && ::access(out.c_str(), W_OK) != 0)
      throw std::invalid_argument("cannot write " + out.string() + ": " + std::strerror(errno));
    const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
    m_tmp = dir / ("." + out.stem().string() + ".tmp" + std::to_string(::getpid()) +
                   out.extension().string());
    m_stream.open(m_tmp, std::ios::binary | std::ios::trunc);
    if(!m_stream)
    {
      const std::string why = std::strerror(errno);
      throw std::invalid_argument("cannot write " + out.string() + ": " +
                                  (fs::is_directory(dir, ec) ? why : "no folder " + dir.string()));
    }
  }
  ~Output_file()
  {
    if(!m_committed)
    {
      m_stream.close();
      std::error_code ec;
      fs::remove(m_tmp, ec);
    }
  }
  std::ofstream& stream() { return m_stream; }
  // closes the stream and renames the file onto the output
  void commit()
  {
    m_stream.close();
    if(m_stream.fail())
      throw std::runtime_error("cannot write " + m_out.string());
    std::error_code ec;
    fs::rename(m_tmp, m_out, ec);
    if(ec)
      throw std::runtime_error("cannot write " + m_out.string() + ": " + ec.message());
    m_committed = true;
  }

private:
  fs::path m_out, m_tmp;
  std::ofstream m_stream;
  bool m_committed = false;
};

// Writes `mesh` in `format` to `os`: PLY and STL binary through CGAL's writers, OFF and OBJ with
// the shortest decimal of each coordinate that reads back as the same double (write_output.h).
bool write_mesh(std::ostream& os, mesh_denoising_cli::Format format, const Mesh& mesh)
{
  using F = mesh_denoising_cli::Format;
  const auto np = CGAL::parameters::stream_precision(17);
  switch(format)
  {
  case F::off: return mesh_denoising_cli::write_ascii(os, mesh, false);
  case F::obj: return mesh_denoising_cli::write_ascii(os, mesh, true);
  case F::ply: CGAL::IO::set_mode(os, CGAL::IO::BINARY); return CGAL::IO::write_PLY(os, mesh, np);
  case F::stl: CGAL::IO::set_mode(os, CGAL::IO::BINARY); return CGAL::IO::write_STL(os, mesh, np);
  }
  return false;
}

int run(Options o)
{
  // the report: on stdout, or nowhere with --quiet
  std::ostream quiet(nullptr);
  std::ostream& report_out = o.report == Options::Report::quiet ? quiet : std::cout;
#if defined(CGAL_LINKED_WITH_TBB)
  std::optional<tbb::global_control> limit;
  if(o.threads > 0)
    limit.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(o.threads));
#else
  if(o.threads > 1)
    report_out << "note       built without TBB: --threads " << o.threads << " runs on one thread\n";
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
  Output_file output(out);
  Progress_line progress(::isatty(STDERR_FILENO) == 1, progress_delay());
  const std::function<bool(double)> to_progress = [&](double f) { return progress(f); };
  progress.stage("reading");

  auto t = Clock::now();
  Mesh mesh;
  std::ifstream file(o.input, std::ios::binary);
  if(!file)
    throw std::invalid_argument("cannot open " + o.input);
  const mesh_denoising_cli::Read_report report =
    mesh_denoising_cli::read_triangle_mesh(file, *mesh_denoising_cli::format_of(o.input), o.input,
                                           mesh, o.report == Options::Report::verbose);
  const double t_read = seconds_since(t);
  progress.clear();
  report_out << "input      " << o.input << ": " << report.points << " vertices, " << report.polygons
            << " faces (" << std::fixed << std::setprecision(3) << t_read << " s)\n";
  const std::vector<std::string> notes = report.notes();
  for(const std::string& note : notes)
    report_out << "repaired   " << note << "\n";
  if(o.report == Options::Report::verbose) // a line repeated (a polygon's triangles) once, counted
    for(std::size_t k = 0, next = 0; k < report.details.size(); k = next)
    {
      while(next < report.details.size() && report.details[next] == report.details[k])
        ++next;
      report_out << "repair     " << report.details[k];
      if(next - k > 1)
        report_out << " (" << next - k << " times)";
      report_out << "\n";
    }
  if(!notes.empty())
    report_out << "mesh       " << num_vertices(mesh) << " vertices, " << num_faces(mesh)
              << " triangles\n";

  report_out << std::defaultfloat << std::setprecision(6);
  std::optional<double> max_displacement;
  if(o.max_displacement)
    max_displacement = *o.max_displacement * (o.max_displacement_in_mel ? MD::mean_edge_length(mesh) : 1.0);
  const std::size_t folded_before = MD::count_folded_faces(mesh);
  // the creases, on a lightly denoised copy (same indices), as constrained edges of `mesh`
  auto creases = mesh.add_property_map<Mesh::Edge_index, bool>("e:bilateral_denoise_crease", false).first;
  if(o.crease_angle)
  {
    t = Clock::now();
    progress.stage("creases");
    Mesh light = mesh;
    MD::denoise_mesh<Concurrency>(light, MD::parameters::strength(0.5).callback(to_progress));
    auto sharp = light.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
    CGAL::Polygon_mesh_processing::detect_sharp_edges(light, *o.crease_angle, sharp);
    std::size_t count = 0;
    for(auto e : edges(mesh))
      count += (creases[e] = sharp[e]) ? 1 : 0;
    progress.clear();
    report_out << "creases    " << count << " edges over " << *o.crease_angle
              << " degrees (detected on a copy denoised at strength 0.5, "
              << std::fixed << std::setprecision(3) << seconds_since(t) << " s), crease_motion="
              << (o.crease_motion == MD::Crease_motion::fit ? "fit" : "along") << "\n"
              << std::defaultfloat << std::setprecision(6);
  }

  // One call: the library chooses what the options leave open, from this mesh, and reports it.
  MD::Automatic_parameters a;
  const auto np = parameters_of(o, max_displacement).chosen_parameters(&a).callback(to_progress);
  t = Clock::now();
  progress.stage("denoising");
  if(o.crease_angle)
    MD::denoise_mesh<Concurrency>(mesh, np.edge_is_constrained_map(creases).crease_motion(o.crease_motion));
  else
    MD::denoise_mesh<Concurrency>(mesh, np);
  const double t_denoise = seconds_since(t);
  progress.clear();
  mesh.remove_property_map(creases);

  const bool local = a.scheme == MD::Scheme::local;
  const bool guided = a.guidance != MD::Guidance::none;
  const bool radius = a.face_neighborhood == MD::Face_neighborhood::radius;
  report_out << std::defaultfloat << std::setprecision(6)
            << "scheme     " << (local ? "local (Scheme I)" : "global (Scheme II)")
            << (guided ? ", guided by patches" : "") << "\n"
            << "noise      level " << a.noise_level << " mean edge lengths, tail "
            << a.noise_tail << ", isolated outliers " << a.isolated_outliers << " (estimated)";
  if(a.folded_share >= 0)
    report_out << "; folded share " << a.folded_share << " (measured)";
  if(a.filter_decay >= 0)
    report_out << "; filter decay " << a.filter_decay << " (measured)";
  if(a.planar_share >= 0)
  {
    report_out << "; planar share " << a.planar_share;
    if(a.curved_share >= 0)
      report_out << ", curved share " << a.curved_share;
    if(a.crease_share >= 0)
      report_out << ", crease share " << a.crease_share;
    report_out << " (measured)";
  }
  report_out << "\n"
            << "parameters guidance=" << (guided ? "patch" : "none")
            << (o.guidance != MD::Guidance::automatic ? ""
                : (a.piecewise_planar ? " (automatic: piecewise planar)" : " (automatic)"))
            << " sigma_s=" << a.sigma_s
            << (o.sigma_s ? "" : (guided ? (a.piecewise_planar ? " (planar default)" : " (guided default)")
                                         : (a.mostly_planar ? " (automatic: mostly planar)" : " (automatic)")))
            << " sigma_c=" << a.sigma_c << (o.sigma_c ? "" : " (automatic)")
            << (a.adaptive_sigma_c ? " scaled by the local spacing" : "")
            << (a.adaptive_sigma_c && !o.adaptive_sigma_c ? " (automatic)" : "")
            << " neighborhood=" << name_of(a.face_neighborhood);
  if(radius)
    report_out << " radius=" << a.neighborhood_radius << (o.radius ? "" : " (automatic)");
  if(local)
    report_out << " normal_iterations=" << a.number_of_iterations
              << (o.normal_iterations ? ""
                  : (a.sparse_creases ? (a.mostly_planar ? " (automatic: mostly planar, sparse creases)"
                                                         : " (automatic: sparse creases)")
                                      : (a.mostly_planar ? " (automatic: mostly planar)" : " (automatic)")))
              << " recompute_weights=" << (a.recompute_weights ? "yes" : "no");
  else
    report_out << " lambda=" << a.lambda << (o.lambda ? "" : " (automatic)");
  report_out << " interleave=" << (a.interleave_vertex_updates ? "yes" : "no")
            << " vertex_iterations=" << a.number_of_vertex_iterations
            << (a.piecewise_planar && !o.vertex_iterations ? " (planar default)" : "")
            << (a.sparse_creases && !o.vertex_iterations &&
                    MD::internal::sparse_creases_take_vertex_iterations(a.crease_share)
                  ? " (automatic: sparse creases)"
                  : "")
            << " repair_fold_overs=" << (a.repair_fold_overs ? "yes" : "no");
  if(o.strength != 1)
    report_out << " strength=" << o.strength;
  if(max_displacement)
  {
    report_out << " max_displacement=" << *max_displacement;
    if(o.max_displacement_in_mel)
      report_out << " (" << *o.max_displacement << " mean edge lengths)";
  }
  report_out << "\n";
  std::size_t folded_after = 0;
  if(o.mark_folded) // written with the mesh as its face colours (Surface_mesh's "f:color")
  {
    auto folded = mesh.add_property_map<Mesh::Face_index, bool>("f:bilateral_denoise_folded", false).first;
    folded_after = MD::count_folded_faces(mesh, MD::parameters::folded_face_map(folded));
    auto colour = mesh.add_property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
    for(auto f : faces(mesh))
      colour[f] = folded[f] ? CGAL::IO::Color(230, 20, 20) : CGAL::IO::Color(205, 205, 205);
    mesh.remove_property_map(folded);
  }
  else
    folded_after = MD::count_folded_faces(mesh);
  report_out << "folded     " << folded_before << " faces in the input, " << folded_after
             << " in the output" << (o.mark_folded ? " (red in the output)" : "") << "\n";

  // Written into the temporary file made at the start, then renamed: a failed write leaves no
  // partial file.
  t = Clock::now();
  progress.stage("writing");
  if(!write_mesh(output.stream(), *mesh_denoising_cli::format_of(o.output), mesh))
    throw std::runtime_error("cannot write " + o.output);
  output.commit();
  progress.clear();
  const double t_write = seconds_since(t);

  report_out << std::fixed << std::setprecision(3)
            << "time       read " << t_read << " s, denoise " << t_denoise
            << " s (the automatic parameters included), write " << t_write << " s\n"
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
