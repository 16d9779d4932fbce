# structures: packings and templates; uses only solver's plain data types (assembly.hpp).
file(GLOB MDEM_STRUCTURES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mdem_structures STATIC ${MDEM_STRUCTURES_SOURCES})
target_link_libraries(mdem_structures PUBLIC mdem_common)
