# Benchmarks: never timed tests. `make bench` or build/bench/mdem_bench --help.
file(GLOB MDEM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(MDEM_BENCH_SOURCES)
  add_executable(mdem_bench ${MDEM_BENCH_SOURCES})
  target_link_libraries(mdem_bench PRIVATE mdem_app)
endif()
