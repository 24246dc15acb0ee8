find_package(benchmark REQUIRED)
add_executable(suiboku_bench bench_lines.cpp bench_simplifier.cpp bench_vectorize.cpp bench_ink.cpp bench_planning.cpp
  bench_strokes.cpp
  bench_dobot.cpp)
target_link_libraries(suiboku_bench PRIVATE suiboku_test_support suiboku_dobot benchmark::benchmark)
add_dependencies(suiboku_bench dobot-sim)
target_compile_options(suiboku_bench PRIVATE ${SUIBOKU_WARNINGS})

if(SUIBOKU_BUILD_GUI)
  # The desktop application's responsiveness (its own main: a QApplication on the offscreen
  # platform).
  add_executable(suiboku_ui_bench bench_ui.cpp)
  set_target_properties(suiboku_ui_bench PROPERTIES AUTOMOC ON)
  target_link_libraries(suiboku_ui_bench PRIVATE suiboku_ui suiboku_test_support Qt6::Test
    benchmark::benchmark)
  target_compile_options(suiboku_ui_bench PRIVATE ${SUIBOKU_WARNINGS})
endif()

# The scaling benchmarks and their mesh maker / memory meter (CGAL's edge collapse makes
# the small sizes; header-only, used here only).
find_package(CGAL REQUIRED)
add_library(suiboku_scaling_meshes STATIC scaling_meshes.cpp)
target_link_libraries(suiboku_scaling_meshes PUBLIC suiboku_test_support PRIVATE CGAL::CGAL)
target_compile_options(suiboku_scaling_meshes PRIVATE ${SUIBOKU_WARNINGS})
add_executable(suiboku_scaling_bench bench_scaling.cpp)
target_link_libraries(suiboku_scaling_bench PRIVATE suiboku_scaling_meshes benchmark::benchmark)
target_compile_options(suiboku_scaling_bench PRIVATE ${SUIBOKU_WARNINGS})
add_executable(suiboku_scaling_tool scaling_tool.cpp)
target_link_libraries(suiboku_scaling_tool PRIVATE suiboku_scaling_meshes)
target_compile_options(suiboku_scaling_tool PRIVATE ${SUIBOKU_WARNINGS})
