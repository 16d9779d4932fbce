# reports: read run.h5 only (never the solver); figures, damage indices, HTML, summary.json.
# records for the response spectrum of the ground acceleration (records links nothing of ours).
# cairo is public because figures.hpp draws onto caller-supplied cairo contexts (tests read PNGs back).
pkg_check_modules(PLPLOTCXX REQUIRED IMPORTED_TARGET plplot-c++)
file(GLOB MDEM_REPORTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mdem_reports STATIC ${MDEM_REPORTS_SOURCES})
target_link_libraries(mdem_reports PUBLIC mdem_common PkgConfig::CAIRO
  PRIVATE mdem_records
  PRIVATE ${HDF5_C_LIBRARIES} PkgConfig::PLPLOT PkgConfig::PLPLOTCXX)
target_include_directories(mdem_reports PRIVATE ${HDF5_C_INCLUDE_DIRS})
