// The command-line tool's input path: read a mesh file as a polygon soup, check it, repair what
// can be repaired without guessing, and build a triangle Surface_mesh. Every repair is counted, so
// that the tool can say what it did; everything else is a std::invalid_argument with a one-line
// message. Shared by the tool, its tests and its fuzz target.

#ifndef MESH_DENOISING_CLI_READ_INPUT_H
#define MESH_DENOISING_CLI_READ_INPUT_H

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <istream>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mesh_denoising_cli {

enum class Format { off, obj, ply, stl };

// The format named by a file name's extension, case-insensitively.
inline std::optional<Format> format_of(const std::string& file_name)
{
  const std::size_t dot = file_name.find_last_of('.');
  if(dot == std::string::npos || file_name.find('/', dot) != std::string::npos)
    return std::nullopt;
  std::string e = file_name.substr(dot + 1);
  for(char& c : e)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  if(e == "off") return Format::off;
  if(e == "obj") return Format::obj;
  if(e == "ply") return Format::ply;
  if(e == "stl") return Format::stl;
  return std::nullopt;
}

// What the reader found and what it changed.
struct Read_report
{
  std::size_t points = 0;               // vertices in the file
  std::size_t polygons = 0;             // faces in the file
  std::size_t merged_points = 0;        // vertices at the same position as another, merged
  std::size_t dropped_polygons = 0;     // faces with fewer than 3 distinct vertices, dropped
  std::size_t duplicate_polygons = 0;   // triangles on the same vertices as another, dropped
  std::size_t split_points = 0;         // copies made to split non-manifold vertices and edges
  std::size_t reversed_faces = 0;       // triangles turned to agree with their component
  std::size_t isolated_points = 0;      // vertices of no face (kept; they do not move)
  std::size_t triangulated_polygons = 0;// faces with more than 3 vertices, triangulated
  std::size_t triangles = 0;            // faces of the mesh built
  // One line per repair, naming the vertices and faces by their 0-based index in the file (only
  // if read_triangle_mesh was asked for them).
  std::vector<std::string> details;

  // One line per change, for the tool to print.
  std::vector<std::string> notes() const
  {
    std::vector<std::string> n;
    auto add = [&](std::size_t k, const std::string& what) {
      if(k > 0)
        n.push_back(std::to_string(k) + " " + what);
    };
    add(merged_points, "vertices at the position of another vertex were merged with it");
    add(dropped_polygons, "faces with fewer than 3 distinct vertices were dropped");
    add(duplicate_polygons, "triangles on the vertices of another triangle were dropped");
    add(split_points, "vertex copies were made to split non-manifold vertices or edges");
    add(reversed_faces, "triangles were reversed to agree with the orientation of their component");
    add(isolated_points, "vertices belong to no face (kept, not moved)");
    add(triangulated_polygons, "polygons with more than 3 vertices were triangulated");
    return n;
  }
};

namespace internal {

// The first word of an OFF file: OFF, with up to three letters before it (COFF, NOFF, STOFF, ...).
inline bool is_off_keyword(const std::string& word)
{
  return word.size() >= 3 && word.size() <= 6 && word.compare(word.size() - 3, 3, "OFF") == 0;
}

// A binary STL file is 84 bytes of header and triangle count, then 50 bytes per triangle.
inline bool is_binary_stl_size(std::uint32_t count, std::streamoff size)
{
  return size == 84 + 50 * std::streamoff(count);
}

// The bytes of `is` from where it stands to the end of a file of `size` bytes, read at once for
// the checks below; empty where the position is not inside the file.
inline std::string rest_of_stream(std::istream& is, std::streamoff size)
{
  const std::streamoff offset = is.tellg();
  if(offset < 0 || offset > size)
    return std::string();
  std::string rest(std::size_t(size - offset), '\0');
  is.read(&rest[0], std::streamsize(rest.size()));
  rest.resize(std::size_t(is.gcount()));
  return rest;
}

// The body of a binary OFF file, after its "OFF BINARY" line (the form CGAL writes): big-endian
// 32-bit integers nv, nf, ne, nv vertices of three 32-bit floats, then per face its number of
// vertices, their indices and a number of colour components followed by that many floats.
// CGAL's reader trusts the counts: it allocates a face at the size the file gives before reading
// an index, so that one corrupt count asks for gigabytes. Here every count is checked against
// what the rest of the file holds first.
template <typename Point, typename Polygon>
bool read_binary_off_body(std::istream& is, std::streamoff size, const std::string& name,
                          std::vector<Point>& points, std::vector<Polygon>& polygons)
{
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument("cannot read " + name + ": not a valid binary OFF file, or truncated (" +
                                why + ")");
  };
  const std::string body = rest_of_stream(is, size);
  std::size_t at = 0;
  auto left = [&] { return body.size() - at; }; // bytes
  auto word = [&]() { // the next big-endian 32-bit word
    if(left() < 4)
      fail("it ends early");
    std::uint32_t v = 0;
    for(int k = 0; k < 4; ++k)
      v = (v << 8) | static_cast<unsigned char>(body[at++]);
    return v;
  };
  // `what` names the count, only if it is refused (it is called per face)
  auto count = [&](auto&& what, std::size_t bytes_each) {
    const std::int32_t n = static_cast<std::int32_t>(word());
    if(n < 0 || std::uint64_t(n) * bytes_each > left())
      fail(std::string(what()) + ": " + std::to_string(n) + ", more than the rest of the file holds");
    return std::size_t(n);
  };
  auto real = [&]() {
    const std::uint32_t bits = word();
    float x;
    std::memcpy(&x, &bits, 4);
    return double(x);
  };
  const std::size_t nv = count([] { return "the number of vertices"; }, 12);
  const std::size_t nf = count([] { return "the number of faces"; }, 0);
  word(); // the number of edges, unused
  if(nv * 12 + nf * 8 > left())
    fail("its header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
         " faces, more than the file can hold");
  points.reserve(nv);
  for(std::size_t i = 0; i < nv; ++i)
  {
    const double x = real(), y = real(), z = real();
    if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      fail("vertex " + std::to_string(i) + " has a coordinate that is not a finite number");
    points.emplace_back(x, y, z);
  }
  polygons.reserve(nf);
  for(std::size_t f = 0; f < nf; ++f)
  {
    Polygon p(count([f] { return "the number of vertices of face " + std::to_string(f); }, 4));
    for(auto& v : p)
    {
      v = word();
      if(v >= nv)
        fail("face " + std::to_string(f) + " has a vertex index that is not one of the " +
             std::to_string(nv) + " vertices");
    }
    at += 4 * count([f] { return "the number of colour components of face " + std::to_string(f); }, 4);
    polygons.push_back(std::move(p));
  }
  return true;
}

// Reads an ASCII OFF file (OFF, COFF, NOFF, ... : extra values on a line, such as colours, are
// skipped), or a plain binary one (read_binary_off_body); throws on anything that is not a valid
// OFF file. CGAL's scanner is not used for text: it converts out-of-range indices from double to
// integer, which is undefined behaviour.
template <typename Point, typename Polygon>
bool read_off(std::istream& is, std::streamoff size, const std::string& name,
              std::vector<Point>& points, std::vector<Polygon>& polygons)
{
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument("cannot read " + name + ": not a valid OFF file, or truncated (" +
                                why + ")");
  };
  std::string line;
  std::size_t line_number = 0;
  std::vector<std::string> words;
  // the next line with something on it, comments removed, split into words
  auto next_line = [&]() {
    while(std::getline(is, line))
    {
      ++line_number;
      const std::size_t hash = line.find('#');
      if(hash != std::string::npos)
        line.erase(hash);
      std::istringstream in(line);
      words.clear();
      for(std::string w; in >> w;)
        words.push_back(w);
      if(!words.empty())
        return true;
    }
    return false;
  };
  auto number = [&](const std::string& w, double& v) {
    char* end = nullptr;
    v = std::strtod(w.c_str(), &end);
    return !w.empty() && *end == '\0';
  };
  auto whole = [&](const std::string& w, std::size_t& v) {
    if(w.empty() || w.size() > 18 || !std::all_of(w.begin(), w.end(), [](char c) {
         return c >= '0' && c <= '9';
       }))
      return false;
    v = static_cast<std::size_t>(std::stoull(w));
    return true;
  };

  if(!next_line())
    fail("no header");
  const std::string magic = words[0];
  if(!is_off_keyword(magic))
    fail("it does not start with OFF");
  std::size_t first = 1;
  if(words.size() > 1 && words[1] == "BINARY")
  {
    if(magic != "OFF")
      fail("of the binary OFF files only plain 'OFF BINARY' is read, not '" + magic + " BINARY'");
    return read_binary_off_body(is, size, name, points, polygons);
  }
  if(magic[0] == 'n' || magic.find('4') != std::string::npos)
    fail("only 3D OFF files are read");
  if(words.size() == 1)
  {
    if(!next_line())
      fail("no counts");
    first = 0;
  }
  std::size_t nv = 0, nf = 0;
  if(words.size() < first + 2 || !whole(words[first], nv) || !whole(words[first + 1], nf))
    fail("bad counts on line " + std::to_string(line_number));
  // a vertex takes at least "0 0 0\n", a face at least "3 0 0 0\n"
  if(6.0 * double(nv) + 8.0 * double(nf) > double(size) + 64.0)
    fail("its header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
         " faces, more than the file can hold");
  points.reserve(nv);
  for(std::size_t i = 0; i < nv; ++i)
  {
    double c[3];
    if(!next_line() || words.size() < 3 || !number(words[0], c[0]) || !number(words[1], c[1]) ||
       !number(words[2], c[2]))
      fail("vertex " + std::to_string(i) + " on line " + std::to_string(line_number));
    points.emplace_back(c[0], c[1], c[2]);
  }
  polygons.reserve(nf);
  for(std::size_t f = 0; f < nf; ++f)
  {
    std::size_t n = 0;
    if(!next_line() || !whole(words[0], n) || words.size() < n + 1)
      fail("face " + std::to_string(f) + " on line " + std::to_string(line_number));
    Polygon p(n);
    for(std::size_t k = 0; k < n; ++k)
      if(!whole(words[k + 1], p[k]) || p[k] >= nv)
        fail("face " + std::to_string(f) + " on line " + std::to_string(line_number) +
             " has a vertex index that is not one of the " + std::to_string(nv) + " vertices");
    polygons.push_back(std::move(p));
  }
  return true;
}

// An OBJ file, as CGAL::IO::read_OBJ reads it: "v x y z" lines (what follows the third number
// is ignored), "f" lines of 1-based vertex indices (negative ones count back from the last vertex
// read; "i/t/n" keeps i), comments and the statements CGAL accepts without reading them; any
// other statement, a vertex line without three numbers, or a face index outside the vertices
// makes the file invalid (false). CGAL's reader parses through iostreams: 0.22 s of the 0.33 s
// the whole checked read took on nefertiti-100k. This one reads the file at once and parses with
// std::from_chars; it also accepts tabs between a face's indices, and coordinates such as "inf"
// that the checks after it reject by name.
template <typename Point, typename Polygon>
bool read_obj(std::istream& is, std::streamoff size, std::vector<Point>& points,
              std::vector<Polygon>& polygons)
{
  const std::string text = rest_of_stream(is, size);
  const char* at = text.data();
  const char* const end = text.data() + text.size();
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
  static const char* const ignored[] = {
    "vt", "vn", "vp", "bevel", "lod", "ctech", "c_interp", "usemap", "usemtl", "stech", "d_interp",
    "mtllib", "shadow_obj", "trace_obj", "o", "g", "s", "p", "cstype", "deg", "step", "bmat", "con",
    "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "surf_1", "q0_1", "q1_1",
    "curv2d_1", "surf_2", "q0_2", "q1_2", "curv2d_2", "bsp", "bzp", "cdc", "cdp", "res"};
  long long lowest = 1, highest = -1; // the face indices met, as CGAL checks them
  while(at < end)
  {
    const char* line_end = static_cast<const char*>(std::memchr(at, '\n', std::size_t(end - at)));
    if(!line_end)
      line_end = end;
    const char* c = at;
    at = line_end + (line_end < end ? 1 : 0);
    auto skip_blanks = [&]() {
      while(c < line_end && blank(*c))
        ++c;
    };
    skip_blanks();
    if(c == line_end)
      continue;
    const char* word_end = c;
    while(word_end < line_end && !blank(*word_end))
      ++word_end;
    const std::string word(c, word_end);
    c = word_end;
    if(word == "v")
    {
      double v[3];
      for(double& x : v)
      {
        skip_blanks();
        if(c < line_end && *c == '+' && c + 1 < line_end && *(c + 1) != '-' && *(c + 1) != '+')
          ++c; // from_chars takes no plus sign
        const std::from_chars_result r = std::from_chars(c, line_end, x);
        if(r.ec != std::errc())
          return false;
        c = r.ptr;
      }
      points.emplace_back(v[0], v[1], v[2]);
    }
    else if(word == "f")
    {
      polygons.emplace_back();
      for(;;)
      {
        skip_blanks();
        if(c < line_end && *c == '+' && c + 1 < line_end && *(c + 1) >= '0' && *(c + 1) <= '9')
          ++c;
        int i = 0;
        const std::from_chars_result r = std::from_chars(c, line_end, i);
        if(r.ec != std::errc())
          break;
        c = r.ptr;
        const long long n = static_cast<long long>(points.size());
        if(i < 1)
        {
          // relative to the vertices read so far; 0 and what lies before the first vertex end
          // up outside the vertices, which the checks after reading report
          polygons.back().push_back(std::size_t(n + i));
          lowest = std::min<long long>(lowest, i);
        }
        else
        {
          polygons.back().push_back(std::size_t(i - 1));
          highest = std::max<long long>(highest, i - 1);
        }
        while(c < line_end && !blank(*c)) // "i/t/n": the rest of the item
          ++c;
      }
    }
    else if(word[0] == '#' ||
            std::find_if(std::begin(ignored), std::end(ignored),
                         [&](const char* w) { return word == w; }) != std::end(ignored))
      continue;
    else
      return false;
  }
  const long long n = static_cast<long long>(points.size());
  return !points.empty() && !polygons.empty() && highest <= n && lowest >= -n;
}

namespace ply {

// A PLY property as CGAL's reader reads it: a scalar, or a list of `item` preceded by its length.
struct Type
{
  int bytes = 0;       // in a binary file
  bool real = false;   // float or double
  bool is_signed = false;
};

inline std::optional<Type> type_named(const std::string& t)
{
  static const std::pair<const char*, Type> types[] = {
      {"char", {1, false, true}},    {"uchar", {1, false, false}},  {"short", {2, false, true}},
      {"ushort", {2, false, false}}, {"int", {4, false, true}},     {"uint", {4, false, false}},
      {"float", {4, true, true}},    {"double", {8, true, true}},   {"int8", {1, false, true}},
      {"uint8", {1, false, false}},  {"int16", {2, false, true}},   {"uint16", {2, false, false}},
      {"int32", {4, false, true}},   {"uint32", {4, false, false}}, {"float32", {4, true, true}},
      {"float64", {8, true, true}}};
  for(const auto& [name, type] : types)
    if(t == name)
      return type;
  return std::nullopt;
}

struct Property
{
  std::string name;
  bool list = false;
  Type count, item; // `count` only for a list
};

struct Element
{
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

// The largest value a list length of type `t` can have.
inline std::uint64_t largest(const Type& t)
{
  return t.is_signed ? (std::uint64_t(1) << (8 * t.bytes - 1)) - 1
                     : (std::uint64_t(1) << (8 * t.bytes)) - 1;
}

// Whether `word` is a whole number (sign and digits) or, for a real type, a decimal number as
// `operator>>` reads it: what CGAL's ASCII reader would read as one value and nothing more.
inline bool is_number(const char* b, const char* e, bool real)
{
  if(b != e && (*b == '+' || *b == '-'))
    ++b;
  const char* digits = b;
  while(b != e && std::isdigit(static_cast<unsigned char>(*b)))
    ++b;
  if(!real)
    return b != digits && b == e;
  bool mantissa = b != digits;
  if(b != e && *b == '.')
  {
    const char* fraction = ++b;
    while(b != e && std::isdigit(static_cast<unsigned char>(*b)))
      ++b;
    mantissa = mantissa || b != fraction;
  }
  if(!mantissa)
    return false;
  if(b != e && (*b == 'e' || *b == 'E'))
  {
    if(++b != e && (*b == '+' || *b == '-'))
      ++b;
    const char* exponent = b;
    while(b != e && std::isdigit(static_cast<unsigned char>(*b)))
      ++b;
    if(b == exponent)
      return false;
  }
  return b == e;
}

} // namespace ply

// A PLY file is checked before CGAL's reader, which trusts it:
// - the header: a "property" line before any "element" line makes it read past an empty list; a
//   coordinate that is not a floating-point property, or an unknown type, makes it dereference
//   null;
// - the body: it allocates every list at the length the file gives, before reading the items, so
//   that one corrupt length asks for gigabytes. Each length is therefore checked against what the
//   rest of the file can hold, element by element; an ASCII value must also be one number, so that
//   the walk reads the values CGAL's reader would. A file that ends before its last element is
//   refused here too: the reader, reading a binary length past the end, would size the list by
//   whatever its buffer held.
inline void check_ply(std::istream& is, std::streamoff size, const std::string& name)
{
  const std::streampos start = is.tellg();
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument("cannot read " + name + ": not a valid PLY file (" + why + ")");
  };
  // The header as CGAL's reader parses it (PLY_reader::init): the signature, the format on the
  // second line whatever its first word, then a line per keyword, words split by spaces.
  std::string line, word;
  if(!std::getline(is, line) || !(std::istringstream(line) >> word) || word != "ply")
    fail("it does not start with 'ply'");
  std::string format, version;
  if(!std::getline(is, line) || !(std::istringstream(line) >> word >> format >> version) ||
     word != "format")
    fail("its second line is not 'format ...'");
  if(format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    fail("unknown format '" + format + "'");
  bool end = false;
  std::vector<ply::Element> elements;
  int coordinates = 0;
  while(!end && std::getline(is, line))
  {
    std::istringstream words(line);
    std::string keyword;
    if(!(words >> keyword) || keyword == "comment" || keyword == "obj_info")
      continue;
    if(keyword == "element")
    {
      // a count as `>> std::size_t` reads it whole: digits only
      ply::Element element;
      std::string count;
      std::uint64_t n = 0;
      if(!(words >> element.name >> count) || count.empty() || count.size() > 18 ||
         !std::all_of(count.begin(), count.end(), [](char c) { return c >= '0' && c <= '9'; }) ||
         (n = std::stoull(count)) > std::uint64_t(size))
        fail("bad element line '" + line + "'");
      element.count = std::size_t(n);
      elements.push_back(std::move(element));
    }
    else if(keyword == "property")
    {
      if(elements.empty())
        fail("a property before any element");
      ply::Element& element = elements.back();
      ply::Property property;
      std::string type;
      if(!(words >> type))
        fail("bad property line '" + line + "'");
      if(type == "list")
      {
        std::string count_type, item_type;
        std::optional<ply::Type> count, item;
        if(!(words >> count_type >> item_type >> property.name) ||
           !(count = ply::type_named(count_type)) || !(item = ply::type_named(item_type)) ||
           count->real)
          fail("bad property line '" + line + "'");
        property.list = true;
        property.count = *count;
        property.item = *item;
        if(element.name == "face" && property.item.real)
          fail("face indices of a floating-point type");
      }
      else
      {
        const std::optional<ply::Type> item = ply::type_named(type);
        if(!(words >> property.name) || !item)
          fail("bad property line '" + line + "'");
        property.item = *item;
        if(element.name == "vertex" &&
           (property.name == "x" || property.name == "y" || property.name == "z"))
        {
          if(!property.item.real)
            fail("vertex coordinate '" + property.name + "' of type " + type);
          ++coordinates;
        }
      }
      element.properties.push_back(property);
    }
    else if(keyword == "end_header")
      end = true;
    else
      fail("unknown header line '" + line + "'");
  }
  if(coordinates != 3)
    fail("the vertices need exactly one x, y and z");
  if(!end)
    fail("incomplete header");

  // The body, walked as the reader will read it.
  const std::string body = rest_of_stream(is, size);
  const char* p = body.data();
  const char* const e = p + body.size();
  const bool ascii = format == "ascii", big_endian = format == "binary_big_endian";
  auto where = [&](const ply::Element& element, std::size_t i, const ply::Property& property) {
    return element.name + " " + std::to_string(i) + ", property '" + property.name + "'";
  };
  // Steps over one value of `property` of item `i` of `element`; a list length is returned.
  auto value = [&](const ply::Element& element, std::size_t i, const ply::Property& property,
                   bool is_length) {
    const ply::Type& type = is_length ? property.count : property.item;
    std::uint64_t length = 0;
    if(!ascii)
    {
      if(e - p < type.bytes)
        fail(where(element, i, property) + ": the file ends there");
      if(is_length)
      {
        std::uint64_t v = 0;
        for(int k = 0; k < type.bytes; ++k)
          v |= std::uint64_t(static_cast<unsigned char>(p[big_endian ? type.bytes - 1 - k : k]))
               << (8 * k);
        if(type.is_signed && (v >> (8 * type.bytes - 1)) != 0)
          fail(where(element, i, property) + ": a negative list length");
        length = v;
      }
      p += type.bytes;
      return length;
    }
    while(p != e && std::isspace(static_cast<unsigned char>(*p)))
      ++p;
    if(p == e)
      fail(where(element, i, property) + ": the file ends there");
    const char* b = p;
    while(p != e && !std::isspace(static_cast<unsigned char>(*p)))
      ++p;
    if(!ply::is_number(b, p, type.real))
      fail(where(element, i, property) + ": '" +
           std::string(b, std::size_t(std::min<std::ptrdiff_t>(p - b, 20))) +
           "' is not a number of its type");
    if(is_length)
    {
      if(*b == '-')
        fail(where(element, i, property) + ": a negative list length");
      for(const char* c = (*b == '+') ? b + 1 : b; c != p; ++c)
        if((length = length * 10 + std::uint64_t(*c - '0')) > ply::largest(type))
          fail(where(element, i, property) + ": a list length too large for its type");
    }
    return length;
  };
  for(const ply::Element& element : elements)
    for(std::size_t i = 0; i < element.count; ++i)
      for(const ply::Property& property : element.properties)
      {
        const std::uint64_t length = value(element, i, property, property.list);
        if(!property.list)
          continue;
        // an item needs at least its bytes, or a digit and a space
        const std::uint64_t room = ascii ? std::uint64_t(e - p + 1) / 2
                                         : std::uint64_t(e - p) / std::uint64_t(property.item.bytes);
        if(length > room)
          fail(where(element, i, property) + ": a list of " + std::to_string(length) +
               " items, more than the rest of the file holds");
        for(std::uint64_t k = 0; k < length; ++k)
          value(element, i, property, false);
      }
  is.clear();
  is.seekg(start);
}

// The coordinates of a binary STL file are checked here, before the reader, which merges a NaN vertex into whatever point it happens to
// compare equal to.
inline void check_binary_stl(std::istream& is, std::streamoff size, const std::string& name)
{
  if(size < 84)
    return;
  const std::streampos start = is.tellg();
  char header[84];
  is.read(header, 84);
  std::uint32_t count = 0;
  std::memcpy(&count, header + 80, 4);
  if(is && is_binary_stl_size(count, size))
  {
    char triangle[50];
    for(std::uint32_t t = 0; t < count && is.read(triangle, 50); ++t)
      for(int k = 3; k < 12; ++k) // k < 3: the facet normal, which is not used
      {
        float x;
        std::memcpy(&x, triangle + 4 * k, 4);
        if(!std::isfinite(x))
          throw std::invalid_argument(name + ": triangle " + std::to_string(t) +
                                      " has a coordinate that is not a finite number");
      }
  }
  is.clear();
  is.seekg(start);
}

// Merges exactly coincident points, keeping the first of each as it comes in the file; returns how
// many were merged. (Sorting indices: a tree of points is several times slower on large scans.)
// `file_index` becomes the file's index of each point kept; each merge is a line of `details`,
// if not null.
template <typename Point, typename Polygon>
std::size_t merge_coincident_points(std::vector<Point>& points, std::vector<Polygon>& polygons,
                                    std::vector<std::size_t>& file_index,
                                    std::vector<std::string>* details)
{
  const std::size_t n = points.size();
  std::vector<std::size_t> order(n);
  for(std::size_t i = 0; i < n; ++i)
    order[i] = i;
  auto key = [&](std::size_t i) {
    return std::array<double, 3>{CGAL::to_double(points[i].x()), CGAL::to_double(points[i].y()),
                                 CGAL::to_double(points[i].z())};
  };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto ka = key(a), kb = key(b);
    return ka < kb || (ka == kb && a < b);
  });
  std::vector<std::size_t> representative(n);
  std::size_t merged = 0;
  for(std::size_t k = 0; k < n; ++k)
  {
    const bool same = k > 0 && key(order[k]) == key(order[k - 1]);
    representative[order[k]] = same ? representative[order[k - 1]] : order[k];
    merged += same ? 1 : 0;
  }
  file_index.resize(n);
  std::iota(file_index.begin(), file_index.end(), std::size_t(0));
  if(merged == 0)
    return 0;
  for(std::size_t i = 0; details != nullptr && i < n; ++i)
    if(representative[i] != i)
      details->push_back("vertex " + std::to_string(i) + " merged with vertex " +
                        std::to_string(representative[i]) + ", at the same position");
  std::vector<std::size_t> new_id(n, std::size_t(-1));
  std::vector<Point> kept;
  kept.reserve(n - merged);
  for(std::size_t i = 0; i < n; ++i)
    if(representative[i] == i)
    {
      new_id[i] = kept.size();
      file_index[kept.size()] = i;
      kept.push_back(points[i]);
    }
  file_index.resize(kept.size());
  for(Polygon& p : polygons)
    for(auto& v : p)
      v = new_id[representative[v]];
  points.swap(kept);
  return merged;
}

// Drops every polygon on the same vertex set as an earlier one, whatever its orientation; returns
// how many were dropped.
// on_drop(i, j): polygon i is dropped as a repeat of polygon j (indices before the drop);
// kept_from[k]: the index before the drop of the k-th polygon kept.
template <typename Polygon, typename OnDrop>
std::size_t drop_repeated_polygons(std::vector<Polygon>& polygons, const OnDrop& on_drop,
                                   std::vector<std::size_t>& kept_from)
{
  std::vector<Polygon> keys(polygons.size());
  std::vector<std::size_t> order(polygons.size());
  for(std::size_t i = 0; i < polygons.size(); ++i)
  {
    keys[i] = polygons[i];
    std::sort(keys[i].begin(), keys[i].end());
    order[i] = i;
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return keys[a] < keys[b] || (keys[a] == keys[b] && a < b);
  });
  std::vector<char> drop(polygons.size(), 0);
  std::size_t dropped = 0;
  for(std::size_t k = 1; k < order.size(); ++k)
    if(keys[order[k]] == keys[order[k - 1]])
    {
      drop[order[k]] = 1;
      ++dropped;
      on_drop(order[k], order[k - 1]); // dropped, and the one it repeats
    }
  kept_from.clear();
  std::size_t out = 0;
  for(std::size_t i = 0; i < polygons.size(); ++i)
    if(!drop[i])
    {
      if(out != i)
        polygons[out] = std::move(polygons[i]);
      kept_from.push_back(i);
      ++out;
    }
  polygons.resize(out);
  return dropped;
}

// Splits a polygon of more than 3 vertices into triangles, appended to `out`, by ear clipping in
// the plane of its Newell normal; a polygon with no ear left (self-intersecting, or degenerate)
// has its remaining part fanned. Quadratic in the polygon's size, and free of predicates that
// could fail on degenerate input.
template <typename Point, typename Polygon>
void triangulate_polygon(const std::vector<Point>& points, const Polygon& p,
                         std::vector<Polygon>& out)
{
  const std::size_t n = p.size();
  double nx = 0, ny = 0, nz = 0;
  std::vector<std::array<double, 3>> q(n);
  for(std::size_t i = 0; i < n; ++i)
    q[i] = {CGAL::to_double(points[p[i]].x()), CGAL::to_double(points[p[i]].y()),
            CGAL::to_double(points[p[i]].z())};
  for(std::size_t i = 0; i < n; ++i)
  {
    const auto& a = q[i];
    const auto& b = q[(i + 1) % n];
    nx += (a[1] - b[1]) * (a[2] + b[2]);
    ny += (a[2] - b[2]) * (a[0] + b[0]);
    nz += (a[0] - b[0]) * (a[1] + b[1]);
  }
  // an in-plane basis (u, v) with u x v along the normal
  std::array<double, 3> u{0, 0, 0};
  const double ax = std::abs(nx), ay = std::abs(ny), az = std::abs(nz);
  if(ax <= ay && ax <= az) u = {0, -nz, ny};
  else if(ay <= az) u = {-nz, 0, nx};
  else u = {-ny, nx, 0};
  const std::array<double, 3> v{ny * u[2] - nz * u[1], nz * u[0] - nx * u[2], nx * u[1] - ny * u[0]};
  std::vector<std::array<double, 2>> xy(n);
  for(std::size_t i = 0; i < n; ++i)
    xy[i] = {q[i][0] * u[0] + q[i][1] * u[1] + q[i][2] * u[2],
             q[i][0] * v[0] + q[i][1] * v[1] + q[i][2] * v[2]};
  auto turn = [&](std::size_t a, std::size_t b, std::size_t c) {
    return (xy[b][0] - xy[a][0]) * (xy[c][1] - xy[a][1]) - (xy[b][1] - xy[a][1]) * (xy[c][0] - xy[a][0]);
  };
  std::vector<std::size_t> left(n);
  for(std::size_t i = 0; i < n; ++i)
    left[i] = i;
  while(left.size() > 3)
  {
    const std::size_t m = left.size();
    std::size_t ear = m;
    for(std::size_t k = 0; k < m && ear == m; ++k)
    {
      const std::size_t a = left[(k + m - 1) % m], b = left[k], c = left[(k + 1) % m];
      if(!(turn(a, b, c) > 0))
        continue;
      bool empty = true;
      for(std::size_t r = 0; r < m && empty; ++r)
      {
        const std::size_t d = left[r];
        if(d != a && d != b && d != c)
          empty = !(turn(a, b, d) >= 0 && turn(b, c, d) >= 0 && turn(c, a, d) >= 0);
      }
      if(empty)
        ear = k;
    }
    if(ear == m)
      break;
    out.push_back({p[left[(ear + m - 1) % m]], p[left[ear]], p[left[(ear + 1) % m]]});
    left.erase(left.begin() + std::ptrdiff_t(ear));
  }
  for(std::size_t k = 1; k + 1 < left.size(); ++k)
    out.push_back({p[left[0]], p[left[k]], p[left[k + 1]]});
}

template <typename Polygon>
bool is_rotation_of_reversed(const Polygon& p, const Polygon& original)
{
  if(p.size() != original.size() || p.empty())
    return false;
  Polygon r(original.rbegin(), original.rend());
  for(std::size_t s = 0; s < r.size(); ++s)
  {
    bool same = true;
    for(std::size_t k = 0; k < r.size() && same; ++k)
      same = p[k] == r[(k + s) % r.size()];
    if(same)
      return true;
  }
  return false;
}

} // namespace internal

// Reads `is`, a whole file of format `format` (`name` is used in messages), into `mesh`, which
// must be empty. Returns what was found and changed. Throws std::invalid_argument, with a
// message naming `name`, if the file cannot be read or describes no usable surface; `mesh` is
// then left empty.
template <typename Mesh>
Read_report read_triangle_mesh(std::istream& is, Format format, const std::string& name,
                               Mesh& mesh, bool details = false)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type;
  using Polygon = std::vector<std::size_t>;
  namespace PMP = CGAL::Polygon_mesh_processing;

  if(!is)
    throw std::invalid_argument("cannot open " + name);
  is.seekg(0, std::ios::end);
  const std::streamoff size = is.tellg();
  is.seekg(0, std::ios::beg);
  if(size <= 0 || !is)
    throw std::invalid_argument(name + " is empty");

  std::vector<Point> points;
  std::vector<Polygon> polygons;
  bool ok = false;
  const auto quiet = CGAL::parameters::verbose(false);
  switch(format)
  {
  case Format::off:
    ok = internal::read_off(is, size, name, points, polygons);
    break;
  case Format::obj:
    ok = internal::read_obj(is, size, points, polygons);
    break;
  case Format::ply:
    internal::check_ply(is, size, name);
    ok = CGAL::IO::read_PLY(is, points, polygons, quiet);
    break;
  case Format::stl:
  {
    internal::check_binary_stl(is, size, name);
    std::vector<std::array<std::size_t, 3>> triangles;
    ok = CGAL::IO::read_STL(is, points, triangles, quiet);
    polygons.reserve(triangles.size());
    for(const auto& t : triangles)
      polygons.emplace_back(t.begin(), t.end());
    break;
  }
  }
  static const char* const format_names[] = {"OFF", "OBJ", "PLY", "STL"};
  if(!ok)
    throw std::invalid_argument("cannot read " + name + ": not a valid " +
                                format_names[int(format)] + " file, or truncated");
  if(polygons.empty())
    throw std::invalid_argument(name + " has no faces");

  Read_report report;
  report.points = points.size();
  report.polygons = polygons.size();

  for(std::size_t i = 0; i < points.size(); ++i)
  {
    const Point& p = points[i];
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
       !std::isfinite(CGAL::to_double(p.z())))
      throw std::invalid_argument(name + ": vertex " + std::to_string(i) +
                                  " has a coordinate that is not a finite number");
  }
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(std::size_t v : polygons[f])
      if(v >= points.size())
        throw std::invalid_argument(name + ": face " + std::to_string(f) + " refers to vertex " +
                                    std::to_string(v) + ", but there are only " +
                                    std::to_string(points.size()) + " vertices");

  // Exactly coincident vertices are one vertex: a seam would otherwise be an open boundary.
  std::vector<std::size_t> file_vertex; // per point: its index in the file
  report.merged_points =
    internal::merge_coincident_points(points, polygons, file_vertex,
                                      details ? &report.details : nullptr);
  std::vector<std::size_t> file_face(polygons.size()); // per polygon: its index in the file
  std::iota(file_face.begin(), file_face.end(), std::size_t(0));
  // a line of report.details, made only if they were asked for
  const auto detail = [&](const auto& line) {
    if(details)
      report.details.push_back(line());
  };
  const auto face_name = [&](std::size_t f) { return "face " + std::to_string(file_face[f]); };

  // Repeated vertices: drop consecutive repeats; a face left with fewer than 3 distinct vertices,
  // or one that passes twice through a vertex, is dropped.
  {
    std::vector<Polygon> kept;
    std::vector<std::size_t> kept_file;
    kept.reserve(polygons.size());
    Polygon sorted;
    for(std::size_t f = 0; f < polygons.size(); ++f)
    {
      Polygon& p = polygons[f];
      Polygon q;
      q.reserve(p.size());
      for(std::size_t v : p)
        if(q.empty() || q.back() != v)
          q.push_back(v);
      while(q.size() > 1 && q.front() == q.back())
        q.pop_back();
      sorted = q;
      std::sort(sorted.begin(), sorted.end());
      if(q.size() >= 3 && std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end())
      {
        kept.push_back(std::move(q));
        kept_file.push_back(file_face[f]);
      }
      else
      {
        ++report.dropped_polygons;
        detail([&] {
          return face_name(f) + " dropped: " +
                 (q.size() < 3 ? "fewer than 3 distinct vertices"
                               : "it passes twice through a vertex");
        });
      }
    }
    polygons.swap(kept);
    file_face.swap(kept_file);
  }
  if(polygons.empty())
    throw std::invalid_argument(name + " has no face with 3 distinct vertices");
  // Polygons become triangles here, before any orientation or manifold repair.
  if(std::any_of(polygons.begin(), polygons.end(), [](const Polygon& p) { return p.size() > 3; }))
  {
    std::vector<Polygon> triangles;
    std::vector<std::size_t> triangle_file;
    triangles.reserve(polygons.size());
    for(std::size_t f = 0; f < polygons.size(); ++f)
    {
      const Polygon& p = polygons[f];
      if(p.size() == 3)
        triangles.push_back(p);
      else
      {
        ++report.triangulated_polygons;
        internal::triangulate_polygon(points, p, triangles);
        detail([&] {
          return face_name(f) + ", a polygon of " + std::to_string(p.size()) +
                 " vertices, triangulated";
        });
      }
      triangle_file.resize(triangles.size(), file_face[f]);
    }
    polygons.swap(triangles);
    file_face.swap(triangle_file);
  }

  {
    std::vector<std::size_t> kept_from;
    report.duplicate_polygons = internal::drop_repeated_polygons(
      polygons,
      [&](std::size_t dropped, std::size_t repeated) {
        detail([&] {
          return face_name(dropped) + " dropped: a triangle on the vertices of " +
                 face_name(repeated);
        });
      },
      kept_from);
    std::vector<std::size_t> kept_file(kept_from.size());
    for(std::size_t k = 0; k < kept_from.size(); ++k)
      kept_file[k] = file_face[kept_from[k]];
    file_face.swap(kept_file);
  }

  {
    std::vector<char> used(points.size(), 0);
    for(const Polygon& p : polygons)
      for(std::size_t v : p)
        used[v] = 1;
    report.isolated_points =
      static_cast<std::size_t>(std::count(used.begin(), used.end(), char(0)));
    for(std::size_t v = 0; v < points.size(); ++v)
      if(!used[v])
        detail([&] {
          return "vertex " + std::to_string(file_vertex[v]) +
                 " belongs to no face: kept, not moved";
        });
  }

  // The common case first: the faces already make an oriented surface.
  Mesh built;
  {
    using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
    std::vector<vertex_descriptor> vertex(points.size()), corners;
    for(std::size_t v = 0; v < points.size(); ++v)
    {
      vertex[v] = add_vertex(built);
      put(CGAL::get(CGAL::vertex_point, built), vertex[v], points[v]);
    }
    bool all_added = true;
    for(const Polygon& p : polygons)
    {
      corners.clear();
      for(std::size_t v : p)
        corners.push_back(vertex[v]);
      if(CGAL::Euler::add_face(corners, built) == boost::graph_traits<Mesh>::null_face())
      {
        all_added = false;
        break;
      }
    }
    if(!all_added)
      built = Mesh();
  }

  if(num_faces(built) == 0)
  {
    // Consistent orientation; non-manifold vertices and edges are split by copying vertices.
    const std::size_t points_before_orient = points.size();
    const std::vector<Polygon> before_orient = polygons;
    PMP::orient_polygon_soup(points, polygons);
    report.split_points = points.size() - points_before_orient;
    if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
      throw std::invalid_argument(name + ": cannot make a manifold surface of its faces");

    // Which faces the orientation turned, seen through the vertex copies (positions are unique
    // among the original vertices, since coincident ones were merged).
    std::vector<char> reversed(polygons.size(), 0);
    {
      std::vector<std::size_t> original(points.size());
      for(std::size_t v = 0; v < points.size(); ++v)
        original[v] = v;
      if(report.split_points > 0)
      {
        std::map<Point, std::size_t> id_of;
        for(std::size_t v = 0; v < points_before_orient; ++v)
          id_of.emplace(points[v], v);
        for(std::size_t v = points_before_orient; v < points.size(); ++v)
        {
          original[v] = id_of.at(points[v]);
          detail([&] {
            return "vertex " + std::to_string(file_vertex[original[v]]) +
                   " copied, to split a non-manifold vertex or edge";
          });
        }
      }
      Polygon p;
      for(std::size_t f = 0; f < polygons.size(); ++f)
      {
        p.clear();
        for(std::size_t v : polygons[f])
          p.push_back(original[v]);
        reversed[f] = internal::is_rotation_of_reversed(p, before_orient[f]) ? 1 : 0;
      }
    }

    PMP::polygon_soup_to_polygon_mesh(points, polygons, built);

    // The orientation of a component is that of the majority of its faces as given in the file,
    // so that a small flipped patch is the one that turns. Faces are numbered as the polygons.
    using face_descriptor = typename boost::graph_traits<Mesh>::face_descriptor;
    std::vector<face_descriptor> face_list(faces(built).begin(), faces(built).end());
    auto component = built.template add_property_map<face_descriptor, std::size_t>(
      "f:mesh_denoising_cli_component", 0).first;
    const std::size_t n_components = PMP::connected_components(built, component);
    std::vector<std::size_t> turned(n_components, 0), total(n_components, 0);
    for(std::size_t f = 0; f < face_list.size(); ++f)
    {
      ++total[get(component, face_list[f])];
      turned[get(component, face_list[f])] += reversed[f];
    }
    std::vector<face_descriptor> to_turn; // whole components
    for(std::size_t f = 0; f < face_list.size(); ++f)
      if(2 * turned[get(component, face_list[f])] > total[get(component, face_list[f])])
        to_turn.push_back(face_list[f]);
    for(std::size_t c = 0; c < n_components; ++c)
      report.reversed_faces += (2 * turned[c] > total[c]) ? total[c] - turned[c] : turned[c];
    for(std::size_t f = 0; f < face_list.size(); ++f)
    {
      const std::size_t c = get(component, face_list[f]);
      if(bool(reversed[f]) != (2 * turned[c] > total[c]))
        detail([&] {
          return face_name(f) +
                 " reversed, to agree with the orientation of its component";
        });
    }
    if(!to_turn.empty())
      PMP::reverse_face_orientations(to_turn, built);
    built.remove_property_map(component);
  }

  report.triangles = num_faces(built);
  mesh = std::move(built);
  return report;
}

} // namespace mesh_denoising_cli

#endif // MESH_DENOISING_CLI_READ_INPUT_H
