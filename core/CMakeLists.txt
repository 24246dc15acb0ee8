add_library(suiboku_core STATIC
  atomic_file.cpp
  brush_model.cpp
  brush_stroke.cpp
  bspline.cpp
  calibration.cpp
  camera.cpp
  camera_io.cpp
  corners.cpp
  curvature.cpp
  depth_buffer.cpp
  descent_fit.cpp
  draw_journal.cpp
  file_hash.cpp
  image_io.cpp
  ink_model.cpp
  ink_painting.cpp
  kinematics.cpp
  line_chaining.cpp
  line_filters.cpp
  lines.cpp
  lines_io.cpp
  mesh.cpp
  mesh_io.cpp
  mesh_smoothing.cpp
  paint_pipeline.cpp
  painting_svg.cpp
  paper.cpp
  program_io.cpp
  polyline2d.cpp
  polylines_io.cpp
  project.cpp
  project_painting.cpp
  raster.cpp
  robot_paper.cpp
  robot_program.cpp
  resume.cpp
  shading.cpp
  silhouette.cpp
  simplifier.cpp
  skeleton_chains.cpp
  stroke_edits.cpp
  stroke_fit.cpp
  stroke_order.cpp
  strokes.cpp
  thickness.cpp
  text_file.cpp
  thinning.cpp
  training_pairs.cpp
  trapezoid.cpp
  vectorize.cpp
  visibility.cpp
)
target_include_directories(suiboku_core PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(suiboku_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(suiboku_core
  PUBLIC Eigen3::Eigen ${OpenCV_LIBS}
  PRIVATE assimp::assimp nlohmann_json::nlohmann_json OpenSSL::Crypto NLopt::nlopt)
target_compile_options(suiboku_core PRIVATE ${SUIBOKU_WARNINGS})
set_target_properties(suiboku_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
