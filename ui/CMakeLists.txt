# The desktop application's widgets (Qt 6): models and widgets over core/ and dobot/, no algorithm.
file(GLOB SUIBOKU_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(suiboku_ui STATIC ${SUIBOKU_UI_SOURCES})
set_target_properties(suiboku_ui PROPERTIES AUTOMOC ON)
target_include_directories(suiboku_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(suiboku_ui PUBLIC suiboku_core suiboku_dobot Qt6::Widgets Qt6::Concurrent)
target_compile_definitions(suiboku_ui PUBLIC
  SUIBOKU_VERSION="${PROJECT_VERSION}"
  SUIBOKU_DOBOT_SIM_PATH="$<TARGET_FILE:dobot-sim>")
add_dependencies(suiboku_ui dobot-sim)
target_compile_options(suiboku_ui PRIVATE ${SUIBOKU_WARNINGS})
# The tool bar's fallback icons (resources/icons), compiled in as :/icons/NAME.svg.
file(GLOB SUIBOKU_ICONS CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/resources/icons/*.svg)
qt_add_resources(suiboku_ui "suiboku_icons" PREFIX "/" BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${SUIBOKU_ICONS})
# The translations (translations/suiboku_LANG.ts, refreshed by scripts/update_translations.sh),
# compiled by lrelease at build time into :/i18n/suiboku_LANG.qm (ui/translation.hpp loads them).
file(GLOB SUIBOKU_TS_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/translations/suiboku_*.ts)
qt_add_lrelease(suiboku_ui TS_FILES ${SUIBOKU_TS_FILES} QM_FILES_OUTPUT_VARIABLE SUIBOKU_QM_FILES)
qt_add_resources(suiboku_ui "suiboku_translations" PREFIX "/i18n" BASE ${CMAKE_CURRENT_BINARY_DIR}
  FILES ${SUIBOKU_QM_FILES})
