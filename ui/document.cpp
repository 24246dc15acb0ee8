#include "ui/document.hpp"

#include <unordered_set>

#include "core/pipeline/reselect.hpp"
#include "core/pipeline/resplit.hpp"
#include "ui/extract_command.hpp"
#include "ui/stroke_edit_command.hpp"

namespace suiboku::ui {

Document::Document(QObject* parent) : QObject(parent) {
  connect(&undo_, &QUndoStack::cleanChanged, this, &Document::file_changed);
}

MeshCheck Document::open_project(const std::filesystem::path& path) {
  LoadedProject loaded = load_project(path);  // throws before anything changes
  replace_painting(std::move(loaded.project), path);
  return loaded.mesh;
}

void Document::close_painting() {
  replace_painting({}, {});
}

void Document::replace_painting(Project project, const std::filesystem::path& file) {
  project_ = std::move(project);
  layers_ = {};
  vectorization_.reset();
  file_ = file;
  unsaved_ = false;
  undo_.clear();
  undo_.setClean();
  emit layers_changed();
  emit strokes_changed();
  emit file_changed();
}

MeshCheck Document::relocate_mesh(const std::filesystem::path& mesh) {
  MeshCheck check = check_project_mesh(file_, mesh, project_.mesh_sha256);
  project_.mesh_path = mesh;
  unsaved_ = true;
  emit file_changed();
  return check;
}

void Document::set_mesh_layers(std::shared_ptr<const Mesh> mesh, cv::Mat shaded) {
  layers_.mesh = std::move(mesh);
  layers_.shaded = std::move(shaded);
  emit layers_changed();
}

void Document::save(const std::filesystem::path& path, bool as_autosave) {
  save_project(path, project_);
  if (as_autosave) return;
  file_ = path;
  unsaved_ = false;
  undo_.setClean();
  emit file_changed();
}

void Document::mark_recovered(const std::filesystem::path& original) {
  file_ = original;
  unsaved_ = true;
  emit file_changed();
}

void Document::set_extraction(Extraction e) {
  if (file_.empty()) unsaved_ = true;  // a saved project stays the file Extract re-extracts
  undo_.push(new ExtractCommand(*this, {project_, layers_, vectorization_, {}}, std::move(e)));
  emit file_changed();
}

void Document::apply_extraction(const Extraction& e) {
  project_ = e.project;
  layers_ = e.layers;
  vectorization_ = e.vectorization;
  emit layers_changed();
  emit strokes_changed();
}

void Document::push_edit(StrokeEdit edit, int drag) {
  if (edit.empty()) return;
  undo_.push(new StrokeEditCommand(*this, std::move(edit), drag));
}

void Document::set_mu(float mu, int drag) {
  if (!vectorization_ || layers_.mask.empty()) return;
  Resplit split = resplit(project_, *vectorization_, layers_.mask, mu);
  undo_.push(new SplitCommand(*this, project_.options.vectorize.mu, project_.polylines, split.mu,
                              std::move(split.polylines), std::move(split.edit), drag));
}

void Document::set_detail(float detail, int drag) {
  if (project_.strokes.strokes.empty()) return;
  DetailState before{project_.options.selection.detail, project_.options.pick, {}};
  for (const Stroke& s : project_.strokes.strokes)
    if (s.picked) before.picked.push_back(s.id);
  DetailState after{detail, DefaultPick::Auto, reselect(project_, detail)};
  undo_.push(new DetailCommand(*this, std::move(before), std::move(after), drag));
}

void Document::apply_detail(const DetailState& state) {
  project_.options.selection.detail = state.detail;
  project_.options.pick = state.pick;
  const std::unordered_set<std::uint64_t> picked(state.picked.begin(), state.picked.end());
  for (Stroke& s : project_.strokes.strokes) s.picked = picked.count(s.id) > 0;
  emit strokes_changed();
}

void Document::apply_edit(const StrokeEdit& edit, bool forward) {
  if (forward)
    apply(project_.strokes, edit);
  else
    revert(project_.strokes, edit);
  emit strokes_changed();
}

void Document::apply_split(float mu, const std::vector<Polyline2D>& polylines,
                           const StrokeEdit& edit, bool forward) {
  project_.options.vectorize.mu = mu;
  project_.polylines = polylines;
  apply_edit(edit, forward);
}

}  // namespace suiboku::ui
