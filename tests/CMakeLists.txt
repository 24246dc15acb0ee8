find_package(GTest REQUIRED)
include(GoogleTest)

add_library(suiboku_test_support STATIC support/shapes.cpp support/strokes.cpp support/temp_dir.cpp
  support/line_sets.cpp
  support/mesh_files.cpp
  support/projects.cpp
  support/sim_process.cpp)
target_include_directories(suiboku_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(suiboku_test_support PUBLIC suiboku_core GTest::gtest opencv_imgcodecs
  opencv_ximgproc)
target_compile_options(suiboku_test_support PRIVATE ${SUIBOKU_WARNINGS})
target_compile_definitions(suiboku_test_support PUBLIC
  SUIBOKU_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  SUIBOKU_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SUIBOKU_CLI="$<TARGET_FILE:suiboku-cli>"
  SUIBOKU_DOBOT_SIM="$<TARGET_FILE:dobot-sim>"
  SUIBOKU_DOBOT_MITM="$<TARGET_FILE:dobot-mitm>")

# The link's man-in-the-middle (byte drops, bit flips, held-back replies), independent of
# dobot-sim's own faults: the end-to-end link tests and scripts/link_faults.sh run it.
add_executable(dobot-mitm support/dobot_mitm.cpp)
target_link_libraries(dobot-mitm PRIVATE suiboku_dobot)
target_compile_options(dobot-mitm PRIVATE ${SUIBOKU_WARNINGS})

if(SUIBOKU_BUILD_TESTS)
  # Mirrors core/: tests/core/STAGE/test_MODULE.cpp for core/STAGE/MODULE.hpp.
  file(GLOB_RECURSE SUIBOKU_CORE_TEST_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/core/*/test_*.cpp)
  add_executable(suiboku_core_tests ${SUIBOKU_CORE_TEST_SOURCES})
  target_link_libraries(suiboku_core_tests PRIVATE suiboku_test_support GTest::gtest_main
    nlohmann_json::nlohmann_json)
  target_compile_options(suiboku_core_tests PRIVATE ${SUIBOKU_WARNINGS})
  gtest_discover_tests(suiboku_core_tests DISCOVERY_TIMEOUT 60)

  file(GLOB SUIBOKU_DOBOT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dobot/test_*.cpp)
  add_executable(suiboku_dobot_tests ${SUIBOKU_DOBOT_TEST_SOURCES})
  target_link_libraries(suiboku_dobot_tests PRIVATE suiboku_dobot suiboku_test_support
    GTest::gtest_main nlohmann_json::nlohmann_json)
  add_dependencies(suiboku_dobot_tests dobot-sim dobot-mitm)
  target_compile_options(suiboku_dobot_tests PRIVATE ${SUIBOKU_WARNINGS})
  gtest_discover_tests(suiboku_dobot_tests DISCOVERY_TIMEOUT 60)

  add_executable(suiboku_cli_tests cli/test_cli.cpp cli/test_cli_calibrate.cpp
    cli/test_cli_brush_lag.cpp cli/test_cli_options.cpp cli/test_cli_brush_battery.cpp
    cli/paper_compare.cpp)
  target_link_libraries(suiboku_cli_tests PRIVATE suiboku_test_support suiboku_cli_commands
    GTest::gtest_main)
  target_compile_options(suiboku_cli_tests PRIVATE ${SUIBOKU_WARNINGS})
  target_compile_definitions(suiboku_cli_tests PRIVATE SUIBOKU_MAN_DIR="${CMAKE_BINARY_DIR}/man"
    SUIBOKU_VERSION="${PROJECT_VERSION}")
  # The man pages the options test reads (cmake/install.cmake).
  add_dependencies(suiboku_cli_tests suiboku-cli dobot-sim dobot-mitm suiboku_man_pages)
  gtest_discover_tests(suiboku_cli_tests DISCOVERY_TIMEOUT 60)


  # A bounded libFuzzer run of the Dobot frame parser (clang, ASan + UBSan); docs/benchmarks.md
  # reports a long one.
  add_test(NAME dobot_parser_fuzz COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh 100000)
  set_tests_properties(dobot_parser_fuzz PROPERTIES TIMEOUT 300
    ENVIRONMENT "FUZZ_BUILD_DIR=${CMAKE_BINARY_DIR}/fuzz")

  # Bounded libFuzzer runs of core's readers (the mesh loader's checks and the whole
  # forked load, project, calibration and program parsers, ONNX loading): about a minute of
  # fuzzing after a few minutes of sanitizer build (cached by ccache); docs/benchmarks.md
  # reports the long runs.
  option(SUIBOKU_FUZZ_CORE_READERS "ctest runs scripts/fuzz_core.sh (sanitizer build)" ON)
  if(SUIBOKU_FUZZ_CORE_READERS)
    add_test(NAME core_readers_fuzz COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz_core.sh 3000)
    set_tests_properties(core_readers_fuzz PROPERTIES TIMEOUT 1800
      ENVIRONMENT "FUZZ_BUILD_DIR=${CMAKE_BINARY_DIR}/fuzz;SUIBOKU_CLI=$<TARGET_FILE:suiboku-cli>;FUZZ_MESH_LOADER_RUNS=300")
  endif()
  # The seeded mutation corpus through the CLI (docs/benchmarks.md).
  add_test(NAME mutation_corpus COMMAND /usr/bin/python3
    ${CMAKE_CURRENT_SOURCE_DIR}/corpus/mutate_corpus.py $<TARGET_FILE:suiboku-cli>
    --meshes 200 --projects 200 --seed 16)
  set_tests_properties(mutation_corpus PROPERTIES TIMEOUT 900)

  # CI checks the code's shape: every tracked source formatted, no production function over 60
  # lines (the allow-list names the ones still waiting for their owners' split).
  add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)
  add_test(NAME function_length_check
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_function_length.py
      --root ${PROJECT_SOURCE_DIR} --allow ${PROJECT_SOURCE_DIR}/scripts/function_length_allow.txt
      ${PROJECT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR}/dobot ${PROJECT_SOURCE_DIR}/ui
      ${PROJECT_SOURCE_DIR}/app)
  add_test(NAME function_length_check_self_test
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_function_length.py --self-test)
  # The largest headers of core/ and dobot/ open with an Inputs / Outputs / Errors block.
  add_test(NAME header_blocks_check
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_header_blocks.py
      --root ${PROJECT_SOURCE_DIR})
  add_test(NAME header_blocks_check_self_test
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_header_blocks.py --self-test)

  # The training script must not rot: a few iterations on a tiny generated set, in a temp dir.
  add_test(NAME simplifier_training_smoke
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/train/smoke_test.sh $<TARGET_FILE:suiboku-cli>)
  set_tests_properties(simplifier_training_smoke PROPERTIES TIMEOUT 300)
endif()

if(SUIBOKU_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(SUIBOKU_BUILD_TESTS AND SUIBOKU_BUILD_GUI)
  # The desktop application's widgets, driven on the offscreen platform: one QtTest executable
  # (and one ctest entry) per tests/ui/test_MODULE.cpp, mirroring ui/MODULE.hpp.
  file(GLOB SUIBOKU_UI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/test_*.cpp)
  foreach(source ${SUIBOKU_UI_TEST_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    set(target suiboku_ui_${name})
    add_executable(${target} ${source})
    set_target_properties(${target} PROPERTIES AUTOMOC ON)
    target_link_libraries(${target} PRIVATE suiboku_ui suiboku_test_support Qt6::Test)
    add_dependencies(${target} suiboku-cli)  # test_extract_job compares the CLI's project file
    target_compile_options(${target} PRIVATE ${SUIBOKU_WARNINGS})
    add_test(NAME ${target} COMMAND ${target})
    set_tests_properties(${target} PROPERTIES TIMEOUT 600
      ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime")
  endforeach()
  # Closing the window while an extraction of 2 million faces runs ends the process.
  add_test(NAME suiboku_gui_exits_while_extracting COMMAND /usr/bin/python3
    ${CMAKE_CURRENT_SOURCE_DIR}/app/exit_while_extracting.py $<TARGET_FILE:suiboku>)
  set_tests_properties(suiboku_gui_exits_while_extracting PROPERTIES TIMEOUT 120)
  # --help and --version print and exit without a display (and without opening a window).
  add_test(NAME suiboku_gui_version COMMAND env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM
    $<TARGET_FILE:suiboku> --version)
  set_tests_properties(suiboku_gui_version PROPERTIES
    PASS_REGULAR_EXPRESSION "^suiboku ${PROJECT_VERSION}\n$" TIMEOUT 30)
  add_test(NAME suiboku_gui_help COMMAND env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM
    $<TARGET_FILE:suiboku> --help)
  set_tests_properties(suiboku_gui_help PROPERTIES
    PASS_REGULAR_EXPRESSION "Usage: .*suiboku \\[options\\] \\[FILE\\]" TIMEOUT 30)
  # The desktop install (cmake/install.cmake): the installed programs run from a temporary,
  # moved prefix; cpack builds the Debian package and dpkg reads it.
  add_test(NAME install_tree COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh
    ${CMAKE_BINARY_DIR} ${PROJECT_VERSION})
  set_tests_properties(install_tree PROPERTIES TIMEOUT 300)
  # Core's stages include only earlier stages (core/CMakeLists.txt), checked by the compiler.
  string(REPLACE ";" " " stage_list "${SUIBOKU_CORE_STAGES}")
  set(stage_system_includes)
  foreach(dir ${OpenCV_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})
    list(APPEND stage_system_includes -isystem ${dir})
  endforeach()
  add_test(NAME stage_order COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/core/stage_order_check.sh
    ${CMAKE_CXX_COMPILER} ${CMAKE_BINARY_DIR}/core_stages "${stage_list}"
    ${stage_system_includes})
  # The docs read whole in the source tree (install_tree checks the installed one).
  add_test(NAME doc_links COMMAND /usr/bin/python3
    ${CMAKE_CURRENT_SOURCE_DIR}/install/check_doc_links.py ${PROJECT_SOURCE_DIR})
  add_test(NAME debian_package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/deb_test.sh
    ${CMAKE_BINARY_DIR})
  set_tests_properties(debian_package PROPERTIES TIMEOUT 300)
endif()
