add_library(suiboku_dobot STATIC
  protocol.cpp
  pty.cpp
  sim_engine.cpp
  sim_faults.cpp
  sim_painter.cpp
  sim_session.cpp
  transport.cpp
  client.cpp
  draw_session.cpp
  program_frames.cpp
)
target_include_directories(suiboku_dobot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(suiboku_dobot PUBLIC suiboku_core PRIVATE PkgConfig::SERIALPORT
  nlohmann_json::nlohmann_json)
target_compile_options(suiboku_dobot PRIVATE ${SUIBOKU_WARNINGS})
set_target_properties(suiboku_dobot PROPERTIES POSITION_INDEPENDENT_CODE ON)
