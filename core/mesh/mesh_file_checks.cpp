#include "core/mesh/mesh_file_checks.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/base/error.hpp"

namespace suiboku {
namespace {

constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{1} << 30;  // 1 GiB
constexpr std::size_t kMaxPlyHeaderBytes = 64 * 1024;
constexpr std::uint64_t kMaxElements = std::uint64_t{1} << 32;

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::vector<std::string> words(std::string_view line) {
  std::istringstream in{std::string(line)};
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// A non-negative integer token; nullopt-like -1 when it is not one.
long long count_of(const std::string& token) {
  long long v = -1;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || end != token.data() + token.size() || v < 0) return -1;
  return v;
}

// ---- PLY ----------------------------------------------------------------------------------

int ply_type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32")
    return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::uint64_t min_bytes = 0;  // per element
  int properties = 0;
};

// Adds one "property ..." line's smallest encoding to `e`.
void add_ply_property(const std::vector<std::string>& w, bool ascii, PlyElement& e,
                      const std::string& name, int line) {
  const std::string where = "header line " + std::to_string(line);
  const bool list = w.size() == 5 && w[1] == "list";
  if (!list && w.size() != 3) throw field_error(name, where, "malformed property line");
  const int size = ply_type_size(w[1 + (list ? 1 : 0)]);
  if (size == 0 || (list && ply_type_size(w[3]) == 0))
    throw field_error(name, where, "unknown property type");
  if (list && ply_type_size(w[2]) > 4)
    throw field_error(name, where, "a list count must be an integer type");
  // A face's vertex list needs 3 ids to be a surface; other lists may be empty.
  const int items =
      list && e.name == "face" && (w[4] == "vertex_indices" || w[4] == "vertex_index") ? 3 : 0;
  e.min_bytes += ascii
                     ? 2 * (1 + items)
                     : static_cast<std::uint64_t>(size + items * (list ? ply_type_size(w[3]) : 0));
  ++e.properties;
}

// Returns the elements and sets `body` to the offset of the first byte after end_header.
std::vector<PlyElement> parse_ply_header(std::string_view bytes, const std::string& name,
                                         bool& ascii, std::size_t& body) {
  std::vector<PlyElement> elements;
  bool has_format = false;
  std::size_t pos = 0;
  for (int line = 1;; ++line) {
    const std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string_view::npos || eol > kMaxPlyHeaderBytes)
      throw file_error(name, "PLY header has no end_header line within its first 64 KiB");
    const std::vector<std::string> w = words(bytes.substr(pos, eol - pos));
    pos = eol + 1;
    if (line == 1) {
      if (w.size() != 1 || w[0] != "ply") throw file_error(name, "does not start with 'ply'");
      continue;
    }
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    const std::string where = "header line " + std::to_string(line);
    if (w[0] == "end_header") break;
    if (w[0] == "format") {
      if (w.size() != 3 ||
          (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        throw field_error(name, where, "unknown PLY format");
      ascii = w[1] == "ascii";
      has_format = true;
    } else if (w[0] == "element") {
      const long long count = w.size() == 3 ? count_of(w[2]) : -1;
      if (count < 0 || static_cast<std::uint64_t>(count) > kMaxElements)
        throw field_error(name, where, "element needs a name and a count in [0, 2^32]");
      elements.push_back({w[1], static_cast<std::uint64_t>(count), 0, 0});
    } else if (w[0] == "property") {
      if (elements.empty()) throw field_error(name, where, "property before any element");
      add_ply_property(w, ascii, elements.back(), name, line);
    } else {
      throw field_error(name, where, "unknown PLY header keyword '" + w[0] + "'");
    }
  }
  if (!has_format) throw file_error(name, "PLY header has no format line");
  body = pos;
  return elements;
}

void check_ply(std::string_view bytes, const std::string& name) {
  bool ascii = true;
  std::size_t body = 0;
  const std::vector<PlyElement> elements = parse_ply_header(bytes, name, ascii, body);
  bool has_vertex = false;
  std::uint64_t needed = 0;
  std::string declared;
  for (const PlyElement& e : elements) {
    has_vertex |= e.name == "vertex" && e.count > 0;
    if (e.count > 0 && e.properties == 0)
      throw field_error(name, "element " + e.name, "has a count but no properties");
    needed += e.count * e.min_bytes;  // each factor < 2^32 and 2^10: no overflow in a few
    declared += (declared.empty() ? "" : ", ") + std::to_string(e.count) + " " + e.name;
  }
  if (!has_vertex) throw file_error(name, "PLY header declares no vertices");
  // The last ASCII value may end the file without a separator.
  const std::uint64_t have = bytes.size() - body + (ascii ? 1 : 0);
  if (needed > have)
    throw file_error(name, "PLY header declares " + declared + ", which need at least " +
                               std::to_string(needed) + " bytes, but only " +
                               std::to_string(bytes.size() - body) +
                               " follow the header (truncated or malformed)");
}

// ---- OFF ----------------------------------------------------------------------------------

// Lines of an OFF file with comments and blank lines dropped, each split into words.
class OffLines {
 public:
  explicit OffLines(std::string_view bytes) : bytes_(bytes) {}
  // The next non-empty line's words; false at the end of the file.
  bool next(std::vector<std::string>& w) {
    while (pos_ < bytes_.size()) {
      std::size_t eol = bytes_.find('\n', pos_);
      if (eol == std::string_view::npos) eol = bytes_.size();
      std::string_view line = bytes_.substr(pos_, eol - pos_);
      pos_ = eol + 1;
      ++number_;
      if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
        line = line.substr(0, hash);
      w = words(line);
      if (!w.empty()) return true;
    }
    return false;
  }
  int number() const { return number_; }

 private:
  std::string_view bytes_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

bool finite_number(const std::string& token) {
  double v = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  return ec == std::errc() && end == token.data() + token.size() && std::isfinite(v);
}

void check_off_vertex(const std::vector<std::string>& w, long long v, const std::string& where,
                      const std::string& name) {
  if (w.size() < 3 || !finite_number(w[0]) || !finite_number(w[1]) || !finite_number(w[2]))
    throw field_error(
        name, where,
        "vertex " + std::to_string(v) + ": a coordinate is missing or not a finite number");
}

void check_off_face(const std::vector<std::string>& w, long long f, long long nv,
                    const std::string& where, const std::string& name) {
  const std::string face = "face " + std::to_string(f);
  const long long k = count_of(w[0]);
  if (k < 3) throw field_error(name, where, face + " needs a vertex count of at least 3");
  if (static_cast<long long>(w.size()) < k + 1)
    throw field_error(name, where, face + " lists fewer than its " + w[0] + " vertices");
  for (long long i = 1; i <= k; ++i) {
    const std::string& id = w[static_cast<std::size_t>(i)];
    const long long v = id.size() > 18 ? -1 : count_of(id);
    if (v < 0 || v >= nv)
      throw field_error(
          name, where,
          face + " refers to vertex " + id + ", outside [0, " + std::to_string(nv) + ")");
  }
}

void check_off(std::string_view bytes, const std::string& name) {
  OffLines lines(bytes);
  std::vector<std::string> w;
  if (!lines.next(w)) throw file_error(name, "is empty");
  const std::string magic = w[0];
  if (magic.size() < 3 || magic.compare(magic.size() - 3, 3, "OFF") != 0)
    throw file_error(name, "does not start with an OFF keyword");
  if (magic.find_first_of("n4") != std::string::npos || (w.size() > 1 && w[1] == "BINARY"))
    throw file_error(name, "is a " + magic + " file; only 3-D ASCII OFF is supported");
  if (w.size() == 1 && !lines.next(w)) throw file_error(name, "has no vertex and face counts");
  const std::size_t first = w[0] == magic ? 1 : 0;
  const long long nv = w.size() > first + 1 ? count_of(w[first]) : -1;
  const long long nf = w.size() > first + 1 ? count_of(w[first + 1]) : -1;
  const std::string counts = "line " + std::to_string(lines.number());
  if (nv < 0 || nf < 0 || static_cast<std::uint64_t>(nv) > kMaxElements ||
      static_cast<std::uint64_t>(nf) > kMaxElements)
    throw field_error(name, counts, "needs vertex and face counts (non-negative integers)");
  // "0 0 0\n" and "3 0 1 2\n" are the shortest vertex and face.
  const auto needed = static_cast<std::uint64_t>(nv) * 6 + static_cast<std::uint64_t>(nf) * 8;
  if (needed > bytes.size())
    throw field_error(name, counts,
                      "declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                          " faces, more than a file of " + std::to_string(bytes.size()) +
                          " bytes can hold");
  for (long long v = 0; v < nv; ++v) {
    if (!lines.next(w))
      throw file_error(
          name, "ends after " + std::to_string(v) + " of its " + std::to_string(nv) + " vertices");
    check_off_vertex(w, v, "line " + std::to_string(lines.number()), name);
  }
  for (long long f = 0; f < nf; ++f) {
    if (!lines.next(w))
      throw file_error(
          name, "ends after " + std::to_string(f) + " of its " + std::to_string(nf) + " faces");
    check_off_face(w, f, nv, "line " + std::to_string(lines.number()), name);
  }
}

// ---- STL ----------------------------------------------------------------------------------

void check_stl(std::string_view bytes, const std::string& name) {
  if (bytes.substr(0, 5) == "solid" && bytes.find("facet") != std::string_view::npos)
    return;  // ASCII: assimp's reader is bounded by the text itself
  if (bytes.size() < 84) throw file_error(name, "is too short for a binary STL (84-byte header)");
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);  // little-endian, as are all supported hosts
  if (84 + std::uint64_t{n} * 50 > bytes.size())
    throw file_error(name, "binary STL declares " + std::to_string(n) +
                               " triangles, more than its " + std::to_string(bytes.size()) +
                               " bytes hold (truncated?)");
}

void check_regular_file(const std::filesystem::path& path, std::uintmax_t& size) {
  const std::string name = path.string();
  struct stat st {};
  if (::stat(name.c_str(), &st) != 0) {
    if (errno == ENOENT) throw file_error(name, "no such file");
    throw file_error(name, std::string("cannot be read: ") + std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode)) throw file_error(name, "is a directory, not a mesh");
  if (S_ISFIFO(st.st_mode)) throw file_error(name, "is a FIFO (named pipe), not a mesh file");
  if (!S_ISREG(st.st_mode)) throw file_error(name, "is a device or socket, not a mesh file");
  size = static_cast<std::uintmax_t>(st.st_size);
  if (size == 0) throw file_error(name, "is empty");
  if (size > kMaxMeshFileBytes) throw file_error(name, "is larger than 1 GiB");
}

}  // namespace

void check_mesh_bytes(std::string_view bytes, std::string_view extension, const std::string& name) {
  const std::string ext = lower(extension);
  if (ext == ".ply" || bytes.substr(0, 4) == "ply\n" || bytes.substr(0, 5) == "ply\r\n")
    check_ply(bytes, name);
  else if (ext == ".off")
    check_off(bytes, name);
  else if (ext == ".stl")
    check_stl(bytes, name);
}

std::string read_checked_mesh_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::uintmax_t size = 0;
  check_regular_file(path, size);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw file_error(name, "cannot be opened for reading");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size))
    throw file_error(name, "could not be read whole (changed while reading?)");
  check_mesh_bytes(bytes, path.extension().string(), name);
  return bytes;
}

}  // namespace suiboku
