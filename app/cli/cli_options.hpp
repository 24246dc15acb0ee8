// The command line's own options (core/base/option_spec.hpp): the files a command reads and
// writes, the view, the robot link. Options that a project stores or the GUI edits are declared
// beside their options struct in core/ and used here as they are; app/cli/command_specs.cpp says
// which command takes which.
#pragma once

#include "core/base/option_spec.hpp"

namespace suiboku::cli {

// Outputs and inputs.
inline constexpr OptionSpec kOutputOption =
    path_option("-o", "OUT", "the file (or folder) to write");
inline constexpr OptionSpec kSvgOption = path_option("--svg", "OUT.svg", "also write an SVG");
inline constexpr OptionSpec kJsonOption =
    path_option("--json", "OUT.json", "also write the polylines as JSON");
inline constexpr OptionSpec kPreviewOption =
    path_option("--preview", "OUT.png", "also write a picture of the result");
inline constexpr OptionSpec kRoughOption =
    path_option("--rough", "OUT.png", "also write the rough line drawing, the simplifier's input");
inline constexpr OptionSpec kSimplifiedOption =
    path_option("--simplified", "OUT.png", "also write the simplified drawing");
inline constexpr OptionSpec kModelOption =
    path_option("--model", "PATH", "the simplifier's ONNX model (default: the shipped one)");
inline constexpr OptionSpec kCompareOption =
    path_option("--compare", "OUT.png", "also write the input and the output side by side");
inline constexpr OptionSpec kCalibrationOption = path_option(
    "--calibration", "FILE", "the arm's calibration (default: the shipped calibration.json)");
inline constexpr OptionSpec kTimingsOption =
    switch_option("--timings", "print the wall time of each stage on stderr");
inline constexpr OptionSpec kHiddenOption =
    switch_option("--hidden", "draw the hidden lines too, in light grey");
inline constexpr OptionSpec kNoFadeOption = switch_option(
    "--no-fade", "draw suggestive contours and ridges at full strength from their thresholds");
inline constexpr OptionSpec kPhysicalOption = switch_option(
    "--physical", "paint as the calibrated, lagging brush will (with --calibration, --no-lead)");

// The view (core/view/camera.hpp): an orbit around the bounding sphere, or a saved camera.
inline constexpr OptionSpec kAzimuthOption{.flag = "--azimuth",
                                           .value_name = "DEG",
                                           .unit = "deg",
                                           .range = {-360, 360, 30, 1},
                                           .help = "the view's turn about the up axis"};
inline constexpr OptionSpec kElevationOption{.flag = "--elevation",
                                             .value_name = "DEG",
                                             .unit = "deg",
                                             .range = {-90, 90, 15, 1},
                                             .help = "the view's rise above the model's equator"};
inline constexpr OptionSpec kDistanceOption{
    .flag = "--distance",
    .value_name = "RADII",
    .range = {1.01, 1000, 4, 100},
    .help = "the eye's distance from the bounding sphere's centre, in radii"};
inline constexpr OptionSpec kFovOption{
    .flag = "--fov",
    .value_name = "DEG",
    .unit = "deg",
    .range = {1, 170, 30, 1},
    .default_text = "framed to fit",
    .help = "a fixed vertical field of view instead of framing the model (not with --margin)"};
inline constexpr OptionSpec kMarginOption{
    .flag = "--margin",
    .value_name = "F",
    .range = {0, 0.45, 0.05, 100},
    .help = "the model is framed to fill the image less this fraction on each side"};
inline constexpr OptionSpec kOrthoOption = switch_option("--ortho", "an orthographic projection");
inline constexpr OptionSpec kUpOption{.flag = "--up",
                                      .kind = OptionKind::Choice,
                                      .value_name = "AXIS",
                                      .choices = "auto|x|-x|y|-y|z|-z",
                                      .default_text = "auto",
                                      .help = "the model's up axis; auto guesses it from the mesh"};
inline constexpr OptionSpec kCameraOption = path_option(
    "--camera", "FILE", "a saved camera (world-to-camera matrix and focal length, or an orbit)");
inline constexpr OptionSpec kSizeOption{.flag = "--size",
                                        .kind = OptionKind::Text,
                                        .value_name = "W[xH]",
                                        .default_text = "1024",
                                        .help = "the image's size in pixels, each in [16, 16384]"};
inline constexpr OptionSpec kSaveCameraOption =
    path_option("--save-camera", "FILE", "also save the camera used, for --camera");

// Planning (core/planning/robot_program.hpp).
inline constexpr OptionSpec kOrderOption{
    .flag = "--order",
    .kind = OptionKind::Choice,
    .value_name = "ORDER",
    .choices = "travel|artist",
    .default_text = "travel",
    .help = "travel: the order that travels least; artist: the strokes' order in the project"};
inline constexpr OptionSpec kKeepDirectionOption =
    switch_option("--keep-direction", "draw every stroke in its own direction, never reversed");
inline constexpr OptionSpec kNoLeadOption =
    switch_option("--no-lead", "do not lead the handle for the brush's lag");

// The robot link (dobot/client.hpp) and drawing.
inline constexpr OptionSpec kPortOption{
    .flag = "--port",
    .kind = OptionKind::Path,
    .value_name = "PATH",
    .help = "the Dobot's serial port (e.g. /dev/ttyUSB0), or dobot-sim's pseudo-terminal"};
inline constexpr OptionSpec kInFlightOption{
    .flag = "--in-flight",
    .kind = OptionKind::Integer,
    .value_name = "N",
    .range = {1, 32, 16, 1},
    .help = "commands the client keeps queued on the arm ahead of the one running"};
inline constexpr OptionSpec kResumeOption = switch_option(
    "--resume", "continue an interrupted drawing from its journal, drawing no stroke twice");
inline constexpr OptionSpec kJournalOption{
    .flag = "--journal",
    .kind = OptionKind::Path,
    .value_name = "FILE",
    .default_text = "PROJECT.journal",
    .help = "where the drawing records each finished stroke, for --resume"};
inline constexpr OptionSpec kHomeOption =
    switch_option("--home", "home the arm before it starts (the Magician's homing run)");
inline constexpr OptionSpec kReplyTimeoutOption{
    .flag = "--reply-timeout-ms",
    .kind = OptionKind::Integer,
    .value_name = "MS",
    .unit = "ms",
    .range = {10, 60000, 1000, 1},
    .help = "how long the client waits for the arm's reply to a command before it resends"};

// Calibration (core/calibration/calibration_sheet.hpp, sheet_measure.hpp).
inline constexpr OptionSpec kDescentsOption{
    .flag = "--descents",
    .kind = OptionKind::Text,
    .value_name = "LIST",
    .default_text = "2,4,...,18 (--lag: 4,10,16)",
    .help = "the sheet's descents below the touch, in mm, comma-separated"};
inline constexpr OptionSpec kSheetProgramOption =
    path_option("--program", "FILE", "also write the sheet's robot program");
inline constexpr OptionSpec kLagOption =
    switch_option("--lag", "the brush-lag sheet: ±u, ±v strokes at each descent");
inline constexpr OptionSpec kScriptOption =
    path_option("--script", "FILE", "the probing answers from a file instead of the terminal");
inline constexpr OptionSpec kSheetOption =
    path_option("--sheet", "SHEET.json", "the sheet the photo shows (calibrate sheet's output)");
inline constexpr OptionSpec kPlotOption =
    path_option("--plot", "FIT.png", "also plot the width-descent fit");
inline constexpr OptionSpec kMarksOption =
    path_option("--marks", "MARKS.png", "also write the photo with what was measured marked");
inline constexpr OptionSpec kMaxTiltOption{
    .flag = "--max-tilt",
    .value_name = "DEG",
    .unit = "deg",
    .range = {0, 60, 30, 1},
    .help = "the steepest camera tilt the photo may have been taken at"};

// Experiments (dobot/brush_experiments.hpp).
inline constexpr OptionSpec kBrushOption =
    path_option("--brush", "TRUTH.json", "the simulated arm's hidden brush");
inline constexpr OptionSpec kPaperOption =
    path_option("--paper", "PNG", "also write the simulated arm's paper");
inline constexpr OptionSpec kPhysicalPictureOption =
    path_option("--physical", "PNG", "also write the physical preview");

// Training pairs (core/simplify/training_pairs.hpp).
inline constexpr OptionSpec kViewsOption{.flag = "--views",
                                         .kind = OptionKind::Integer,
                                         .value_name = "N",
                                         .range = {1, 100000, 8, 1},
                                         .help = "how many random views"};
inline constexpr OptionSpec kSeedOption{.flag = "--seed",
                                        .kind = OptionKind::Integer,
                                        .value_name = "S",
                                        .range = {0, 4294967295.0, 1, 1},
                                        .help = "the random views' seed"};
inline constexpr OptionSpec kPrefixOption{.flag = "--prefix",
                                          .kind = OptionKind::Text,
                                          .value_name = "NAME",
                                          .default_text = "the mesh's name",
                                          .help = "the files' name prefix"};

}  // namespace suiboku::cli
