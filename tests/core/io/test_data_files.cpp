#include "core/io/data_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using namespace suiboku;

// The test executable lives in the build tree: the installed candidate (beside it, under
// ../share/suiboku) does not exist there, so the source tree's copy is found.
TEST(DataFiles, InstalledLocationFirstThenTheSourceTree) {
  const auto candidates = data_file_candidates("models/bunny.ply");
  ASSERT_EQ(candidates.size(), 2u);
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe");
  EXPECT_EQ(
      candidates[0],
      (exe.parent_path() / ".." / "share" / "suiboku" / "models" / "bunny.ply").lexically_normal());
  EXPECT_EQ(candidates[1], std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply");
}

TEST(DataFiles, FindsTheShippedModelAndCalibration) {
  EXPECT_EQ(std::filesystem::path(default_model_path()),
            std::filesystem::path(SUIBOKU_MODELS_DIR) / "simplifier.onnx");
  EXPECT_TRUE(std::filesystem::exists(default_calibration_path()));
  EXPECT_EQ(std::filesystem::path(default_calibration_path()).filename(), "calibration.json");
}

// Nowhere found: the installed path, so the error that follows names where it was expected.
TEST(DataFiles, MissingEverywhereNamesTheInstalledPath) {
  const auto candidates = data_file_candidates("models/no-such-model.onnx");
  EXPECT_EQ(data_file("models/no-such-model.onnx"), candidates.front());
}

TEST(DataFiles, FindsTheUserGuideInTheSourceTree) {
  EXPECT_EQ(doc_file("docs/user-guide.md"),
            std::filesystem::path(SUIBOKU_MODELS_DIR).parent_path() / "docs" / "user-guide.md");
}
