#include "tests/support/mesh_files.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/base/error.hpp"
#include "core/mesh/mesh_io.hpp"
#include "tests/support/cpu_time.hpp"

namespace suiboku::test {
namespace {

std::string ply_header(const Mesh& m, const char* format) {
  std::ostringstream s;
  s << "ply\nformat " << format << " 1.0\nelement vertex " << m.num_vertices()
    << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << m.num_faces()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  return s.str();
}

std::string binary_ply(const Mesh& m) {
  std::string out = ply_header(m, "binary_little_endian");
  for (int v = 0; v < m.num_vertices(); ++v)
    for (int k = 0; k < 3; ++k) {
      const float x = m.V(v, k);
      out.append(reinterpret_cast<const char*>(&x), 4);
    }
  for (int f = 0; f < m.num_faces(); ++f) {
    out.push_back(3);
    for (int k = 0; k < 3; ++k) {
      const std::int32_t id = m.F(f, k);
      out.append(reinterpret_cast<const char*>(&id), 4);
    }
  }
  return out;
}

std::string stl(const Mesh& m) {
  std::ostringstream s;
  s << "solid mesh\n";
  for (int f = 0; f < m.num_faces(); ++f) {
    s << "facet normal " << m.FN.row(f) << "\nouter loop\n";
    for (int k = 0; k < 3; ++k) s << "vertex " << m.V.row(m.F(f, k)) << '\n';
    s << "endloop\nendfacet\n";
  }
  s << "endsolid mesh\n";
  return s.str();
}

}  // namespace

std::string mesh_file_text(const Mesh& m, const std::string& format) {
  if (format == "ply-binary") return binary_ply(m);
  if (format == "stl") return stl(m);
  std::ostringstream s;
  const bool obj = format == "obj";
  if (format == "off")
    s << "OFF\n" << m.num_vertices() << ' ' << m.num_faces() << " 0\n";
  else if (format == "ply")
    s << ply_header(m, "ascii");
  else if (!obj)
    throw std::invalid_argument("mesh_file_text: unknown format " + format);
  for (int v = 0; v < m.num_vertices(); ++v) s << (obj ? "v " : "") << m.V.row(v) << '\n';
  for (int f = 0; f < m.num_faces(); ++f)
    s << (obj ? "f " : "3 ") << m.F.row(f).array() + (obj ? 1 : 0) << '\n';
  return s.str();
}

std::filesystem::path write_slow_obj(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / "slow.obj";
  std::ofstream out(path);
  const int n = 1000;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) out << "v " << i << ' ' << j << ' ' << (i * j) % 7 << '\n';
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      const int a = i * n + j + 1;
      out << "f " << a << ' ' << a + 1 << ' ' << a + n << '\n';
    }
  return path;
}

double full_read_cpu_s(const std::filesystem::path& path) {
  const double before = reaped_children_cpu_s();
  load_mesh(path);
  return reaped_children_cpu_s() - before;
}

std::string mesh_load_error(const std::filesystem::path& path) {
  try {
    load_mesh(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

void expect_mesh_refused(const std::filesystem::path& path, const std::string& fault) {
  const std::string msg = mesh_load_error(path);
  ASSERT_FALSE(msg.empty()) << "no error for " << path;
  EXPECT_EQ(msg.rfind(path.string(), 0), 0u) << msg;
  EXPECT_NE(msg.find(fault), std::string::npos) << msg;
}

}  // namespace suiboku::test
