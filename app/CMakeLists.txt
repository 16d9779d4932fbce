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
# MPI for `mdem sweep` under mpirun (Debian's Open MPI: libopenmpi-dev). Without it mdem builds
# as before and `mdem sweep` runs on local cores only.
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
  target_link_libraries(mdem_app PRIVATE MPI::MPI_C)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/sweep_command.cpp PROPERTIES COMPILE_DEFINITIONS MDEM_WITH_MPI=1)
  message(STATUS "mdem sweep: MPI ${MPI_C_VERSION} found")
else()
  message(STATUS "mdem sweep: MPI not found; mdem sweep runs on local cores only")
endif()
