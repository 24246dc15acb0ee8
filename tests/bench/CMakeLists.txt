find_package(benchmark REQUIRED)
add_executable(suiboku_bench bench_lines.cpp bench_simplifier.cpp bench_vectorize.cpp bench_ink.cpp bench_planning.cpp
  bench_dobot.cpp)
target_link_libraries(suiboku_bench PRIVATE suiboku_test_support suiboku_dobot benchmark::benchmark)
add_dependencies(suiboku_bench dobot-sim)
target_compile_options(suiboku_bench PRIVATE ${SUIBOKU_WARNINGS})
