// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What the fold-over repair does to a denoising, beyond E_v: the defaults run with and without
// the repair on one noisy mesh, and for each output
//   - E_v / mel (the distance at the vertices, Ground_truth::vertex_error);
//   - the face-sampled distance / mel: the area-weighted RMS distance to the ground truth of four
//     points per face (the centroid and the three points halfway between it and a corner);
//   - where the noisy mesh has the clean one's vertices in the same order (a generated case), the
//     RMS offset of the vertices from their clean positions, across the clean surface (along the
//     clean vertex normal) and along it, in mean edge lengths.
//
//   repair_effect --clean CLEAN (--noisy NOISY | --noise KIND --level L --seed S)
//                 [--scheme local|global] [--guided] [--true-normals]
//
// --true-normals (generated noise only): instead of the defaults, the vertex update alone (10
// iterations) with the clean mesh's own face normals as targets, with and without the repair:
// what the repair does where the targets are exact.
//
// With --level 0 the clean mesh itself is denoised: what the repair does to an input without
// noise. doc/reference.md ("Bounded by the noise") quotes it.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>

#include <CGAL/Mesh_denoising/denoise_mesh.h>
#include <CGAL/Mesh_denoising/update_vertex_positions.h>
#include <CGAL/Mesh_denoising/metrics.h>

#include "noise_kinds.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace MD = CGAL::Mesh_denoising;
namespace PMP = CGAL::Polygon_mesh_processing;

Mesh read(const std::string& file)
{
  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(file, m) || num_faces(m) == 0)
    throw std::runtime_error("repair_effect: cannot read a triangle mesh from " + file);
  return m;
}

// The area-weighted RMS distance from four points per face of `m` to the surface of `truth`.
double face_sampled_distance(const Mesh& m, const Mesh& truth)
{
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>> tree(faces(truth).first, faces(truth).second, truth);
  tree.accelerate_distance_queries();
  double sum = 0, area = 0;
  for(auto f : faces(m))
  {
    const auto h = halfedge(f, m);
    const Point p[3] = {m.point(source(h, m)), m.point(target(h, m)), m.point(target(next(h, m), m))};
    const double a = std::sqrt(CGAL::squared_area(p[0], p[1], p[2]));
    const Point c = CGAL::centroid(p[0], p[1], p[2]);
    sum += a * CGAL::to_double(tree.squared_distance(c));
    for(const Point& q : p)
      sum += a * CGAL::to_double(tree.squared_distance(CGAL::midpoint(c, q)));
    area += 4 * a;
  }
  return area > 0 ? std::sqrt(sum / area) : 0.0;
}

// The RMS offsets of m's vertices from those of `clean`, across and along the clean surface.
std::pair<double, double> offsets(const Mesh& m, const Mesh& clean)
{
  double across = 0, along = 0;
  std::size_t n = 0;
  for(auto v : vertices(clean))
  {
    if(is_isolated(v, clean))
      continue;
    const auto d = m.point(v) - clean.point(v);
    const double dn = d * PMP::compute_vertex_normal(v, clean);
    across += dn * dn;
    along += std::max(0.0, d.squared_length() - dn * dn);
    ++n;
  }
  return n > 0 ? std::make_pair(std::sqrt(across / double(n)), std::sqrt(along / double(n)))
               : std::make_pair(0.0, 0.0);
}

} // namespace

int main(int argc, char** argv)
{
  try
  {
    std::string clean_file, noisy_file, kind, scheme = "local";
    double level = -1;
    unsigned long seed = 1;
    bool guided = false, true_normals = false;
    for(int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if(i + 1 >= argc)
          throw std::runtime_error("repair_effect: " + a + " needs a value");
        return argv[++i];
      };
      if(a == "--clean") clean_file = next();
      else if(a == "--noisy") noisy_file = next();
      else if(a == "--noise") kind = next();
      else if(a == "--level") level = std::stod(next());
      else if(a == "--seed") seed = std::stoul(next());
      else if(a == "--scheme") scheme = next();
      else if(a == "--guided") guided = true;
      else if(a == "--true-normals") true_normals = true;
      else throw std::runtime_error("repair_effect: unknown option " + a);
    }
    if(clean_file.empty() || (noisy_file.empty() == kind.empty()) || (!kind.empty() && !(level >= 0)) ||
       (scheme != "local" && scheme != "global") || (true_normals && !noisy_file.empty()))
      throw std::runtime_error("usage: repair_effect --clean CLEAN (--noisy NOISY | --noise gaussian|impulsive|normal|mixed "
                               "--level L --seed S) [--scheme local|global] [--guided] [--true-normals]");
    const Mesh clean = read(clean_file);
    Mesh noisy = clean;
    if(!noisy_file.empty())
      noisy = read(noisy_file);
    else if(level > 0)
      add_benchmark_noise(noisy, kind, level, seed); // as the accuracy benchmark draws it
    const double mel = MD::mean_edge_length(clean);
    const bool same = noisy_file.empty(); // the clean mesh's vertices, in its order
    const MD::Ground_truth<Kernel, Mesh> truth(clean);
    std::printf("%-10s %10s %14s %16s\n", "repair", "E_v/mel", "face-sampled", same ? "offset across/along" : "");
    double ev[2], fs[2];
    for(int repair = 1; repair >= 0; --repair)
    {
      Mesh m = noisy;
      auto np = MD::parameters::repair_fold_overs(repair == 1)
                  .scheme(scheme == "global" ? MD::Scheme::global : MD::Scheme::local);
      bool done = false;
      if(true_normals)
      {
        // the same faces in the same order: the clean mesh's normals are the targets
        auto targets = m.add_property_map<Mesh::Face_index, Kernel::Vector_3>("f:targets").first;
        PMP::compute_face_normals(clean, targets);
        done = MD::update_vertex_positions(m, targets,
                                           MD::parameters::repair_fold_overs(repair == 1).number_of_vertex_iterations(10));
      }
      else
        done = guided ? MD::denoise_mesh(m, np.guidance(MD::Guidance::patch)) : MD::denoise_mesh(m, np);
      if(!done)
        throw std::runtime_error("repair_effect: the denoising did not finish");
      ev[repair] = truth.vertex_error(m) / mel;
      fs[repair] = face_sampled_distance(m, clean) / mel;
      std::printf("%-10s %10.5f %14.5f", repair ? "with" : "without", ev[repair], fs[repair]);
      if(same)
      {
        const auto o = offsets(m, clean);
        std::printf(" %9.4f / %.4f", o.first / mel, o.second / mel);
      }
      std::printf("\n");
    }
    if(same && level > 0)
    {
      const auto o = offsets(noisy, clean);
      std::printf("%-10s %10s %14s %9.4f / %.4f\n", "input", "", "", o.first / mel, o.second / mel);
    }
    std::printf("ratio      %10.4f %14.4f\n", ev[1] / ev[0], fs[1] / fs[0]);
    return 0;
  }
  catch(const std::exception& e)
  {
    std::cerr << e.what() << std::endl;
    return 1;
  }
}
