// Where Suiboku's shipped data (models/, resources/) lies. An installed executable
// (PREFIX/bin/suiboku-cli) finds it in PREFIX/share/suiboku/ (GNUInstallDirs, relative to the
// executable, so an installed tree can move); one run from its build tree finds the source tree
// it was built from. The first candidate that exists wins; when none does, the installed path is
// returned, so the error that follows names where the file was expected.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace suiboku {

// The candidates for `relative` (e.g. "models/simplifier.onnx"), in order: beside the running
// executable's installed data directory, then the source tree.
std::vector<std::filesystem::path> data_file_candidates(const std::filesystem::path& relative);
std::filesystem::path data_file(const std::filesystem::path& relative);

// The documentation (README.md, docs/…): PREFIX/share/doc/suiboku/ when installed, else the
// source tree.
std::filesystem::path doc_file(const std::filesystem::path& relative);

// The shipped simplifier and calibration (the CLI's and the GUI's defaults).
std::string default_model_path();
std::string default_calibration_path();

}  // namespace suiboku
