add_executable(suiboku-cli
  cli/main.cpp
  cli/arguments.cpp
  cli/camera_options.cpp
  cli/command_lines.cpp
  cli/command_render.cpp

)
target_link_libraries(suiboku-cli PRIVATE suiboku_core)
target_compile_options(suiboku-cli PRIVATE ${SUIBOKU_WARNINGS})
