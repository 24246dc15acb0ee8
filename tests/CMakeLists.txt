find_package(GTest REQUIRED)
include(GoogleTest)

add_library(suiboku_test_support STATIC support/shapes.cpp support/strokes.cpp support/temp_dir.cpp
  support/sim_process.cpp)
target_include_directories(suiboku_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(suiboku_test_support PUBLIC suiboku_core GTest::gtest)
target_compile_options(suiboku_test_support PRIVATE ${SUIBOKU_WARNINGS})
target_compile_definitions(suiboku_test_support PUBLIC
  SUIBOKU_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  SUIBOKU_CLI="$<TARGET_FILE:suiboku-cli>"
  SUIBOKU_DOBOT_SIM="$<TARGET_FILE:dobot-sim>")

if(SUIBOKU_BUILD_TESTS)
  add_executable(suiboku_core_tests
    core/test_atomic_file.cpp
    core/test_brush_model.cpp
    core/test_draw_journal.cpp
    core/test_calibration.cpp
    core/test_camera.cpp
    core/test_corners.cpp
    core/test_curvature.cpp
    core/test_line_chaining.cpp
    core/test_ink_painting.cpp
    core/test_kinematics.cpp
    core/test_lines.cpp
    core/test_mesh.cpp
    core/test_planning.cpp
    core/test_project.cpp
    core/test_raster.cpp
    core/test_resume.cpp
    core/test_robot_program.cpp
    core/test_shading.cpp
    core/test_silhouette.cpp
    core/test_simplifier.cpp
    core/test_stroke_edits.cpp
    core/test_stroke_fit.cpp
    core/test_thickness.cpp
    core/test_training_pairs.cpp
    core/test_vectorize.cpp
    core/test_visibility.cpp
  )
  target_link_libraries(suiboku_core_tests PRIVATE suiboku_test_support GTest::gtest_main
    nlohmann_json::nlohmann_json)
  target_compile_options(suiboku_core_tests PRIVATE ${SUIBOKU_WARNINGS})
  gtest_discover_tests(suiboku_core_tests DISCOVERY_TIMEOUT 60)

  add_executable(suiboku_dobot_tests dobot/test_protocol.cpp dobot/test_sim_engine.cpp
    dobot/test_dobot_sim_pty.cpp dobot/test_client.cpp dobot/test_sim_faults.cpp
    dobot/test_sim_painter.cpp)
  target_link_libraries(suiboku_dobot_tests PRIVATE suiboku_dobot suiboku_test_support
    GTest::gtest_main nlohmann_json::nlohmann_json)
  add_dependencies(suiboku_dobot_tests dobot-sim)
  target_compile_options(suiboku_dobot_tests PRIVATE ${SUIBOKU_WARNINGS})
  gtest_discover_tests(suiboku_dobot_tests DISCOVERY_TIMEOUT 60)

  add_executable(suiboku_cli_tests cli/test_cli.cpp)
  target_link_libraries(suiboku_cli_tests PRIVATE suiboku_test_support GTest::gtest_main)
  target_compile_options(suiboku_cli_tests PRIVATE ${SUIBOKU_WARNINGS})
  add_dependencies(suiboku_cli_tests suiboku-cli dobot-sim)
  gtest_discover_tests(suiboku_cli_tests DISCOVERY_TIMEOUT 60)


  # A bounded libFuzzer run of the Dobot frame parser (clang, ASan + UBSan); docs/benchmarks.md
  # reports a long one.
  add_test(NAME dobot_parser_fuzz COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh 100000)
  set_tests_properties(dobot_parser_fuzz PROPERTIES TIMEOUT 300
    ENVIRONMENT "FUZZ_BUILD_DIR=${CMAKE_BINARY_DIR}/fuzz")

  # The training script must not rot: a few iterations on a tiny generated set, in a temp dir.
  add_test(NAME simplifier_training_smoke
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/train/smoke_test.sh $<TARGET_FILE:suiboku-cli>)
  set_tests_properties(simplifier_training_smoke PROPERTIES TIMEOUT 300)
endif()

if(SUIBOKU_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(SUIBOKU_BUILD_TESTS)
  # The desktop application's widgets, driven on the offscreen platform.
  add_executable(suiboku_ui_tests ui/test_main_window.cpp)
  set_target_properties(suiboku_ui_tests PROPERTIES AUTOMOC ON)
  target_link_libraries(suiboku_ui_tests PRIVATE suiboku_ui suiboku_test_support Qt6::Test)
  target_compile_options(suiboku_ui_tests PRIVATE ${SUIBOKU_WARNINGS})
  add_test(NAME suiboku_ui_tests COMMAND suiboku_ui_tests)
  set_tests_properties(suiboku_ui_tests PROPERTIES TIMEOUT 600
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime")
  # --help and --version print and exit without a display (and without opening a window).
  add_test(NAME suiboku_gui_version COMMAND env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM
    $<TARGET_FILE:suiboku> --version)
  set_tests_properties(suiboku_gui_version PROPERTIES
    PASS_REGULAR_EXPRESSION "^suiboku ${PROJECT_VERSION}\n$" TIMEOUT 30)
  add_test(NAME suiboku_gui_help COMMAND env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM
    $<TARGET_FILE:suiboku> --help)
  set_tests_properties(suiboku_gui_help PROPERTIES
    PASS_REGULAR_EXPRESSION "Usage: .*suiboku \\[options\\] \\[FILE\\]" TIMEOUT 30)
endif()
