// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Reads the named parameters and the mesh into the flat form the kernels use, and writes back.

#ifndef CGAL_MESH_DENOISING_INTERNAL_SETUP_H
#define CGAL_MESH_DENOISING_INTERNAL_SETUP_H

#include <CGAL/Mesh_denoising/parameters.h>

#include <CGAL/Mesh_denoising/internal/global_filter.h>
#include <CGAL/Mesh_denoising/internal/noise_level.h>
#include <CGAL/Mesh_denoising/internal/vertex_update.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <type_traits>

namespace CGAL {
namespace Mesh_denoising {
namespace internal_np {
// The region of the overloads that take a face range: a const std::vector<char>*, per face index
// of the source mesh, 1 for the faces of the range. Not a public parameter.
enum region_t { region };
} // namespace internal_np
namespace internal {

// true for a named parameter pack (CGAL's or this package's), which tells the overloads with a
// face range from those without one
template <typename T, typename Tag, typename Base>
std::true_type named_parameters_test(const CGAL::Named_function_parameters<T, Tag, Base>*);
std::false_type named_parameters_test(...);
template <typename T>
using is_named_parameters =
  decltype(named_parameters_test(static_cast<const std::remove_cv_t<T>*>(nullptr)));

// The region of `faces` in `tm` as a mask over the face indices of `fim`. Throws
// std::invalid_argument for a face whose index is not one of tm's.
template <typename FaceRange, typename TriangleMesh, typename FaceIndexMap>
std::vector<char> region_mask(const FaceRange& faces, const TriangleMesh& tm, FaceIndexMap fim)
{
  const std::size_t nf = num_faces(tm);
  std::vector<char> mask(nf, 0);
  for(const auto& f : faces)
  {
    const std::size_t i = static_cast<std::size_t>(get(fim, f));
    if(i >= nf)
      throw std::invalid_argument("Mesh_denoising: the face range holds a face that is not one of "
                                  "the mesh's (its index is out of range)");
    mask[i] = 1;
  }
  return mask;
}

// `np` with the region `mask` added.
template <typename NamedParameters>
Named_parameters<const std::vector<char>*, internal_np::region_t, NamedParameters>
with_region(const NamedParameters& np, const std::vector<char>* mask)
{
  return Named_parameters<const std::vector<char>*, internal_np::region_t, NamedParameters>(mask, np);
}

// Defaults, chosen with the benchmark suite (doc/results.md) and documented with the public
// functions and in the README. sigma_s and sigma_c are automatic unless given.
constexpr unsigned default_normal_iterations = 5;
constexpr unsigned default_vertex_iterations = 10;
constexpr double default_lambda = 0.01;
constexpr Face_neighborhood default_neighborhood = Face_neighborhood::vertex;
constexpr bool default_recompute_weights = true;
constexpr bool default_prevent_face_inversions = false;
constexpr bool default_repair_fold_overs = true;
constexpr bool default_adaptive_sigma_c = false;
constexpr unsigned max_iterations = 100000;
// The guided method's own defaults (Zhang et al. 2015), measured with the benchmark suite on the
// public pairs (doc/results.md): a radius neighbourhood of 2 sigma-bar, sigma_s 0.28 on the
// guidance, and, in the local scheme, rounds of one normal iteration and 5 vertex iterations
// (the reference code's 0.35, 20 and 10 smooth organic models more). The number of rounds is
// chosen from the noise level (resolve_automatic): guided_normal_iterations at nu = 0.28.
constexpr double guided_sigma_s = 0.28;
constexpr unsigned guided_normal_iterations = 30;
constexpr unsigned guided_vertex_iterations = 5;
constexpr double guided_radius_factor = 2.0; // the radius, in mean centroid distances
// Guidance::automatic: the patch guidance from this noise level on (local scheme), fitted with
// the benchmark suite (doc/results.md, "Plain or guided").
constexpr double guided_from_noise_level = 0.28;
// From that level up to guided_any_from, where the number of iterations is automatic, an input
// with few folded faces (under guided_plain_folded_below of its faces, count_folded_faces' test:
// the noise lies mostly along the normals) runs the plain filter's trial (below), and where its
// planar share is under guided_plain_planar_below (an organic shape) it keeps the plain filter,
// which follows a curved surface that the patch guidance, made for planes meeting at edges, cuts
// into facets: on four organic models with noise along their normals of 0.3 and 0.4 mean edge
// lengths (nu 0.32-0.42, planar shares 0.12-0.20, folded shares 0-0.016), the plain filter's
// E_v was 0.78-1.00 of the guided method's. Noise in random directions folds a tenth to a
// quarter of the faces at these levels, and there the guided method is better on every model;
// CAD models read planar shares of 0.26 (twelve, along its normals at 0.4) to 0.64
// (doc/results.md, "Plain or guided").
constexpr double guided_any_from = 0.45;
constexpr double guided_plain_folded_below = 0.05;
constexpr double guided_plain_planar_below = 0.2;
// Guidance::automatic below that level, where the number of iterations is automatic too: the
// plain filter's trial iterations (filter_decay) tell whether the input is piecewise planar
// (planar_share over planar_planes directions within planar_tolerance of the noise level, at
// least planar_share_threshold). Such an input is denoised with the guided method and more
// smoothing than any other wants: planar_rounds rounds (times the strength) of one normal
// iteration and planar_vertex_iterations vertex iterations, sigma_s planar_sigma_s. On planes,
// more smoothing only flattens them further, and the guided method keeps their edges (with the
// guided default sigma_s, 0.28, it rounds the concave edges of a staircase). The test was fitted
// on the benchmark's one planar model (twelve) against its 67 cases of the other models; the
// settings on twelve and on planar shapes made for the purpose, and checked on two more
// (doc/results.md, "Piecewise planar inputs").
// An input with curved parts is not taken as piecewise planar, whatever its planar share: where
// curved_share (normal_filter.h) measures at least curved_share_below of its area, the guided
// method at the planar defaults would cut the curved parts into facets (a plate with a boss and a
// hole, 0.86-0.88 of whose area lies on its planes: doc/results.md, "Piecewise planar inputs").
constexpr unsigned planar_planes = 12;
constexpr double planar_share_threshold = 0.78;
constexpr double curved_share_below = 0.02;
constexpr double planar_sigma_s = 0.12;
constexpr unsigned planar_rounds = 60;
constexpr unsigned planar_vertex_iterations = 20;
// The plain filter, Scheme I, where K and sigma_s are automatic and nu < guided_from_noise_level:
// where the trial (the automatic guidance's, or the same iterations run by resolve_automatic)
// finds the input mostly planar (a planar share of at least mostly_planar_share, and not taken as
// piecewise planar by the automatic guidance) and its noise has few isolated outliers (under
// mostly_planar_isolated: the tail of its residuals comes from features, not impulses), the plain
// filter's defaults are those of a CAD model: sigma_s mostly_planar_sigma_s, and K the plain
// rule's times mostly_planar_factor(nu) (to the nearest ladder value), each where the caller gave
// none. A narrower range keeps a CAD model's edges, and needs more iterations for the same
// smoothing. Fitted with the benchmark suite on block and fandisk, the benchmark's two models in
// that range (doc/results.md, "Mostly planar inputs").
constexpr double mostly_planar_share = 0.5;
constexpr double mostly_planar_isolated = 0.035;
constexpr double mostly_planar_sigma_s = 0.3;
inline double mostly_planar_factor(double nu)
{
  return std::min(2.0, std::max(1.0, 1.0 + 5.0 * (nu - 0.06)));
}
// The plain filter, Scheme I, where K and sigma_s are automatic and nu < guided_from_noise_level
// (where the trial measures the shares): on an input
// with a planar share of at least sparse_creases_from_share whose sharp edges are few for its
// resolution (crease_share, normal_filter.h, under crease_share_reference) and whose faces are
// evenly spaced (no adaptive sigma_c), K is the rule's (after mostly_planar_factor) times
// sparse_creases_factor(crease share), to the nearest ladder value. More iterations flatten the
// planes and cylinders further and round the edges more; the fewer faces lie along the edges, the
// later the second outweighs the first. Fitted on the benchmark's cylinder and three parts made
// with CGAL (corefinement and isotropic remeshing), checked on parts made after the rule was
// fixed (doc/results.md, "Sparse creases"). The planar share keeps organic models out (at most
// 0.24 on the benchmark's, 0.30 on the raw scans), and the even spacing keeps out a mesh refined
// in places, whose fine parts more iterations flatten. Not below a noise level of
// sparse_creases_from_noise, where there is little noise to flatten (on the shipped cylinder
// without noise, K 5 instead of 1 would move it 0.010 mean edge lengths from itself instead of
// 0.004); the benchmark's lowest level is 0.043.
// Where the creases are sparse but there are some (a crease share of at least
// sparse_creases_vertex_from), the vertex update runs sparse_creases_vertex_iterations iterations
// where the caller gave none: on the three parts the rule was fitted on, 8-18% lower E_v than 10
// at the rule's K; on the benchmark's cylinder, whose crease share is 0-0.012, 20 cost 4-13%.
constexpr double sparse_creases_from_share = 0.4;
constexpr double sparse_creases_from_noise = 0.03;
constexpr double sparse_creases_vertex_from = 0.02;
constexpr unsigned sparse_creases_vertex_iterations = 20;
constexpr double crease_share_reference = 0.09;
constexpr double sparse_creases_exponent = 2.4;
constexpr double sparse_creases_most = 4.0;
inline double sparse_creases_factor(double crease_share)
{
  if(!(crease_share < crease_share_reference))
    return 1.0;
  const double ratio = crease_share_reference / std::max(crease_share, 1e-6);
  return std::min(sparse_creases_most, std::pow(ratio, sparse_creases_exponent));
}
// whether an input with sparse creases (sparse_creases_factor > 1) of this crease share also
// takes sparse_creases_vertex_iterations, where the caller gave no vertex iterations
inline bool sparse_creases_take_vertex_iterations(double crease_share)
{
  return crease_share >= sparse_creases_vertex_from;
}
// the tolerance, in radians: 4 degrees and 10 more per mean edge length of noise level
inline double planar_tolerance(double nu)
{
  return (4.0 + 10.0 * std::max(0.0, nu)) * 3.14159265358979323846 / 180.0;
}

struct Settings
{
  double sigma_s = 0; // 0: automatic
  double sigma_c = 0; // 0: automatic
  bool adaptive_sigma_c = default_adaptive_sigma_c; // sigma_c scaled by the local face spacing
  bool adaptive_sigma_c_given = false; // if not, chosen from the mesh (uneven_spacing)
  double lambda = default_lambda;
  Face_neighborhood neighborhood = default_neighborhood;
  unsigned normal_iterations = default_normal_iterations;
  unsigned vertex_iterations = default_vertex_iterations;
  bool recompute_weights = default_recompute_weights;
  Scheme scheme = Scheme::local;
  bool prevent_face_inversions = default_prevent_face_inversions;
  Guide_kind guide = Guide_kind::normals;
  double neighborhood_radius = 0; // 0: guided_radius_factor mean centroid distances
  bool interleave = false;
  bool repair_fold_overs = default_repair_fold_overs;
  // what the caller left to the defaults that depend on the mesh (resolve_automatic)
  bool iterations_given = false, lambda_given = false, vertex_iterations_given = false;
  bool planar = false; // the guided method with the defaults of a piecewise planar input
  double strength = 1; // scales the automatic amount of smoothing
  double maximum_displacement = HUGE_VAL; // from the input positions, in mesh units
  Crease_motion creases = Crease_motion::fit;

  // `input`: the positions that maximum_displacement is measured from
  Vertex_update vertex_update(const std::vector<Vec3>* input = nullptr) const
  {
    return Vertex_update{vertex_iterations, prevent_face_inversions, repair_fold_overs,
                         maximum_displacement, input, creases};
  }
};

[[noreturn]] inline void bad_parameter(const std::string& name, const std::string& what, double value)
{
  std::ostringstream s;
  s << "Mesh_denoising: " << name << " " << what << " (got " << value << ")";
  throw std::invalid_argument(s.str());
}

template <typename T>
unsigned checked_count(const T& value, const char* name)
{
  static_assert(std::is_arithmetic<T>::value, "an iteration count must be a number");
  const double v = static_cast<double>(value);
  if(!(v >= 0) || v > double(max_iterations) || v != std::floor(v))
    bad_parameter(name, "must be a whole number from 0 to 100000", v);
  return static_cast<unsigned>(value);
}

// A parameter's value as a T, if the caller gave one: a value, or a std::optional that holds
// one. An empty std::optional counts as not given, so that a tool can forward its own optional
// settings in one call, whatever its user gave.
template <typename T>
std::optional<T> given_value(const CGAL::internal_np::Param_not_found&)
{
  return std::nullopt;
}
template <typename T, typename V>
std::optional<T> given_value(const std::optional<V>& v)
{
  return v ? std::optional<T>(static_cast<T>(*v)) : std::nullopt;
}
template <typename T, typename V>
std::optional<T> given_value(const V& v)
{
  if constexpr(std::is_arithmetic<V>::value || std::is_enum<V>::value)
    return static_cast<T>(v);
  else
    return static_cast<T>(CGAL::to_double(v));
}

// Reads and validates this package's parameters. The checks run in every build type. With
// `planar` (the automatic guidance found the input piecewise planar), the guided method's
// defaults are the planar ones.
template <typename NamedParameters>
Settings read_settings(const NamedParameters& np, bool planar = false)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  Settings s;
  // Guidance::automatic is resolved before (resolve_guidance); where it is not, it is none
  const Guidance guidance =
    choose_parameter(get_parameter(np, internal_np::guidance), Guidance::automatic);
  constexpr bool field_given = !is_default_parameter<NamedParameters, internal_np::guidance_normal_t>::value;
  if(field_given && guidance == Guidance::patch)
    throw std::invalid_argument("Mesh_denoising: guidance(Guidance::patch) and guidance_normal_map "
                                "exclude each other: give one of them");
  s.guide = field_given ? Guide_kind::field
                        : (guidance == Guidance::patch ? Guide_kind::patch : Guide_kind::normals);
  const bool guided = s.guide != Guide_kind::normals;
  s.scheme = choose_parameter(get_parameter(np, internal_np::scheme), Scheme::local);
  // the parameters whose defaults depend on the method or the mesh (given_value)
  const std::optional<double> sigma_s = given_value<double>(get_parameter(np, internal_np::sigma_s));
  const std::optional<double> sigma_c = given_value<double>(get_parameter(np, internal_np::sigma_c));
  const std::optional<double> lambda = given_value<double>(get_parameter(np, internal_np::lambda));
  const std::optional<double> iterations =
    given_value<double>(get_parameter(np, CGAL::internal_np::number_of_iterations));
  const std::optional<double> vertex_iterations =
    given_value<double>(get_parameter(np, internal_np::number_of_vertex_iterations));
  const std::optional<Face_neighborhood> neighborhood =
    given_value<Face_neighborhood>(get_parameter(np, internal_np::face_neighborhood));
  const std::optional<bool> interleave =
    given_value<bool>(get_parameter(np, internal_np::interleave_vertex_updates));
  const std::optional<double> radius =
    given_value<double>(get_parameter(np, internal_np::neighborhood_radius));
  const std::optional<double> bound =
    given_value<double>(get_parameter(np, internal_np::maximum_displacement));
  planar = planar && s.guide == Guide_kind::patch;
  s.sigma_s = sigma_s.value_or(guided ? (planar ? planar_sigma_s : guided_sigma_s) : 0.0);
  s.sigma_c = sigma_c.value_or(0.0);
  const std::optional<bool> adaptive =
    given_value<bool>(get_parameter(np, internal_np::adaptive_sigma_c));
  s.adaptive_sigma_c = adaptive.value_or(default_adaptive_sigma_c);
  s.adaptive_sigma_c_given = adaptive.has_value();
  s.lambda = lambda.value_or(default_lambda);
  s.neighborhood = neighborhood.value_or(guided ? Face_neighborhood::radius : default_neighborhood);
  s.normal_iterations =
    checked_count(iterations.value_or(guided ? guided_normal_iterations : default_normal_iterations),
                  "number_of_iterations");
  s.vertex_iterations_given = vertex_iterations.has_value();
  s.vertex_iterations = checked_count(
    vertex_iterations.value_or(guided && s.scheme == Scheme::local
                                 ? (planar ? planar_vertex_iterations : guided_vertex_iterations)
                                 : default_vertex_iterations),
    "number_of_vertex_iterations");
  s.recompute_weights = choose_parameter(get_parameter(np, internal_np::recompute_weights),
                                         default_recompute_weights);
  s.prevent_face_inversions = choose_parameter(
    get_parameter(np, internal_np::prevent_face_inversions), default_prevent_face_inversions);
  s.repair_fold_overs = choose_parameter(get_parameter(np, internal_np::repair_fold_overs),
                                         default_repair_fold_overs);
  s.creases = choose_parameter(get_parameter(np, internal_np::crease_motion), Crease_motion::fit);
  s.interleave = interleave.value_or(guided && s.scheme == Scheme::local);

  s.iterations_given = iterations.has_value();
  s.planar = planar;
  s.lambda_given = lambda.has_value();
  s.strength = CGAL::to_double(choose_parameter(get_parameter(np, internal_np::strength), 1.0));
  if(!(s.strength > 0) || !std::isfinite(s.strength) || s.strength > 100)
    bad_parameter("strength", "must be in (0, 100]", s.strength);
  if(sigma_s && (!(s.sigma_s > 0) || !std::isfinite(s.sigma_s)))
    bad_parameter("sigma_s", "must be positive and finite", s.sigma_s);
  if(sigma_c && (!(s.sigma_c > 0) || !std::isfinite(s.sigma_c)))
    bad_parameter("sigma_c", "must be positive and finite", s.sigma_c);
  if(!(s.lambda > 0 && s.lambda <= 1))
    bad_parameter("lambda", "must be in (0, 1]", s.lambda);
  if(bound)
  {
    s.maximum_displacement = *bound;
    if(!(s.maximum_displacement > 0) || !std::isfinite(s.maximum_displacement))
      bad_parameter("maximum_displacement", "must be positive and finite", s.maximum_displacement);
  }
  if(radius)
  {
    s.neighborhood_radius = *radius;
    if(!(s.neighborhood_radius > 0) || !std::isfinite(s.neighborhood_radius))
      bad_parameter("neighborhood_radius", "must be positive and finite", s.neighborhood_radius);
    if(s.neighborhood != Face_neighborhood::radius)
      throw std::invalid_argument("Mesh_denoising: neighborhood_radius needs "
                                  "face_neighborhood(Face_neighborhood::radius)");
  }
  return s;
}

template <typename Callback>
std::function<bool(double)> to_function(const Callback& c)
{
  return std::function<bool(double)>(c);
}
inline std::function<bool(double)> to_function(const CGAL::internal_np::Param_not_found&)
{
  return {};
}

// Everything a kernel needs, read from the caller's mesh and maps.
struct Problem
{
  Flat_mesh mesh;
  Normal_field field;
  double sigma_s = 0; // the values used: the caller's, or the automatic ones
  double sigma_c = 0;
  double radius = 0;  // of a radius neighbourhood
  Noise_estimate noise; // estimate_noise, where an automatic choice needed it (level -1: not)
  double decay = -1;    // filter_decay, where the automatic K needed it (-1: not measured)
  // the plain filter's normals after `filtered_iterations` iterations (recomputed weights), kept
  // from filter_decay where that is the automatic K (0: none)
  std::vector<Vec3> filtered;
  unsigned filtered_iterations = 0;
  // or, where the automatic K is longer, the state after filter_decay_iteration iterations, to
  // go on from
  std::vector<Float4> resume;
  // what the automatic guidance measured, where it ran the trial (resolve_guidance): the trial,
  // kept for resolve_automatic, with the plain filter's field it was run on
  std::optional<Filter_decay> trial;
  double planar_share = -1; // -1: not measured
  double curved_share = -1; // -1: not measured
  double crease_share = -1; // -1: not measured
  double folded_share = -1; // of the input's faces, where the guidance needed it; -1: not measured
  bool piecewise_planar = false;
  bool mostly_planar = false; // the plain filter with the defaults of a mostly planar input
  bool sparse_creases = false; // the plain filter's K scaled up for sparse creases
  bool given_areas = false; // face_area_map: the areas stay the caller's when the mesh moves
  Guide_kind guide_kind = Guide_kind::normals;
  std::vector<Vec3> guidance_field; // guidance_normal_map, unit vectors
  Patches patches;                  // patch guidance: the patches' faces and edges
  std::function<bool(double)> callback;

  Guide guide() const { return Guide{guide_kind, &guidance_field, &patches}; }
};

// The flat mesh of `tm` and the callback: the first half of read_problem.
template <typename TriangleMesh, typename NamedParameters>
Problem read_mesh(const TriangleMesh& tm, const NamedParameters& np, const Execution& exec = {})
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;

  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const auto vcm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_is_constrained),
                                    CGAL::Static_boolean_property_map<vertex_descriptor, false>());

  Problem p;
  p.callback = to_function(get_parameter(np, CGAL::internal_np::callback));
  p.mesh = make_flat_mesh(tm, vpm, vim, fim, vcm, exec);
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters,
                                                       CGAL::internal_np::edge_is_constrained_t>::value)
    read_creases(tm, get_parameter(np, CGAL::internal_np::edge_is_constrained), fim, p.mesh);
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, internal_np::region_t>::value)
    restrict_to_region(*get_parameter(np, internal_np::region), p.mesh);
  for(const Vec3& x : p.mesh.points)
    if(!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
      throw std::invalid_argument("Mesh_denoising: a vertex has a NaN or infinite coordinate");
  return p;
}

// The second half: the normal field of `p`'s mesh, its neighbourhoods and widths, as `s` and
// `np` ask (the noise level is measured if sigma_s is automatic and `p` has none yet).
template <typename TriangleMesh, typename NamedParameters>
void read_field(const TriangleMesh& tm, const Settings& s, const NamedParameters& np, Problem& p,
                const Execution& exec = {})
{
  using CGAL::parameters::get_parameter;
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  Normal_field& f = p.field;
  compute_face_normals_and_centroids(p.mesh, p.mesh.points, f.normals, f.centroids, &f.areas,
                                     exec);
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, internal_np::face_area_t>::value)
  {
    const auto fam = get_parameter(np, internal_np::face_area);
    for(auto fd : faces(tm))
    {
      const double a = CGAL::to_double(get(fam, fd));
      if(!(a >= 0) || !std::isfinite(a))
        bad_parameter("face_area_map", "must give finite, non-negative areas", a);
      f.areas[p.mesh.face(get(fim, fd))] = a;
    }
  }
  p.given_areas =
    !CGAL::parameters::is_default_parameter<NamedParameters, internal_np::face_area_t>::value;
  p.guide_kind = s.guide;
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters,
                                                       internal_np::guidance_normal_t>::value)
  {
    const auto gm = get_parameter(np, internal_np::guidance_normal);
    p.guidance_field.resize(f.normals.size());
    for(auto fd : faces(tm))
    {
      const auto& g = get(gm, fd);
      Vec3 v{CGAL::to_double(g.x()), CGAL::to_double(g.y()), CGAL::to_double(g.z())};
      if(!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw std::invalid_argument("Mesh_denoising: guidance_normal_map gives a NaN or infinite vector");
      if(!normalize(v))
        throw std::invalid_argument("Mesh_denoising: guidance_normal_map gives a zero vector");
      p.guidance_field[p.mesh.face(get(fim, fd))] = v;
    }
  }
  // The automatic widths and the default radius come from the edge neighbours, found in the same
  // pass as a neighbourhood of faces sharing an edge or a vertex.
  const bool radius = s.neighborhood == Face_neighborhood::radius;
  const bool patch = s.guide == Guide_kind::patch;
  const bool need_sums = !(s.sigma_c > 0) || (radius && !(s.neighborhood_radius > 0));
  Edge_sums sums;
  // Every neighbourhood is cut at the caller's constrained edges (cut_at_creases) and stops at a
  // region's border (region_rows); the global scheme's operator wants a symmetric pattern, so it
  // keeps the mutual pairs of the cut rows.
  const bool local = s.scheme == Scheme::local;
  std::vector<std::array<Index, 3>> across; // faces_across, built once if needed
  auto restricted = [&](Csr rows) {
    if(!p.mesh.crease.empty())
    {
      if(across.empty())
        across = faces_across(p.mesh, exec);
      rows = cut_at_creases(p.mesh, std::move(rows), across, exec);
    }
    return p.mesh.in_region.empty() ? rows : region_rows(p.mesh, rows);
  };
  auto barriers = [&](Csr rows) {
    rows = restricted(std::move(rows));
    return local || p.mesh.crease.empty() ? rows : mutual_neighbors(rows);
  };
  if(!radius)
    f.neighbors = barriers(face_neighbors(p.mesh, s.neighborhood == Face_neighborhood::vertex, exec,
                                          need_sums ? &sums : nullptr, &f.centroids));
  // N_II: the patches of the patch guidance, and where the radius search starts
  Csr vertex_nb;
  if(patch || radius)
    vertex_nb = s.neighborhood == Face_neighborhood::vertex
                  ? f.neighbors
                  : restricted(face_neighbors(p.mesh, true, exec,
                                              radius && need_sums ? &sums : nullptr, &f.centroids));
  const Edge_adjacent_statistics e = need_sums ? edge_adjacent_statistics(sums) : Edge_adjacent_statistics{};
  if(!(s.sigma_s > 0) && p.noise.level < 0) // the plain filter's automatic width, from it
    p.noise = estimate_noise(p.mesh, exec);
  p.sigma_s = s.sigma_s > 0 ? s.sigma_s : automatic_sigma_s(p.noise.level);
  p.sigma_c = s.sigma_c > 0 ? s.sigma_c : e.mean_centroid_distance;
  if(!(p.sigma_c > 0))
    p.sigma_c = 1; // no two faces share an edge: the spatial term is irrelevant
  // sigma_c follows the local face spacing (adaptive_sigma_c; where the caller gives neither it
  // nor sigma_c, if the spacing is uneven: uneven_spacing); a radius neighbourhood is one size
  // everywhere, and its width stays one too
  else if(!radius &&
          (s.adaptive_sigma_c ||
           (!s.adaptive_sigma_c_given && !(s.sigma_c > 0) &&
            uneven_spacing(f.neighbors, f.areas, e.mean_centroid_distance))))
    f.spacing = local_spacing(f.neighbors, f.centroids, exec);
  if(radius)
  {
    p.radius = s.neighborhood_radius > 0 ? s.neighborhood_radius
                                         : guided_radius_factor * e.mean_centroid_distance;
    // the global scheme's operator wants a symmetric pattern without the face itself
    f.neighbors =
      barriers(radius_neighbors(p.mesh, vertex_nb, f.centroids, p.radius, local, !local, exec));
  }
  if(patch)
    p.patches = make_patches(p.mesh, std::move(vertex_nb), exec);
}

template <typename TriangleMesh, typename NamedParameters>
Problem read_problem(const TriangleMesh& tm, const Settings& s, const NamedParameters& np,
                     bool need_field, const Execution& exec = {})
{
  Problem p = read_mesh(tm, np, exec);
  if(need_field)
    read_field(tm, s, np, p, exec);
  return p;
}

// `np` with guidance(g) added (which then wins over a guidance that `np` gives), whatever the
// type of `np`: a chain begun with CGAL::parameters has no member guidance().
template <typename NamedParameters>
Named_parameters<Guidance, internal_np::guidance_t, NamedParameters>
with_guidance(const NamedParameters& np, Guidance g)
{
  return Named_parameters<Guidance, internal_np::guidance_t, NamedParameters>(g, np);
}

// The shares of `p` on the trial's normals `normals` (planar_share; where it reaches
// planar_share_threshold, curved_share, and where it reaches sparse_creases_from_share,
// crease_share, which only decide there).
inline void measure_shares(Problem& p, const std::vector<Vec3>& normals)
{
  const double tolerance = planar_tolerance(p.noise.level);
  p.planar_share =
    planar_share(normals, p.field.areas, p.mesh.in_region, planar_planes, tolerance);
  if(p.planar_share >= planar_share_threshold)
    p.curved_share = curved_share(p.mesh, normals, p.field.areas, p.mesh.in_region, tolerance);
  if(p.planar_share >= sparse_creases_from_share)
    p.crease_share = crease_share(p.mesh, normals, p.field.areas, p.mesh.in_region);
}

// The share of the faces of m (of its region, if it has one) that are folded at its positions
// (count_folded_faces' test); 0 for a mesh without faces.
inline double folded_share(const Flat_mesh& m, const Execution& exec)
{
  std::vector<Vec3> area;
  const std::vector<char> folded = folded_faces_at(m, m.points, area, exec);
  std::size_t count = 0, total = 0;
  for(std::size_t f = 0; f < folded.size(); ++f)
    if(m.in_region.empty() || m.in_region[f])
    {
      ++total;
      count += folded[f] != 0;
    }
  return total > 0 ? double(count) / double(total) : 0.0;
}

// Guidance::automatic (the default) resolved for `tm`: in the local scheme, Guidance::patch if
// the noise level of the input is at least guided_any_from, or at least guided_from_noise_level
// unless the number of iterations is automatic and the input has few folded faces
// (guided_plain_folded_below) and a planar share under guided_plain_planar_below in the plain
// filter's trial; below guided_from_noise_level, where the number of iterations is automatic, if
// the trial finds the input piecewise planar (planar_share_threshold, and no curved parts:
// curved_share_below); else Guidance::none; the
// global scheme, or a guidance_normal_map, gives Guidance::none (the field, if any, is read by
// read_settings). Another value is returned as given. Where the choice measured the noise
// level, `read` receives the mesh it read, with the level, for read_field.
template <typename TriangleMesh, typename NamedParameters>
Guidance resolve_guidance(const TriangleMesh& tm, const NamedParameters& np, const Execution& exec,
                          std::optional<Problem>& read)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  const Guidance g = choose_parameter(get_parameter(np, internal_np::guidance), Guidance::automatic);
  constexpr bool field_given = !is_default_parameter<NamedParameters, internal_np::guidance_normal_t>::value;
  if(g != Guidance::automatic)
    return g;
  if(field_given || choose_parameter(get_parameter(np, internal_np::scheme), Scheme::local) != Scheme::local)
    return Guidance::none;
  read = read_mesh(tm, np, exec);
  Problem& p = *read;
  p.noise = estimate_noise(p.mesh, exec);
  const double nu = p.noise.level;
  const bool strong = nu >= guided_from_noise_level;
  const bool k_given = given_value<double>(get_parameter(np, CGAL::internal_np::number_of_iterations)).has_value();
  if(strong && (k_given || nu >= guided_any_from))
    return Guidance::patch;
  if(k_given)
    return Guidance::none;
  if(strong)
  {
    p.folded_share = folded_share(p.mesh, exec);
    if(!(p.folded_share < guided_plain_folded_below))
      return Guidance::patch;
  }
  // the trial: the plain filter's first iterations (filter_decay), which its run goes on from
  const auto plain = with_guidance(np, Guidance::none);
  read_field(tm, read_settings(plain), plain, p, exec);
  p.trial = filter_decay(p.field, p.mesh.in_region, p.sigma_s, p.sigma_c, exec);
  measure_shares(p, p.trial->last);
  // strong noise along the normals: the plain filter on an organic shape; weaker noise: the
  // guided method on a piecewise planar one
  const bool guided = strong ? !(p.planar_share < guided_plain_planar_below)
                             : p.planar_share >= planar_share_threshold &&
                                 p.curved_share < curved_share_below;
  if(!guided)
    return Guidance::none;
  // the guided method's field is read afresh; the mesh and the noise estimate stay
  p.piecewise_planar = !strong;
  p.decay = p.trial->decay;
  p.field = Normal_field{};
  p.trial.reset();
  return Guidance::patch;
}

// The amount of smoothing, where the caller did not give it, from the noise level nu of the
// input (estimate_noise, measured once: the level nu, the tail tau and the share of isolated
// outliers i) and the caller's strength s (read_problem has chosen sigma_s already):
// - plain filter, Scheme I: K = the ladder value nearest to s * 34 nu^1.2 tau^(2 min(1, i / 0.06)),
//   times the filter's decay's factor at nu < 0.11 (automatic_normal_iterations), and on a mostly
//   planar input (mostly_planar_share, decided here from the trial's planar share) times
//   mostly_planar_factor(nu), at sigma_s mostly_planar_sigma_s; and where the trial found few
//   sharp edges for the resolution, times sparse_creases_factor(crease share), with
//   sparse_creases_vertex_iterations vertex iterations from sparse_creases_vertex_from on;
// - plain filter, Scheme II: lambda = 0.0003 / (s nu^2), within [0.0003, 0.1];
// - patch guidance, Scheme I: K = the ladder value nearest to s * max(3, 30 (nu / 0.28)^2); on
//   a piecewise planar input (resolve_guidance), planar_rounds * s;
// - a guidance field given by the caller: K = 30 s rounds (at least 1);
// - guided, Scheme II: lambda = 0.01 / s.
// Fitted with the benchmark suite (doc/results.md, "Automatic parameters").
inline void resolve_automatic(Problem& p, Settings& s, const Execution& exec)
{
  const bool local = s.scheme == Scheme::local;
  const bool plain = s.guide == Guide_kind::normals;
  const bool patch = s.guide == Guide_kind::patch;
  const bool need_nu = (plain && (local ? !s.iterations_given : !s.lambda_given)) ||
                       (patch && local && !s.iterations_given);
  if(need_nu && p.noise.level < 0)
    p.noise = estimate_noise(p.mesh, exec);
  if(plain && local)
  {
    if(!s.iterations_given)
    {
      // the trial of the automatic guidance, if it ran, else the same iterations here where K
      // needs the decay or sigma_s is automatic below guided_from_noise_level (for the shares)
      const bool sigma_automatic = !(s.sigma_s > 0);
      Filter_decay d;
      if(p.trial)
        d = std::move(*p.trial);
      else if(decay_weight(p.noise.level) > 0 ||
              (sigma_automatic && p.noise.level < guided_from_noise_level))
      {
        d = filter_decay(p.field, p.mesh.in_region, p.sigma_s, p.sigma_c, exec);
        if(sigma_automatic)
          measure_shares(p, d.last);
      }
      p.trial.reset();
      p.decay = d.decay;
      s.normal_iterations = automatic_normal_iterations(p.noise, s.strength, p.decay);
      // a mostly planar input: the narrower range, with more iterations; the trial ran at the
      // automatic sigma_s, so the run starts afresh
      p.mostly_planar = sigma_automatic && p.planar_share >= mostly_planar_share &&
                        p.noise.isolated < mostly_planar_isolated;
      if(p.mostly_planar)
      {
        p.sigma_s = mostly_planar_sigma_s;
        s.normal_iterations = nearest_on_ladder(double(s.normal_iterations) *
                                                mostly_planar_factor(p.noise.level));
      }
      // sharp edges few for the resolution: more iterations (the crease share is measured only
      // where the planar share reaches sparse_creases_from_share); like the mostly planar
      // choice, only where sigma_s is automatic too, so that Guidance::none chooses the same
      const double creases =
        sigma_automatic && p.crease_share >= 0 && p.field.spacing.empty() &&
            p.noise.level >= sparse_creases_from_noise
          ? sparse_creases_factor(p.crease_share)
          : 1.0;
      p.sparse_creases = creases > 1.0;
      if(p.sparse_creases)
      {
        s.normal_iterations = nearest_on_ladder(double(s.normal_iterations) * creases);
        if(!s.vertex_iterations_given && sparse_creases_take_vertex_iterations(p.crease_share))
          s.vertex_iterations = sparse_creases_vertex_iterations;
      }
      if(s.recompute_weights && !s.interleave && !p.mostly_planar)
      {
        p.filtered = d.normals_after(s.normal_iterations, exec);
        p.filtered_iterations = p.filtered.empty() ? 0 : s.normal_iterations;
        if(p.filtered.empty() && s.normal_iterations > filter_decay_iteration)
          p.resume = std::move(d.state);
      }
    }
  }
  else if(plain)
  {
    if(!s.lambda_given)
      s.lambda = automatic_lambda(p.noise.level, s.strength);
  }
  else if(local)
  {
    if(!s.iterations_given)
      s.normal_iterations =
        patch ? (s.planar ? std::max(1u, unsigned(std::lround(planar_rounds * s.strength)))
                          : automatic_guided_rounds(p.noise.level, s.strength))
              : std::max(1u, unsigned(std::lround(guided_normal_iterations * s.strength)));
  }
  else if(!s.lambda_given)
    s.lambda = std::min(1.0, default_lambda / s.strength);
}

// The settings of `np` (its guidance resolved: resolve_guidance, with_guidance) and the problem
// they ask for, with the automatic choices made: what denoise_mesh runs and
// automatic_parameters reports, read the same way for both. `read`, if set, is the mesh that
// resolve_guidance read.
template <typename TriangleMesh, typename NamedParameters>
std::pair<Settings, Problem> read_resolved(const TriangleMesh& tm, const NamedParameters& np,
                                           const Execution& exec, std::optional<Problem> read)
{
  Settings s = read_settings(np, read && read->piecewise_planar);
  Problem p = read ? std::move(*read) : read_mesh(tm, np, exec);
  if(!p.trial) // resolve_guidance's trial read the plain filter's, with these settings
    read_field(tm, s, np, p, exec);
  resolve_automatic(p, s, exec);
  return {std::move(s), std::move(p)};
}

// A result that is not finite is refused before anything is written back, so that the caller's
// mesh and maps are left as they were. Only an input whose coordinates lie near the end of the
// double range brings it about, where the squared distances between centroids overflow (a grid of
// unit faces with one vertex lifted to 1.7e308; at 1e300 the result is finite: test
// a_vertex_far_out_stays_finite).
inline void require_finite(const std::vector<Vec3>& v, const char* what)
{
  for(const Vec3& a : v)
    if(!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(a.z))
      throw std::invalid_argument(std::string("Mesh_denoising: the ") + what +
                                  " overflowed: the mesh's coordinates are too large for double "
                                  "arithmetic; nothing was written");
}

// The bridge back: `normals`, `x` are in the order of `m`, the source's maps in its own.
template <typename TriangleMesh, typename FaceIndexMap, typename FaceNormalMap>
void write_face_normals(const TriangleMesh& tm, FaceIndexMap fim, const Flat_mesh& m,
                        const std::vector<Vec3>& normals, FaceNormalMap face_normals)
{
  require_finite(normals, "filtered normals");
  using Vector = typename boost::property_traits<FaceNormalMap>::value_type;
  for(auto f : faces(tm))
  {
    const Vec3& n = normals[m.face(get(fim, f))];
    put(face_normals, f, Vector(n.x, n.y, n.z));
  }
}

template <typename TriangleMesh, typename NamedParameters>
void write_points(TriangleMesh& tm, const Flat_mesh& m, const std::vector<Vec3>& x,
                  const NamedParameters& np)
{
  require_finite(x, "vertex positions");
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_property_map(CGAL::vertex_point, tm));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  using Point = typename boost::property_traits<std::remove_const_t<decltype(vpm)>>::value_type;
  for(auto v : vertices(tm))
  {
    const Vec3& p = x[m.vertex(get(vim, v))];
    put(vpm, v, Point(p.x, p.y, p.z));
  }
}

template <typename TriangleMesh, typename FaceNormalMap, typename NamedParameters>
void read_face_normals(const TriangleMesh& tm, FaceNormalMap face_normals,
                       const NamedParameters& np, const Flat_mesh& m, std::vector<Vec3>& normals)
{
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  normals.resize(num_faces(tm));
  for(auto f : faces(tm))
  {
    const auto& n = get(face_normals, f);
    Vec3 v{CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z())};
    if(!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
      throw std::invalid_argument("Mesh_denoising: a face normal is NaN or infinite");
    normals[m.face(get(fim, f))] = v;
  }
}

} // namespace internal
} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_INTERNAL_SETUP_H
