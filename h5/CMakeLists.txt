# h5: the one HDF5 layer (RAII over the HDF5 C API) for solver, calibrate, reports and the
# tests. Public header: h5/file.hpp. HDF5 is public: the header speaks hid_t and hsize_t.
add_library(mdem_h5 STATIC file.cpp)
target_link_libraries(mdem_h5 PUBLIC mdem_common ${HDF5_C_LIBRARIES})
target_include_directories(mdem_h5 SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
