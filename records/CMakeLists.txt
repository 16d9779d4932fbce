# records: ground motions (sine, impulse, PEER AT2, CSV), processing, spectra. Links GSL and nothing of ours.
file(GLOB MDEM_RECORDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mdem_records STATIC ${MDEM_RECORDS_SOURCES})
target_link_libraries(mdem_records PUBLIC mdem_common PRIVATE GSL::gsl)
