// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The command-line tool's writer of ASCII OFF and OBJ files (not installed).

#ifndef MESH_DENOISING_CLI_WRITE_OUTPUT_H
#define MESH_DENOISING_CLI_WRITE_OUTPUT_H

#include <CGAL/IO/Color.h>
#include <CGAL/Surface_mesh.h>

#include <charconv>
#include <cstddef>
#include <ostream>
#include <string>
#include <system_error>
#include <vector>

namespace mesh_denoising_cli {

// Writes `mesh` as ASCII OFF (`obj` false) or OBJ. Each coordinate is the shortest decimal that
// reads back as the same double (std::to_chars), so the file holds the positions exactly; CGAL's
// writers print 17 significant digits through iostreams, several times slower (on nefertiti-100k,
// 0.18 s for OFF). In OFF, a face colour map "f:color" (the tool's --mark-folded) is written
// after each face's indices, as red, green and blue from 0 to 255. The vertices are numbered in
// the mesh's order. Returns false if the stream fails.
template <typename Point>
bool write_ascii(std::ostream& os, const CGAL::Surface_mesh<Point>& mesh, bool obj)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  std::vector<std::size_t> id(mesh.num_vertices(), 0); // by index, removed vertices included
  std::size_t next = 0;
  for(typename Mesh::Vertex_index v : mesh.vertices())
    id[std::size_t(v)] = next++;
  const auto colours = mesh.template property_map<typename Mesh::Face_index, CGAL::IO::Color>("f:color");
  const bool coloured = !obj && colours.second;

  std::string out;
  constexpr std::size_t chunk = std::size_t(1) << 20; // written to the stream past this size
  out.reserve(chunk + 256);
  char buffer[64];
  auto put = [&](auto value) {
    const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, r.ptr);
  };
  auto flush_if_full = [&]() {
    if(out.size() >= chunk)
    {
      os.write(out.data(), std::streamsize(out.size()));
      out.clear();
    }
    return bool(os);
  };
  if(obj)
    out += "# " + std::to_string(mesh.number_of_vertices()) + " vertices, " +
           std::to_string(mesh.number_of_faces()) + " faces\n";
  else
  {
    out += "OFF\n";
    put(mesh.number_of_vertices());
    out += ' ';
    put(mesh.number_of_faces());
    out += " 0\n";
  }
  for(typename Mesh::Vertex_index v : mesh.vertices())
  {
    const Point& p = mesh.point(v);
    if(obj)
      out += "v ";
    put(CGAL::to_double(p.x()));
    out += ' ';
    put(CGAL::to_double(p.y()));
    out += ' ';
    put(CGAL::to_double(p.z()));
    out += '\n';
    if(!flush_if_full())
      return false;
  }
  for(typename Mesh::Face_index f : mesh.faces())
  {
    if(obj)
      out += 'f';
    else
      put(mesh.degree(f));
    for(typename Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      out += ' ';
      put(id[std::size_t(v)] + (obj ? 1 : 0));
    }
    if(coloured)
    {
      const CGAL::IO::Color& c = colours.first[f];
      for(int k = 0; k < 3; ++k)
      {
        out += ' ';
        put(int(c[k]));
      }
    }
    out += '\n';
    if(!flush_if_full())
      return false;
  }
  os.write(out.data(), std::streamsize(out.size()));
  return bool(os);
}

} // namespace mesh_denoising_cli

#endif // MESH_DENOISING_CLI_WRITE_OUTPUT_H
