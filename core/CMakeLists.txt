# One folder per pipeline stage (README "Layout"); every .cpp under them is part of the library.
file(GLOB_RECURSE SUIBOKU_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(suiboku_core STATIC ${SUIBOKU_CORE_SOURCES})
target_include_directories(suiboku_core PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(suiboku_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# Only the OpenCV modules the product uses: imgcodecs and ximgproc alone load 139 and 146 shared
# libraries, 0.2 s of every process start (images go through libpng and TurboJPEG:
# core/io/image_io.cpp); the tests link them to check against.
target_link_libraries(suiboku_core
  PUBLIC Eigen3::Eigen opencv_core opencv_imgproc opencv_dnn
  PRIVATE assimp::assimp nlohmann_json::nlohmann_json OpenSSL::Crypto NLopt::nlopt
          PkgConfig::PNG PkgConfig::TURBOJPEG)
target_compile_options(suiboku_core PRIVATE ${SUIBOKU_WARNINGS})
set_target_properties(suiboku_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Where the shipped data lies (installed, relative to the executable; else the source tree): set
# on this one file so that moving the install layout recompiles nothing else.
set_source_files_properties(io/data_files.cpp PROPERTIES COMPILE_DEFINITIONS
  "SUIBOKU_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}\";SUIBOKU_INSTALL_DATA_DIR_FROM_BIN=\"${SUIBOKU_INSTALL_DATA_DIR_FROM_BIN}\";SUIBOKU_INSTALL_DOC_DIR_FROM_BIN=\"${SUIBOKU_INSTALL_DOC_DIR_FROM_BIN}\"")
