// The open painting: a core Project (core/pipeline/project.hpp) with what the editor shows beside
// it — the layers of the last extraction (shaded model, rough and simplified drawings, silhouette
// mask) and its Vectorization, so the splitting ratio μ moves without re-extracting — and the
// QUndoStack every edit goes through (ui/stroke_edit_command.hpp). No algorithm here: extraction,
// re-splitting and edits are core's (core/pipeline/extraction.hpp, core/pipeline/resplit.hpp,
// core/strokes/stroke_edits.hpp); this class applies them and tells the views.
#pragma once

#include <QObject>
#include <QUndoStack>
#include <filesystem>
#include <memory>

#include "core/pipeline/extraction.hpp"
#include "core/pipeline/project.hpp"
#include "core/strokes/stroke_edits.hpp"
#include "core/vectorize/vectorize.hpp"

namespace suiboku::ui {

struct DetailState;  // ui/stroke_edit_command.hpp

using Layers = ExtractionLayers;

class Document : public QObject {
  Q_OBJECT

 public:
  explicit Document(QObject* parent = nullptr);

  const Project& project() const { return project_; }
  const StrokeSet& strokes() const { return project_.strokes; }
  const Layers& layers() const { return layers_; }
  const std::filesystem::path& file() const { return file_; }
  QUndoStack* undo_stack() { return &undo_; }
  bool can_split() const { return vectorization_ != nullptr; }
  bool modified() const { return !undo_.isClean() || unsaved_; }

  // Throws Error (naming the file and field). Clears the undo history. Returns how its mesh was
  // found (core/pipeline/project.hpp: relative to the project first, checked by SHA-256); the
  // layers are empty until set_mesh_layers().
  MeshCheck open_project(const std::filesystem::path& path);
  // File → New / Close: an empty, untitled painting without history (the caller asked about
  // unsaved edits first).
  void close_painting();
  // The mesh the user located for a project whose mesh was missing: recorded in the project,
  // which is then unsaved. Returns its check against the recorded SHA-256.
  MeshCheck relocate_mesh(const std::filesystem::path& mesh);
  // The reopened project's mesh and its shaded view (ui/mesh_job.hpp): shown, not an edit.
  void set_mesh_layers(std::shared_ptr<const Mesh> mesh, cv::Mat shaded);
  // Atomic; the document is clean afterwards. `as_autosave` leaves the file name and state alone.
  void save(const std::filesystem::path& path, bool as_autosave = false);
  // After opening an autosave: the painting is the file's it was saved for, and unsaved.
  void mark_recovered(const std::filesystem::path& original);
  // A new extraction replaces the painting as one undo step (ui/extract_command.hpp); the edits
  // before it stay in the history.
  void set_extraction(Extraction e);

  // An edit of the strokes, as one undo step; drags (`drag` > 0, the same for one slider drag)
  // merge into one.
  void push_edit(StrokeEdit edit, int drag = 0);
  // The splitting ratio μ: the polylines split anew and the vectorized strokes replaced.
  void set_mu(float mu, int drag = 0);
  // The automatic selection's detail (core/pipeline/reselect.hpp): the picks made anew, one undo
  // step (a drag: one step), the detail stored in the project.
  void set_detail(float detail, int drag = 0);
  int begin_drag() { return ++drag_; }

  // Called by the undo commands only.
  void apply_extraction(const Extraction& e);
  void apply_edit(const StrokeEdit& edit, bool forward);
  void apply_split(float mu, const std::vector<Polyline2D>& polylines, const StrokeEdit& edit,
                   bool forward);
  void apply_detail(const DetailState& state);

 signals:
  void strokes_changed();
  void layers_changed();
  void file_changed();

 private:
  // The painting and its file replaced, without layers or history, clean.
  void replace_painting(Project project, const std::filesystem::path& file);

  Project project_;
  Layers layers_;
  std::shared_ptr<const Vectorization> vectorization_;
  std::filesystem::path file_;
  QUndoStack undo_;
  bool unsaved_ = false;  // a new extraction that was never saved
  int drag_ = 0;
};

}  // namespace suiboku::ui
