// suiboku-cli: the headless face of Suiboku.
#include <exception>
#include <iostream>
#include <string>

#include "app/cli/arguments.hpp"
#include "app/cli/commands.hpp"
#include "core/base/error.hpp"
#include "core/base/huge_page_allocator.hpp"

namespace {

constexpr const char* kUsage =
    "usage: suiboku-cli COMMAND ...\n"
    "  lines MESH [camera] [--types oc,sc,ar,boundary,crease] [--sc-threshold X] [--ar-threshold "
    "X]\n"
    "        [--crease-angle DEG] [--no-fade] [--hidden] -o OUT.png [--svg OUT.svg] [--json "
    "OUT.json]\n"
    "  render MESH [camera] -o OUT.png\n"
    "  simplify IN.png -o OUT.png [--model PATH] [--threshold T] [--compare SIDE_BY_SIDE.png]\n"
    "  training-pairs MESH [--views N] [--seed S] [--size W[xH]] [--prefix NAME] -o DIR\n"
    "  vectorize IN.png [--mu 160] [--min-length PX] -o POLYLINES.json [--preview OUT.png]\n"
    "  paint MESH [camera] [--mu 160] [--pick auto|outside|all|none] [--detail 0.5]\n"
    "        [--simplifier neural|none]\n"
    "        [--model PATH] [--threshold T] -o PROJECT.suiboku [--rough PNG] [--simplified PNG]\n"
    "        [--preview PNG] [--timings]   (--timings: wall time per stage, on stderr)\n"
    "  info FILE (a .suiboku project or a mesh)\n"
    "  preview PROJECT -o PAINTING.png [--dpi N] [--svg PAINTING.svg]\n"
    "        [--physical [--calibration FILE] [--no-lead]]   (as the calibrated brush paints it)\n"
    "  style-sheet -o DIR [--dpi N]   (ink style swatches and lambda x T_dip grids)\n"
    "  plan PROJECT [--calibration FILE] [--order travel|artist] [--keep-direction] [--no-lead]\n"
    "        -o PROGRAM.json\n"
    "  draw PROJECT --port PATH [--calibration FILE] [--order travel|artist] [--keep-direction]\n"
    "        [--in-flight N]   (a Dobot's serial port, or dobot-sim's pseudo-terminal)\n"
    "  ports   (serial ports; likely Dobot Magicians flagged)\n"
    "  calibrate probe --port PATH -o CALIBRATION.json [--calibration FILE] [--script FILE]\n"
    "  calibrate sheet --port PATH -o SHEET.json [--calibration FILE] [--descents 2,4,...]\n"
    "        [--lag]   (--lag: the brush-lag sheet, its --descents 4,10,16 by default)\n"
    "  calibrate measure PHOTO.jpg --sheet SHEET.json -o CALIBRATION.json [--plot FIT.png]\n"
    "        [--marks MARKS.png]   (the width <-> descent fit, or the lag, from a photo of the "
    "sheet)\n"
    "  experiment turning-points --brush TRUTH.json [--calibration FILE] [-o TABLES.md]\n"
    "        [--paper PNG]   (the paper's Tables II-IV on the simulated arm's hidden brush)\n"
    "  experiment deviation PROJECT --brush TRUTH.json [--calibration FILE] [--paper PNG]\n"
    "        [--physical PNG]   (painted centre line vs plan, led and not led)\n"
    "camera: [--azimuth DEG (30)] [--elevation DEG (15)] [--distance RADII] [--fov DEG | "
    "--margin F]\n"
    "        [--ortho] [--up auto|x|-x|y|-y|z|-z]\n"
    "        | --camera FILE;  [--size W[xH]] [--save-camera FILE]\n";

}  // namespace

int main(int argc, char** argv) {
  suiboku::use_huge_pages_for_large_mats();
  const std::string command = argc > 1 ? argv[1] : "";
  try {
    if (command == "lines") return suiboku::cli::run_lines(argc, argv);
    if (command == "render") return suiboku::cli::run_render(argc, argv);
    if (command == "training-pairs") return suiboku::cli::run_training_pairs(argc, argv);
    if (command == "simplify") return suiboku::cli::run_simplify(argc, argv);
    if (command == "vectorize") return suiboku::cli::run_vectorize(argc, argv);
    if (command == "paint") return suiboku::cli::run_paint(argc, argv);
    if (command == "info") return suiboku::cli::run_info(argc, argv);
    if (command == "preview") return suiboku::cli::run_preview(argc, argv);
    if (command == "style-sheet") return suiboku::cli::run_style_sheet(argc, argv);
    if (command == "plan") return suiboku::cli::run_plan(argc, argv);
    if (command == "draw") return suiboku::cli::run_draw(argc, argv);
    if (command == "ports") return suiboku::cli::run_ports(argc, argv);
    if (command == "calibrate") return suiboku::cli::run_calibrate(argc, argv);
    if (command == "experiment") return suiboku::cli::run_experiment(argc, argv);
    if (command == "-h" || command == "--help" || command == "help") {
      std::cout << kUsage;
      return 0;
    }
    if (command == "--version") {
      std::cout << "suiboku-cli " SUIBOKU_VERSION "\n";
      return 0;
    }
    throw suiboku::cli::UsageError(command.empty() ? "no command given"
                                                   : "unknown command '" + command + "'");
  } catch (const suiboku::cli::UsageError& e) {
    std::cerr << "suiboku-cli: " << (command.empty() ? "" : command + ": ") << e.what() << '\n'
              << kUsage;
    return 2;
  } catch (const suiboku::Error& e) {
    std::cerr << "suiboku-cli: error: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "suiboku-cli: internal error: " << e.what() << '\n';
    return 1;
  }
}
