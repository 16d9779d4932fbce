# solver: state, neighbour search, force laws, integrator, loads, run writer. No YAML, NLopt or reports.
# pugixml only for the run's XDMF companion (run_writer.cpp).
file(GLOB MDEM_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mdem_solver STATIC ${MDEM_SOLVER_SOURCES})
# mdem_h5 is public: checkpoint.hpp speaks h5::File.
target_link_libraries(mdem_solver PUBLIC mdem_common mdem_h5 Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE pugixml::pugixml)
