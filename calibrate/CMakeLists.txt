# calibrate: Vp/Vs stiffnesses, virtual lab tests, NLopt fit; drives the solver through its Simulation API.
# HDF5 only for the curves file (through h5/file.hpp).
file(GLOB MDEM_CALIBRATE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mdem_calibrate STATIC ${MDEM_CALIBRATE_SOURCES})
target_link_libraries(mdem_calibrate PUBLIC mdem_solver mdem_structures PRIVATE mdem_h5 NLopt::nlopt)
