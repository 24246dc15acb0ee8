file(GLOB SUIBOKU_DOBOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(suiboku_dobot STATIC ${SUIBOKU_DOBOT_SOURCES})
target_include_directories(suiboku_dobot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(suiboku_dobot PUBLIC suiboku_core PRIVATE PkgConfig::SERIALPORT
  nlohmann_json::nlohmann_json)
target_compile_options(suiboku_dobot PRIVATE ${SUIBOKU_WARNINGS})
set_target_properties(suiboku_dobot PROPERTIES POSITION_INDEPENDENT_CODE ON)
