// The suiboku-cli commands, each run on its parsed arguments (app/cli/command_specs.hpp declares
// what each takes). Each returns the process exit status; errors are thrown (suiboku::Error:
// status 1, UsageError: status 2) and reported by main().
#pragma once

#include "app/cli/arguments.hpp"

namespace suiboku::cli {

int run_lines(const Arguments& args);              // lines MESH ... -o OUT.png
int run_render(const Arguments& args);             // render MESH ... -o OUT.png
int run_training_pairs(const Arguments& args);     // training-pairs MESH ... -o DIR
int run_simplify(const Arguments& args);           // simplify IN.png -o OUT.png
int run_vectorize(const Arguments& args);          // vectorize IN.png -o OUT.json
int run_paint(const Arguments& args);              // paint MESH ... -o OUT.suiboku
int run_info(const Arguments& args);               // info FILE
int run_preview(const Arguments& args);            // preview PROJECT -o OUT.png
int run_style_sheet(const Arguments& args);        // style-sheet -o DIR
int run_plan(const Arguments& args);               // plan PROJECT -o PROGRAM.json
int run_draw(const Arguments& args);               // draw PROJECT --port PATH
int run_ports(const Arguments& args);              // ports
int run_calibrate_probe(const Arguments& args);    // calibrate probe --port PATH -o FILE
int run_calibrate_sheet(const Arguments& args);    // calibrate sheet --port PATH -o SHEET.json
int run_calibrate_measure(const Arguments& args);  // calibrate measure PHOTO --sheet S -o FILE
int run_experiment_turning_points(const Arguments& args);  // experiment turning-points
int run_experiment_deviation(const Arguments& args);       // experiment deviation PROJECT

}  // namespace suiboku::cli
