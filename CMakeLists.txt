# mdem — Modified Distinct Element Method for concrete fracture under earthquakes.
# One library per folder; the link graph is the dependency rule (see docs/architecture.md).
cmake_minimum_required(VERSION 3.22)
project(mdem VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MDEM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MDEM_BUILD_BENCH "Build the benchmarks" ON)
option(MDEM_NATIVE "Tune for this machine's CPU (-march=native)" OFF)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(MDEM_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(PkgConfig REQUIRED)
find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(NLopt REQUIRED)
find_package(GSL REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(pugixml REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
pkg_check_modules(GIF REQUIRED IMPORTED_TARGET libgif)  # giflib: the report's crack-progression GIF

# Headers shared by every library (include/mdem/: vocabulary types and header-only helpers;
# mdem/hash.hpp is a thin class over libxxhash, hence the link).
add_library(mdem_common INTERFACE)
target_link_libraries(mdem_common INTERFACE PkgConfig::XXHASH)
target_include_directories(mdem_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(mdem_common INTERFACE MDEM_VERSION="${PROJECT_VERSION}"
  MDEM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(h5)
add_subdirectory(solver)
add_subdirectory(records)
add_subdirectory(structures)
add_subdirectory(calibrate)
add_subdirectory(reports)
add_subdirectory(validation)
add_subdirectory(app)

if(MDEM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(MDEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# AddressSanitizer + UBSan on every target and the libFuzzer harnesses (clang only; `make sanitize`, `make fuzz`).
option(MDEM_FUZZ "Sanitize everything (ASan+UBSan) and build the libFuzzer harnesses in fuzz/ (clang)" OFF)
if(MDEM_FUZZ)
  add_subdirectory(fuzz)
endif()
