// The suiboku-cli commands. Each returns the process exit status; errors are thrown
// (suiboku::Error: status 1, UsageError: status 2) and reported by main().
#pragma once

namespace suiboku::cli {

int run_lines(int argc, char** argv);           // suiboku-cli lines MESH ... -o OUT.png
int run_render(int argc, char** argv);          // suiboku-cli render MESH ... -o OUT.png
int run_training_pairs(int argc, char** argv);  // suiboku-cli training-pairs MESH ... -o DIR
int run_simplify(int argc, char** argv);        // suiboku-cli simplify IN.png -o OUT.png
int run_vectorize(int argc, char** argv);       // suiboku-cli vectorize IN.png -o OUT.json
int run_paint(int argc, char** argv);           // suiboku-cli paint MESH ... -o OUT.suiboku
int run_info(int argc, char** argv);            // suiboku-cli info FILE
int run_preview(int argc, char** argv);         // suiboku-cli preview PROJECT -o OUT.png
int run_style_sheet(int argc, char** argv);     // suiboku-cli style-sheet -o DIR
int run_plan(int argc, char** argv);            // suiboku-cli plan PROJECT -o PROGRAM.json
int run_draw(int argc, char** argv);            // suiboku-cli draw PROJECT --port PATH
int run_ports(int argc, char** argv);           // suiboku-cli ports
int run_calibrate(int argc, char** argv);       // suiboku-cli calibrate sheet|measure|probe
int run_probe(int argc, char** argv);           // suiboku-cli calibrate probe --port PATH
int run_experiment(int argc, char** argv);      // suiboku-cli experiment turning-points|deviation

}  // namespace suiboku::cli
