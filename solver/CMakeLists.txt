# solver: state, neighbour search, force laws, integrator, loads, run writer. No YAML, NLopt or reports.
file(GLOB MDEM_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mdem_solver STATIC ${MDEM_SOLVER_SOURCES})
target_link_libraries(mdem_solver PUBLIC mdem_common Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE ${HDF5_C_LIBRARIES})
target_include_directories(mdem_solver PRIVATE ${HDF5_C_INCLUDE_DIRS})
