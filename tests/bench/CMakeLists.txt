find_package(benchmark REQUIRED)
add_executable(suiboku_bench bench_lines.cpp bench_simplifier.cpp bench_vectorize.cpp bench_ink.cpp bench_planning.cpp)
target_link_libraries(suiboku_bench PRIVATE suiboku_test_support benchmark::benchmark)
target_compile_options(suiboku_bench PRIVATE ${SUIBOKU_WARNINGS})
