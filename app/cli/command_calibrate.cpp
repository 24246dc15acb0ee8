// suiboku-cli calibrate sheet --port PATH -o SHEET.json [--calibration FILE] [--descents LIST]
//   [--lag] [--program OUT.json] [--home]
// suiboku-cli calibrate measure PHOTO --sheet SHEET.json -o CALIBRATION.json [--plot FIT.png]
//   [--marks MARKS.png] [--max-tilt DEG]
// The width ↔ descent calibration of paper §VI.B (Table I) on an arm: `sheet` paints the
// test sheet (core/calibration/calibration_sheet.hpp) and writes its description once it is
// painted; `measure` reads a phone's photo of it (core/calibration/sheet_measure.hpp), prints each
// stroke's width and residual, the fit w, b, R² and the monotone table, and writes the calibration
// that painted the sheet with the measured descent table and its monotone table, which the planner
// then paints by (and the fit plot, the detected marks).
// `sheet --lag` paints the lag sheet instead (--descents: its three lag descents, 4, 10
// and 16 mm by default), painted with the widths calibrated; `measure` on it prints each straight
// stroke's width and lag, the fit ℓ = lag_mm + lag_per_mm · δ with its RMS residual, and writes
// the calibration with that brush_lag (the widths as they were; --plot: the lag plot).
#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/cli/arguments.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command_outputs.hpp"
#include "app/cli/commands.hpp"
#include "core/base/error.hpp"
#include "core/calibration/calibration_sheet.hpp"
#include "core/calibration/sheet_measure.hpp"
#include "core/figures/calibration_plots.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/data_files.hpp"
#include "core/io/image_io.hpp"
#include "core/io/text_file.hpp"
#include "dobot/draw_session.hpp"

namespace suiboku::cli {
namespace {

std::vector<double> descents(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end || !std::isfinite(v))
      throw UsageError("--descents: '" + text + "' must be numbers separated by commas");
    out.push_back(v);
  }
  return out;
}

}  // namespace

int run_calibrate_sheet(const Arguments& args) {
  if (!args.positional().empty()) throw UsageError("calibrate sheet takes no file");
  const std::string port = args.required(kPortOption), out = args.required(kOutputOption);
  CommandOutputs outputs(args, {"-o", "--program"}, {"--calibration"});
  const Calibration c =
      load_calibration(args.value(kCalibrationOption).value_or(default_calibration_path()));
  SheetOptions o;
  o.lag = args.has(kLagOption);
  if (const auto d = args.value(kDescentsOption))
    (o.lag ? o.lag_descents_mm : o.descents_mm) = descents(*d);
  const CalibrationSheet sheet = layout_calibration_sheet(c, o);
  const RobotProgram program = calibration_sheet_program(sheet);
  if (const auto p = args.value(kSheetProgramOption))
    write_file_atomically(*p, program_to_json(program));
  dobot::DrawSessionOptions options;
  options.journal = out + ".journal";
  options.home = args.has(kHomeOption);
  const auto link = dobot::open_link(port);
  const dobot::DrawSessionResult r = dobot::run_draw_session(*link, program, c, options);
  if (r.outcome != dobot::DrawOutcome::Finished)
    throw Error("the test sheet was not finished on " + port + "; nothing written");
  write_file_atomically(out, sheet_to_json(sheet));
  outputs.commit();
  const auto& strokes = o.lag ? sheet.lag_strokes : sheet.strokes;
  std::cout << "painted the " << (o.lag ? "lag" : "test") << " sheet on " << port << ": "
            << strokes.size() << (o.lag ? " straight strokes (+u, -u, +v, -v)" : " strokes")
            << " at descents";
  for (std::size_t i = 0; i < strokes.size(); i += o.lag ? 4 : 1)
    std::cout << ' ' << strokes[i].descent_mm;
  std::cout << " mm, 4 marks, the test curve (" << program.summary.time_s << " s); wrote " << out
            << "\nphotograph it from above, upright, then: suiboku-cli calibrate measure "
               "PHOTO.jpg --sheet "
            << out << " -o calibration.json --plot fit.png\n";
  return 0;
}

namespace {

void print_lag(const SheetMeasurement& m) {
  std::cout << "lag strokes: descent_mm  direction  width_mm  lag_mm\n";
  for (const LagMeasure& l : m.lags)
    std::cout << std::setw(23) << l.descent_mm << std::setw(11) << l.direction << std::setw(10)
              << l.width_mm << std::setw(8) << l.lag_mm << '\n';
  std::cout << "lag fit: lag = lag_mm + lag_per_mm * descent: lag_mm = " << m.lag.lag_mm
            << ", lag_per_mm = " << m.lag.lag_per_mm << ", RMS residual " << m.lag.rms_mm
            << " mm over " << m.lags.size() << " strokes\n";
  if (m.lag.relax_measured)
    std::cout << "relax_ratio " << m.lag.relax_ratio << " from the turning-point curve ("
              << m.lag.curve_columns << " columns; its best trail " << m.lag.curve_lag_mm
              << " mm, RMS distance " << m.lag.curve_rms_mm << " mm)\n";
  else
    std::cout << "relax_ratio 1.000: the turning-point curve could not be read (the planner's "
                 "default)\n";
  std::cout << "the calibration's widths are kept; its brush_lag is the fit\n";
}

void print_measurement(const SheetMeasurement& m, std::size_t kept, std::size_t monotone) {
  std::cout << std::fixed << std::setprecision(3) << "marks:";
  for (const FoundMark& f : m.marks)
    std::cout << ' ' << f.name << " (" << std::setprecision(0) << f.photo_px.x << ", "
              << f.photo_px.y << ")" << std::setprecision(3);
  std::cout << "; perspective " << std::setprecision(1) << m.tilt_deg << " deg\n"
            << std::setprecision(3);
  if (m.strokes.empty()) return print_lag(m);
  std::cout << "descent_mm  width_mm  residual_mm  monotone_width_mm\n";
  for (std::size_t i = 0; i < m.strokes.size(); ++i)
    std::cout << std::setw(10) << m.strokes[i].descent_mm << std::setw(10) << m.strokes[i].width_mm
              << std::setw(13) << m.residuals_mm[i] << std::setw(19) << m.monotone[i].width_mm
              << '\n';
  std::cout << "fit h - h_tip = w t + b: w = " << m.fit.w << ", b = " << m.fit.b
            << ", R2 = " << m.fit.r2 << '\n';
  if (kept < m.strokes.size())
    std::cout << "the calibration keeps " << kept << " of " << m.strokes.size()
              << " pairs (a deeper stroke no wider than the one before is dropped: the brush "
                 "saturates there)\n";
  std::cout << "the planner paints by the monotone table (" << monotone
            << " entries once equal widths are merged), interpolated between its entries\n";
}

}  // namespace

int run_calibrate_measure(const Arguments& args) {
  if (args.positional().size() != 1) throw UsageError("calibrate measure needs one PHOTO");
  const std::string photo_path = args.positional()[0], sheet_path = args.required(kSheetOption),
                    out = args.required(kOutputOption);
  CommandOutputs outputs(args, {"-o", "--plot", "--marks"}, {"--sheet"});
  const CalibrationSheet sheet = parse_sheet(read_text_file(sheet_path), sheet_path);
  const cv::Mat photo = read_color_image(photo_path);
  MeasureOptions o;
  o.max_tilt_deg = args.number(kMaxTiltOption).value_or(o.max_tilt_deg);
  const SheetMeasurement m =
      naming_file(photo_path, [&] { return measure_sheet(photo, sheet, o); });
  const Calibration c = naming_file(photo_path, [&] { return measured_calibration(sheet, m); });
  write_file_atomically(out, calibration_to_json(c));
  if (const auto plot = args.value(kPlotOption))
    write_png(*plot, sheet.strokes.empty() ? lag_plot(m) : fit_plot(m));
  if (const auto marks = args.value(kMarksOption))
    write_png(*marks, marks_overlay(photo, m, sheet));
  outputs.commit();
  print_measurement(m, c.descent_table.size(), c.monotone_table.size());
  std::cout << "wrote " << out << "\n";
  return 0;
}

}  // namespace suiboku::cli
