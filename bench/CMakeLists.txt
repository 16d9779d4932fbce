# Benchmarks: never timed tests. One executable per bench/*.cpp, named mdem_bench_<file>.
file(GLOB MDEM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${MDEM_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(mdem_bench_${name} ${src})
  target_link_libraries(mdem_bench_${name} PRIVATE mdem_app mdem_validation nlohmann_json::nlohmann_json)
  set_target_properties(mdem_bench_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
