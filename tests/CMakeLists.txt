# GoogleTest suite; tests/<folder>/ mirrors the library folders. Each test_*.cpp in a
# folder becomes part of that folder's test executable. `mdem_unit_tests` builds all of them
# (and the mdem binary the app tests run), nothing else: the sanitized step of `make test`
# builds that and the fuzzers only.
add_custom_target(mdem_unit_tests)
function(mdem_folder_tests folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target mdem_tests_${folder})
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE MDEM_BINARY="$<TARGET_FILE:mdem>" MDEM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(folder STREQUAL "app")
    add_dependencies(${target} mdem)
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  add_dependencies(mdem_unit_tests ${target})
endfunction()

mdem_folder_tests(solver mdem_solver ${HDF5_C_LIBRARIES})
mdem_folder_tests(records mdem_records)
mdem_folder_tests(structures mdem_structures mdem_solver)
mdem_folder_tests(calibrate mdem_calibrate)
mdem_folder_tests(reports mdem_reports ${HDF5_C_LIBRARIES})
mdem_folder_tests(app mdem_app)
foreach(t mdem_tests_solver mdem_tests_reports)
  if(TARGET ${t})
    target_include_directories(${t} PRIVATE ${HDF5_C_INCLUDE_DIRS})
  endif()
endforeach()

# Tests too slow to run under AddressSanitizer + UBSan. They get the CTest label
# `slow_under_sanitizers`; the sanitized step of `make test` leaves them out
# (ctest -LE slow_under_sanitizers), the Release step and `make sanitize` run them.
# Only long runs belong here; each is many times slower under ASan than in Release, and the
# code they exercise also runs sanitized in shorter tests. Times: Release / sanitized (-O2,
# ctest -j 2 on the 2-core development machine under load; docs/robustness.md, "Cost").
set(MDEM_SLOW_UNDER_SANITIZERS
  # A calibration fit (up to 12 evaluations of the virtual lab tests): 36 s / 173 s, and more
  # than its 600 s timeout on a busier machine.
  Calibrate.RecoversKnownMicroParameters
  # A one-evaluation fit on two seeds that also finds the reachable range: 10 s / 54 s.
  Calibrate.SaysPlainlyWhenTheRatioIsOutOfReach
  # `mdem calibrate` end to end on a tiny mix: 22 s / 102 s.
  CalibrateCommand.WritesMaterialAndCurves
  # Compression and tension to the peak on three specimens, twice: 28 s / 222 s.
  VirtualTest.HalvingTheLoadingRateChangesThePeakByLessThanTwoPercent
  # 100 000 steps of a 1000-disc lattice: 10 s / 140 s.
  Energy.ConservedWithoutDamping
  # The paper's scenarios, run until they crack: 55 s / 542 s, 11 s / 72 s, 2.4 s / 21 s.
  # (PaperScenarios.EveryBundledScenarioRunsShortened stays in: 1.7 s / 8 s.)
  PaperScenarios.Fig10CracksConcentrateAtRebarCutOff
  PaperScenarios.Fig5FrameCracksAtColumnFeetBeforeBeamJoints
  PaperScenarios.Fig4CompressionCracksParallelToLoadMostlyByTension
  # `mdem run`s long enough to be killed or to fill a disk part way, then resumed:
  # 13 s / 87 s, 5.7 s / 70 s, 5.4 s / 46 s. (The other Resume.* and Checkpoint.* tests stay in.)
  Resume.KillNineAtRandomMomentsLosesAtMostOneCheckpointInterval
  Resume.SigtermMidRunLeavesAResumableFile
  Resume.FullDiskStopsTheRunAndKeepsTheLastCheckpoint
)
# The tests only exist once gtest_discover_tests has listed them, at ctest time, so the label
# is set by a file ctest includes after the discovered tests. A name that matches no test is
# ignored there; the Makefile checks the count against slow_under_sanitizers.txt.
string(REPLACE ";" "\n" names_lines "${MDEM_SLOW_UNDER_SANITIZERS}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/slow_under_sanitizers.txt "${names_lines}\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/slow_under_sanitizers.cmake
  "set_tests_properties(${MDEM_SLOW_UNDER_SANITIZERS} PROPERTIES LABELS slow_under_sanitizers)\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/slow_under_sanitizers.cmake)
