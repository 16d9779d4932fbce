# structures: packings and templates; uses only solver's plain data types (assembly.hpp).
file(GLOB MDEM_STRUCTURES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mdem_structures STATIC ${MDEM_STRUCTURES_SOURCES})
target_link_libraries(mdem_structures PUBLIC mdem_common)
# Same seed, same packing on every machine: no fused multiply-add contraction (e.g. under
# MDEM_NATIVE's -march=native), which would change the last bits of tangency solutions.
target_compile_options(mdem_structures PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
