# app: the CLI and the only place that knows YAML (scenario, mix, material files → objects).
file(GLOB MDEM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM MDEM_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(mdem_app STATIC ${MDEM_APP_SOURCES})
target_link_libraries(mdem_app PUBLIC mdem_solver mdem_records mdem_structures mdem_calibrate mdem_reports
  yaml-cpp fmt::fmt)
add_executable(mdem main.cpp)
target_link_libraries(mdem PRIVATE mdem_app CLI11::CLI11)
set_target_properties(mdem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# The commit for `mdem --version`, as configured (a fresh clone or `make configure` updates it).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  OUTPUT_VARIABLE MDEM_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_status)
if(NOT git_status EQUAL 0 OR MDEM_COMMIT STREQUAL "")
  set(MDEM_COMMIT "unknown")
endif()
target_compile_definitions(mdem PRIVATE MDEM_COMMIT="${MDEM_COMMIT}")
target_link_libraries(mdem PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX NLopt::nlopt GSL::gsl)
