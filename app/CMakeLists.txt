# app: the CLI and the only place that knows YAML (scenario, mix, material files → objects).
file(GLOB MDEM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM MDEM_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(mdem_app STATIC ${MDEM_APP_SOURCES})
target_link_libraries(mdem_app PUBLIC mdem_solver mdem_records mdem_structures mdem_calibrate mdem_reports
  yaml-cpp fmt::fmt)
add_executable(mdem main.cpp)
target_link_libraries(mdem PRIVATE mdem_app CLI11::CLI11)
set_target_properties(mdem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
