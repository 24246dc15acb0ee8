// suiboku-cli info FILE
// Validates a project (.suiboku) or a mesh and prints its summary; a project's warnings (a
// changed or missing mesh) go to stderr. Invalid files exit with status 1. A project's summary
// ends with the painter's statistics of its picked strokes on its paper
// (core/strokes/painter_statistics.hpp).
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "app/cli/arguments.hpp"
#include "app/cli/commands.hpp"
#include "core/io/file_hash.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/pipeline/project.hpp"
#include "core/pipeline/project_painting.hpp"
#include "core/strokes/painter_statistics.hpp"
#include "core/view/up_axis.hpp"

namespace suiboku::cli {
namespace {

void print_painter_statistics(const Project& p) {
  const PainterStatisticsOptions o;
  const PainterStatistics st = painting_statistics(p, o);
  std::cout << "  painter     " << st.picked << " picked (" << st.outside << " outside, "
            << st.inside << " inside) on " << p.painting.paper.width_mm << "x"
            << p.painting.paper.height_mm << " mm paper\n"
            << "  length      median " << st.median_mm << " mm, total " << st.total_mm << " mm, "
            << 100.0f * st.short_share << " % shorter than " << o.short_mm << " mm\n"
            << "  overlap     " << st.side_by_side_pairs << " side-by-side pairs (within "
            << o.side_by_side.distance_mm << " mm over " << 100.0f * o.side_by_side.min_fraction
            << " %)\n";
}

void print_project(const std::string& path) {
  const LoadedProject loaded = load_project(path);
  const Project& p = loaded.project;
  for (const std::string& w : loaded.warnings) std::cerr << "suiboku-cli: warning: " << w << '\n';
  std::size_t outside = 0, drawn = 0, closed = 0;
  for (const Stroke& s : p.strokes.strokes) {
    outside += s.region == Region::Outside;
    drawn += s.origin == StrokeOrigin::Drawn;
    closed += s.shape.closed;
  }
  std::cout << "project " << path << " (version " << kProjectVersion << ")\n"
            << "  mesh        " << p.mesh_path.string() << "\n"
            << "  sha256      " << p.mesh_sha256 << "\n"
            << "  image       " << p.camera.width << "x" << p.camera.height << ' '
            << (p.camera.projection == Projection::Perspective ? "perspective" : "orthographic")
            << "\n"
            << "  simplifier  " << simplifier_mode_name(p.options.simplifier)
            << (p.simplifier_model.empty() ? "" : " (" + p.simplifier_model + ")") << "\n"
            << "  mu          " << p.options.vectorize.mu << "\n"
            << "  polylines   " << p.polylines.size() << "\n"
            << "  strokes     " << p.strokes.strokes.size() << " (" << p.strokes.num_picked()
            << " picked, " << outside << " outside, " << drawn << " drawn, " << closed
            << " closed)\n";
  print_painter_statistics(p);
}

void print_mesh(const std::string& path) {
  MeshCleanReport report;
  const Mesh m = load_mesh(path, &report);
  std::cout << "mesh " << path << "\n"
            << "  vertices    " << m.num_vertices() << "\n"
            << "  faces       " << m.num_faces() << "\n"
            << "  closed      " << (m.closed_outward ? "yes (outward)" : "no") << "\n"
            << "  oriented    " << report.flipped_faces << " faces turned outward";
  if (report.non_orientable_edges > 0)
    std::cout << ", " << report.non_orientable_edges << " edges not orientable";
  std::cout << "\n"
            << "  up (auto)   " << up_axis_name(guess_up_axis(m)) << " (base support";
  for (const UpAxis up : {UpAxis::PosY, UpAxis::PosZ})
    std::cout << " " << up_axis_name(up) << " " << std::setprecision(2)
              << base_support(m.V, up, UpAxisGuessOptions{}.base_fraction);
  std::cout << std::setprecision(6) << ")\n"
            << "  radius      " << m.radius << "\n"
            << "  sha256      " << sha256_file(path) << "\n";
}

}  // namespace

int run_info(const Arguments& args) {
  if (args.positional().size() != 1) throw UsageError("info needs exactly one FILE");
  const std::string path = args.positional()[0];
  if (std::filesystem::path(path).extension() == ".suiboku")
    print_project(path);
  else
    print_mesh(path);
  return 0;
}

}  // namespace suiboku::cli
