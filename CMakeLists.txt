cmake_minimum_required(VERSION 3.25)
project(Suiboku VERSION 0.1.0 LANGUAGES CXX)

option(SUIBOKU_BUILD_TESTS "Build the unit and integration tests" ON)
option(SUIBOKU_BUILD_BENCHMARKS "Build the Google Benchmark suite in tests/bench" ON)
# OFF: the headless programs alone (suiboku-cli, dobot-sim), without Qt; the GUI, its tests and
# the desktop package need it ON.
option(SUIBOKU_BUILD_GUI "Build the desktop application (needs Qt 6)" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Warnings are errors in project code (third-party headers come in as SYSTEM).
set(SUIBOKU_WARNINGS -Wall -Wextra -Wpedantic -Werror)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenSSL 3 REQUIRED)
find_package(NLopt 2.7 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SERIALPORT REQUIRED IMPORTED_TARGET libserialport)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs dnn ximgproc)
if(SUIBOKU_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Concurrent Test LinguistTools)
endif()

# Install layout (GNUInstallDirs): executables in bin/, the shipped data (models/, resources/) in
# share/suiboku/, found relative to the executable (core/io/data_files.hpp).
include(GNUInstallDirs)
set(SUIBOKU_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/suiboku)
set(SUIBOKU_INSTALL_DOCDIR ${CMAKE_INSTALL_DATAROOTDIR}/doc/suiboku)
file(RELATIVE_PATH SUIBOKU_INSTALL_DATA_DIR_FROM_BIN
  ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/suiboku)
file(RELATIVE_PATH SUIBOKU_INSTALL_DOC_DIR_FROM_BIN
  ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATAROOTDIR}/doc/suiboku)

# core/'s stages in pipeline order: each a library that may include only the ones before it.
set(SUIBOKU_CORE_STAGES base io mesh view lines simplify vectorize strokes ink robot planning
  calibration experiments figures pipeline)
add_subdirectory(core)
add_subdirectory(dobot)
if(SUIBOKU_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
include(cmake/install.cmake)

if(SUIBOKU_BUILD_TESTS OR SUIBOKU_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(tests)
endif()
