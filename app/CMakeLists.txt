# The commands and their declarations (app/cli/command_specs.hpp) as a library, so that the tests
# enumerate the same table the program parses with; main() alone is the executable's.
file(GLOB SUIBOKU_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(REMOVE_ITEM SUIBOKU_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(suiboku_cli_commands STATIC ${SUIBOKU_CLI_SOURCES})
target_link_libraries(suiboku_cli_commands PUBLIC suiboku_core suiboku_dobot)
target_compile_options(suiboku_cli_commands PRIVATE ${SUIBOKU_WARNINGS})
add_executable(suiboku-cli cli/main.cpp)
target_link_libraries(suiboku-cli PRIVATE suiboku_cli_commands)
target_compile_options(suiboku-cli PRIVATE ${SUIBOKU_WARNINGS})
target_compile_definitions(suiboku-cli PRIVATE SUIBOKU_VERSION="${PROJECT_VERSION}")

# The figures of docs/planning.md (scripts/make_planning_figures.sh).
add_executable(suiboku-figures figures/main.cpp)
target_link_libraries(suiboku-figures PRIVATE suiboku_core)
target_compile_options(suiboku-figures PRIVATE ${SUIBOKU_WARNINGS})

# The simulated Dobot Magician on a pseudo-terminal.
add_executable(dobot-sim dobot_sim/main.cpp)
target_link_libraries(dobot-sim PRIVATE suiboku_dobot nlohmann_json::nlohmann_json)
target_compile_options(dobot-sim PRIVATE ${SUIBOKU_WARNINGS})
target_compile_definitions(dobot-sim PRIVATE SUIBOKU_VERSION="${PROJECT_VERSION}")

# The desktop application and its screenshot maker (scripts/make_user_guide_figures.sh).
if(SUIBOKU_BUILD_GUI)
  add_executable(suiboku suiboku/main.cpp)
  target_link_libraries(suiboku PRIVATE suiboku_ui)
  target_compile_options(suiboku PRIVATE ${SUIBOKU_WARNINGS})

  # The user guide's screenshots of the real application (scripts/make_user_guide_figures.sh).
  add_executable(suiboku-screenshots screenshots/main.cpp)
  target_link_libraries(suiboku-screenshots PRIVATE suiboku_ui Qt6::Test)
  target_compile_definitions(suiboku-screenshots PRIVATE SUIBOKU_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
  target_compile_options(suiboku-screenshots PRIVATE ${SUIBOKU_WARNINGS})
endif()
