# One library per pipeline stage (README "Layout"), linked in pipeline order: each stage sees its
# own headers and those of the stages before it, never a later one's. A stage's include folder
# (build/core_stages/STAGE/core/) holds links to exactly those stages' folders, so an upward
# include is a build error, not a review comment (tests/core/stage_order_check.sh proves it).
# suiboku_core is all of them, for dobot/, ui/, app/ and the tests.

# What a stage may use from outside the project; the PRIVATE ones are linked into the final
# executables through the static libraries either way. Only the OpenCV modules the product uses:
# imgcodecs and ximgproc alone load 139 and 146 shared libraries, 0.2 s of every process start
# (images go through libpng and TurboJPEG: core/io/image_io.cpp); the tests link them to check
# against.
set(suiboku_core_public_deps Eigen3::Eigen opencv_core opencv_imgproc opencv_dnn)
set(suiboku_core_private_deps assimp::assimp nlohmann_json::nlohmann_json OpenSSL::Crypto
  NLopt::nlopt PkgConfig::PNG PkgConfig::TURBOJPEG)

set(seen)
set(previous)
foreach(stage ${SUIBOKU_CORE_STAGES})
  list(APPEND seen ${stage})
  set(root ${CMAKE_CURRENT_BINARY_DIR}/../core_stages/${stage})
  file(MAKE_DIRECTORY ${root}/core)
  foreach(visible ${seen})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${visible} ${root}/core/${visible} SYMBOLIC)
  endforeach()
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.cpp)
  set(target suiboku_core_${stage})
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}>)
  target_include_directories(${target} SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(${target} PUBLIC ${previous} ${suiboku_core_public_deps}
    PRIVATE ${suiboku_core_private_deps})
  target_compile_options(${target} PRIVATE ${SUIBOKU_WARNINGS})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  set(previous ${target})
endforeach()

add_library(suiboku_core INTERFACE)
target_include_directories(suiboku_core INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(suiboku_core INTERFACE suiboku_core_pipeline)

# Where the shipped data lies (installed, relative to the executable; else the source tree): set
# on this one file so that moving the install layout recompiles nothing else.
set_source_files_properties(io/data_files.cpp PROPERTIES COMPILE_DEFINITIONS
  "SUIBOKU_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}\";SUIBOKU_INSTALL_DATA_DIR_FROM_BIN=\"${SUIBOKU_INSTALL_DATA_DIR_FROM_BIN}\";SUIBOKU_INSTALL_DOC_DIR_FROM_BIN=\"${SUIBOKU_INSTALL_DOC_DIR_FROM_BIN}\"")
