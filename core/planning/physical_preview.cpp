#include "core/planning/physical_preview.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/planning/robot_paper.hpp"

namespace suiboku {

std::vector<ContactRun> contact_runs(const std::vector<Motion>& motions, const Calibration& c,
                                     double step_mm) {
  const PaperPlane plane = fit_paper_plane(c.paper_probes);
  std::vector<ContactRun> runs;
  ContactRun run;
  const auto close = [&] {
    if (!run.handle.empty()) {
      run.contact = contact_path(run.handle, run.descent_mm, c.lag);
      runs.push_back(std::move(run));
    }
    run = {};
  };
  for (std::size_t k = 1; k < motions.size(); ++k) {
    const Eigen::Vector3d a = motions[k - 1].target, b = motions[k].target;
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step_mm)));
    for (int i = 1; i <= n; ++i) {
      const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / n);
      const double descent = plane.z(p.head<2>()) - p.z();
      if (descent < 0.0 || !c.paper.contains(p.head<2>())) {
        close();
        continue;
      }
      if (run.handle.empty()) run.stroke_id = motions[k].stroke_id;
      run.handle.push_back(p.head<2>());
      run.descent_mm.push_back(descent);
    }
  }
  close();
  return runs;
}

namespace {

// Each stroke's painted length (all its runs), for the share along it.
std::map<std::uint64_t, double> painted_lengths(const std::vector<ContactRun>& runs) {
  std::map<std::uint64_t, double> length;
  for (const ContactRun& r : runs)
    for (std::size_t i = 1; i < r.contact.size(); ++i)
      length[r.stroke_id] += (r.contact[i] - r.contact[i - 1]).norm();
  return length;
}

}  // namespace

std::vector<BrushStroke> physical_strokes(const std::vector<ContactRun>& runs, const Calibration& c,
                                          const std::vector<BrushStroke>& digital) {
  const WidthLaw law = width_law(c);
  const std::map<std::uint64_t, double> length = painted_lengths(runs);
  std::map<std::uint64_t, double> done;
  std::vector<BrushStroke> out;
  for (const ContactRun& r : runs) {
    const auto look = std::find_if(digital.begin(), digital.end(),
                                   [&](const BrushStroke& d) { return d.id == r.stroke_id; });
    const BrushStroke* from = look != digital.end() ? &*look
                              : digital.empty()     ? nullptr
                                                    : &digital[0];
    if (from && from->tone.empty()) from = nullptr;
    BrushStroke s;
    s.id = r.stroke_id;
    if (from) s.style = from->style;
    const bool kasure = from && !from->dryness.empty();
    double& at = done[r.stroke_id];
    for (std::size_t i = 0; i < r.contact.size(); ++i) {
      if (i) at += (r.contact[i] - r.contact[i - 1]).norm();
      const double share = length.at(r.stroke_id) > 0.0 ? at / length.at(r.stroke_id) : 0.0;
      s.centre_mm.push_back(robot_to_paper_mm(r.contact[i], c));
      s.width_mm.push_back(static_cast<float>(law.width_at(r.descent_mm[i])));
      const std::size_t j =
          from ? std::min(from->tone.size() - 1,
                          static_cast<std::size_t>(std::lround(share * (from->tone.size() - 1))))
               : 0;
      s.tone.push_back(from ? from->tone[j] : 1.0f);
      if (kasure) s.dryness.push_back(from->dryness[std::min(j, from->dryness.size() - 1)]);
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace suiboku
