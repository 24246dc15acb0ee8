// The suiboku-cli commands. Each returns the process exit status; errors are thrown
// (suiboku::Error: status 1, UsageError: status 2) and reported by main().
#pragma once

namespace suiboku::cli {

int run_lines(int argc, char** argv);   // suiboku-cli lines MESH ... -o OUT.png
int run_render(int argc, char** argv);  // suiboku-cli render MESH ... -o OUT.png

}  // namespace suiboku::cli
