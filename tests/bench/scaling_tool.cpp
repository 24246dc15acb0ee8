// The scaling benchmarks' helper (scripts/make_scaling_figures.sh):
//   suiboku_scaling_tool make SIZE OUT.ply   writes the mesh of SIZE (scaling_meshes.hpp:
//                                            10k 30k bunny 100k 300k 1M 2M) as binary PLY
//   suiboku_scaling_tool measure IN.ply      one cold pass as a user's first view: load,
//                                            curvature, OC+SC+AR, depth buffer, hidden lines
//                                            and raster at 1024²; prints the faces and the
//                                            peak resident memory of this process and of the
//                                            loader's child process, in KiB
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>

#include "core/lines/lines.hpp"
#include "core/lines/raster.hpp"
#include "core/lines/visibility.hpp"
#include "core/mesh/curvature.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/view/depth_buffer.hpp"
#include "tests/bench/scaling_meshes.hpp"

using namespace suiboku;

namespace {

long peak_kib(int who) {
  rusage u{};
  getrusage(who, &u);
  return u.ru_maxrss;  // KiB on Linux
}

int make(const std::string& size, const std::string& out) {
  const Mesh m = bench::make_scaling_mesh(bench::scaling_size(size));
  save_mesh_ply(m, out);
  std::printf("%s faces=%d vertices=%d\n", out.c_str(), m.num_faces(), m.num_vertices());
  return 0;
}

int measure(const std::string& in) {
  const Mesh mesh = load_mesh(in);
  const Curvature curv = compute_curvature(mesh);
  OrbitView view;
  view.azimuth_deg = 30.0;
  view.elevation_deg = 10.0;
  const Camera camera = orbit_camera(view, mesh.center, mesh.radius, mesh.V, 1024, 1024);
  LineOptions opt;
  opt.types =
      LineTypeSet{}.add(LineType::Contour).add(LineType::Suggestive).add(LineType::ApparentRidge);
  const LineSet lines = extract_lines(mesh, curv, camera, opt);
  const LineSet visible = remove_hidden_lines(lines, camera, rasterize_depth(mesh, camera));
  const auto image = render_lines(visible, 1024, 1024);
  std::printf("faces=%d polylines=%zu visible=%zu peak_self_kib=%ld peak_child_kib=%ld\n",
              mesh.num_faces(), lines.polylines.size(), visible.polylines.size(),
              peak_kib(RUSAGE_SELF), peak_kib(RUSAGE_CHILDREN));
  return image.empty() ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string cmd = argc > 1 ? argv[1] : "";
    if (cmd == "make" && argc == 4) return make(argv[2], argv[3]);
    if (cmd == "measure" && argc == 3) return measure(argv[2]);
    std::fprintf(stderr, "usage: %s make SIZE OUT.ply | measure IN.ply\n", argv[0]);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
