// Line extraction for one view (paper §IV.A): occluding contours, suggestive contours (DeCarlo et
// al. 2003/2004), apparent ridges (Judd, Durand, Adelson 2007), mesh boundaries and sharp creases,
// as chained world-space polylines with their image positions. Visibility is a separate stage
// (visibility.hpp). Behaviour and thresholds follow docs/line-drawings.md
//
//   OC: zero set of the interpolated n·v, where the radial curvature κr > 0 (trim_contours)
//   SC: zero set of κr where tanθ·D_wκr > sc_threshold / fs², faded by x / (x + sc_fade / fs²)
//   AR: maxima of the view-dependent curvature q1 along t1 where q1 > ar_threshold / fs²,
//       faded by k / (k + ar_threshold / fs²) (q1 is a squared curvature, hence fs²)
//   boundary: edges with one face;  crease: edges whose faces' normals differ by more than
//   crease_angle_deg. The smooth OC, SC and AR are not extracted on faces that touch a crease at
//   a vertex whose normal is more than 40° off the face's: the surface is not smooth there (a
//   cube's averaged corner normals would give false contours) and the crease is the line. The
//   occluding contour is never lost there: on those faces it is the mesh edges between a face
//   turned to the eye and one turned away (by face normals), except edges drawn as creases.
// View vectors are per vertex, towards the eye (perspective) or along the axis (orthographic).
//
// Inputs   a Mesh (world units), its Curvature, a Camera (world → W × H image px), LineOptions
//          (thresholds relative to the feature size, crease angle in °); a LineWorkspace per mesh
// Outputs  a LineSet: chained polylines by type, each k world points, k image px and k strengths
//          in [0, 1], none hidden yet; ViewFields per vertex; crease_edges: edge indices
// Errors   none thrown: the mesh and its curvature are trusted to match
#pragma once

#include <array>
#include <vector>

#include "core/base/option_spec.hpp"
#include "core/lines/line_chaining.hpp"
#include "core/lines/line_types.hpp"
#include "core/mesh/curvature.hpp"
#include "core/mesh/mesh.hpp"
#include "core/view/camera.hpp"

namespace suiboku {

// The line options a user sets (core/base/option_spec.hpp); the thresholds are rtsc's, scaled by
// the feature size so that they do not depend on the mesh's units.
inline constexpr OptionSpec kLineTypesOption{
    .key = "types",
    .flag = "--types",
    .kind = OptionKind::Text,
    .value_name = "LIST",
    .default_text = "oc,sc,ar,boundary,crease",
    .help =
        "the line types drawn, comma-separated: oc (occluding contours), sc (suggestive "
        "contours), ar (apparent ridges), boundary, crease"};
inline constexpr OptionSpec kScThresholdOption{
    .key = "sc_threshold",
    .flag = "--sc-threshold",
    .value_name = "X",
    .range = {0, 10, 0.01, 1000},
    .help = "the suggestive contours' threshold on the radial curvature's derivative"};
inline constexpr OptionSpec kArThresholdOption{
    .key = "ar_threshold",
    .flag = "--ar-threshold",
    .value_name = "X",
    .range = {1e-6, 100, 0.1, 100},
    .help = "the apparent ridges' threshold on the view-dependent curvature"};
inline constexpr OptionSpec kScFadeOption{
    .key = "sc_fade",
    .range = {0, 10, 0.03, 100},
    .help = "how far past their threshold suggestive contours fade in to full strength"};
inline constexpr OptionSpec kArMinNdotVOption{
    .key = "ar_min_ndotv",
    .range = {0, 1, 0, 100},
    .help = "apparent ridges are dropped on faces with a vertex whose |n.v| is below this"};
inline constexpr OptionSpec kCreaseAngleOption{
    .key = "crease_angle_deg",
    .flag = "--crease-angle",
    .value_name = "DEG",
    .unit = "deg",
    .range = {0, 180, 60, 1},
    .help = "edges whose faces meet at a sharper dihedral angle are creases"};

struct LineOptions {
  LineTypeSet types = LineTypeSet::all();
  float sc_threshold = kScThresholdOption.range.default_value;            // rtsc sug_thresh
  float sc_fade = static_cast<float>(kScFadeOption.range.default_value);  // used when `fade`
  float ar_threshold = kArThresholdOption.range.default_value;            // rtsc ar_thresh
  bool fade = true;           // SC and AR strengths fade in from their thresholds
  bool trim_contours = true;  // drop contour pieces with κr ≤ 0 (always hidden on closed meshes)
  float crease_angle_deg = kCreaseAngleOption.range.default_value;
  // ARs are dropped on faces with a vertex where |n·v| is below this: there q1 → ∞ and the AR
  // only doubles the occluding contour. 0 keeps them all, as rtsc does.
  float ar_min_ndotv = static_cast<float>(kArMinNdotVOption.range.default_value);
};

// Per-vertex view-dependent quantities (rtsc's compute_perview), exposed for tests.
struct ViewFields {
  std::vector<float> ndotv;         // cos θ
  std::vector<float> kr;            // κr·sin²θ = k1 u² + k2 u'²
  std::vector<float> sc_num;        // tanθ·D_wκr − threshold, times cosθ
  std::vector<float> q1;            // squared maximum view-dependent curvature
  std::vector<Eigen::Vector3f> t1;  // its direction, world space
  std::vector<float> dt1q1;         // derivative of q1 along t1 in screen-foreshortened distance
                                    // (0 at vertices of faces wholly below the AR threshold)
  std::vector<char> needed;         // scratch: vertices where dt1q1 is computed
};
ViewFields compute_view_fields(const Mesh& mesh, const Curvature& curv, const Camera& camera,
                               const LineOptions& options);
void compute_view_fields(const Mesh& mesh, const Curvature& curv, const Camera& camera,
                         const LineOptions& options, ViewFields& out);

// Scratch memory for extract_lines, kept between views of ONE mesh (the GUI re-extracts as the
// view turns) so that large buffers are not allocated and page-faulted in anew each time, and
// the view-independent creases are found once per crease angle. Use a new one for another mesh.
// The per-vertex and per-face passes run over the cores (core/base/parallel.hpp) with the very
// output of a serial pass, whatever the number of threads.
struct LineWorkspace {
  ViewFields fields;
  std::vector<int> keys;
  std::array<std::vector<LineSegment>, 3> segments;                     // OC, SC, AR
  std::vector<std::array<std::vector<LineSegment>, 3>> chunk_segments;  // per face chunk
  float crease_angle_deg = -1.0f;  // the angle `creases` was computed for
  std::vector<int> creases;
  std::vector<char> vertex_marks, near_crease, crease_marks;
};

// All requested line types, chained, with image positions; nothing is hidden yet.
LineSet extract_lines(const Mesh& mesh, const Curvature& curv, const Camera& camera,
                      const LineOptions& options = {});
LineSet extract_lines(const Mesh& mesh, const Curvature& curv, const Camera& camera,
                      const LineOptions& options, LineWorkspace& workspace);

// Edges whose two faces' normals differ by more than the angle.
std::vector<int> crease_edges(const Mesh& mesh, float crease_angle_deg);

// Fills each polyline's image positions from its points.
void project_lines(LineSet& lines, const Camera& camera);

}  // namespace suiboku
