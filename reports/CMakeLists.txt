# reports: read run.h5 only (never the solver); figures, damage indices, HTML, summary.json.
# h5 (the HDF5 layer, not the solver) for run.h5; records for the response spectrum of the ground acceleration (records links nothing of ours);
# GSL for the low-pass filter of the base shear (reports/filter.hpp); giflib for the crack-progression GIF (reports/animation.cpp).
# cairo is public because figures.hpp draws onto caller-supplied cairo contexts (tests read PNGs back).
pkg_check_modules(PLPLOTCXX REQUIRED IMPORTED_TARGET plplot-c++)
file(GLOB MDEM_REPORTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mdem_reports STATIC ${MDEM_REPORTS_SOURCES})
target_link_libraries(mdem_reports PUBLIC mdem_common PkgConfig::CAIRO
  PRIVATE mdem_records mdem_h5 nlohmann_json::nlohmann_json PkgConfig::PLPLOT PkgConfig::PLPLOTCXX GSL::gsl PkgConfig::GIF)
