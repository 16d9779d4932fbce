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
  # ctest runs tests side by side: a run that takes the default `--threads auto` gets one core.
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_NUM_THREADS=1)
  add_dependencies(mdem_unit_tests ${target})
endfunction()

mdem_folder_tests(solver mdem_solver mdem_h5)
mdem_folder_tests(records mdem_records)
mdem_folder_tests(structures mdem_structures mdem_solver)
mdem_folder_tests(calibrate mdem_calibrate)
mdem_folder_tests(reports mdem_reports mdem_h5 nlohmann_json::nlohmann_json PkgConfig::GIF)
mdem_folder_tests(app mdem_app mdem_validation)
mdem_folder_tests(validation mdem_validation)

# Tests too slow to run under AddressSanitizer + UBSan. They get the CTest label
# `slow_under_sanitizers`; the sanitized step of `make test` leaves them out
# (ctest -LE slow_under_sanitizers), the Release step and `make sanitize` run them.
# Only long runs belong here: each is 4 to 20 times slower under the sanitizers than in
# Release. Most of the code they exercise runs sanitized in shorter tests too; what does not
# (a whole calibration fit, `mdem calibrate`, a run killed or signalled mid-run) is sanitized
# only by `make sanitize`, which runs everything. Times: Release /
# sanitized (-O2), ctest -j 2 on the 2-core development machine when quiet; a busy one takes
# longer (docs/robustness.md, "Tests left out under the sanitizers").
set(MDEM_SLOW_UNDER_SANITIZERS
  # A calibration fit, up to 12 evaluations of the virtual lab tests: 28 s / 117 s, and more
  # than its 600 s timeout on a busy machine.
  Calibrate.RecoversKnownMicroParameters
  # A one-evaluation fit on two seeds that also finds the reachable range: 10 s / 86 s.
  Calibrate.SaysPlainlyWhenTheRatioIsOutOfReach
  # `mdem calibrate` end to end on a tiny mix: 10 s / 112 s.
  CalibrateCommand.WritesMaterialAndCurves
  # A whole calibration with the fracture-energy stage (tension tails) on three seeds: 86 s in
  # Release at -j2 on a busy machine; not timed sanitized.
  Calibrate.FitsTheFractureEnergyOfTheTensionTail
  # A whole calibration with stage 6 (the strain at peak) on three seeds of the small mix.
  Calibrate.FitsTheStrainAtPeakWithThePoreSpringsCompressiveCurve
  # The Fig. 4 specimen run to 6 ms, its peak against the material's f'c: 1 s in Release.
  PaperScenarios.Fig4PeaksAtItsMaterialsCalibratedStrength
  # The validation pier pushed to 1 % drift, 0.5 M steps of 300 discs: 13 s in Release.
  Pushover.PeakForceOfThePierMatchesSectionAnalysis
  # The ρ 2 % pier with stirrups to 1 % drift and without to 0.5 %: about 2.8 s of simulated time
  # for 300 discs, ~35 s in Release.
  Pushover.StirrupsLetAHeavilyReinforcedPierReachItsFlexuralStrength
  # On-the-fly calibrations of a tiny mix through `mdem run` (two; one killed and resumed):
  # 4 s and 2.5 s in Release; not timed sanitized, where CalibrateCommand.WritesMaterialAndCurves
  # takes 11 times as long.
  MaterialCache.MixMaterialIsCalibratedOnceAndReused
  MaterialCache.KilledCalibrationLeavesNoEntryAndResumesFromItsJournal
  # Compression and tension to the peak on three specimens, twice: 18 s / 237 s.
  VirtualTest.HalvingTheLoadingRateChangesThePeakByLessThanTwoPercent
  # 100 000 steps of a 1000-disc lattice: 6 s / 121 s.
  Energy.ConservedWithoutDamping
  # The paper's scenarios, run until they crack: 36 s / 395 s, 4 s / 40 s, 1 s / 12 s (21 s
  # busy). PaperScenarios.EveryBundledScenarioRunsShortened stays in: 1.7 s / 6 s.
  PaperScenarios.Fig10CracksConcentrateAtRebarCutOff
  # Fig. 8's framed wall to 0.16 s, 64 000 steps of 3517 discs: 28 s in Release; not run sanitized.
  PaperScenarios.Fig8FramedWallCracksAtTheWallFootTheColumnsAndTheRightColumnFoot
  PaperScenarios.Fig5FrameCracksOnlyAtColumnFeetAndBeamJoints
  PaperScenarios.Fig4CompressionCracksParallelToLoadMostlyByTension
  # `mdem run`s long enough to be killed or to fill a disk part way, then resumed:
  # 7 s / 48 s, 3 s / 24 s, 3 s / 24 s. (The other Resume.* and Checkpoint.* tests stay in.)
  Resume.KillNineAtRandomMomentsLosesAtMostOneCheckpointInterval
  Resume.SigtermMidRunLeavesAResumableFile
  Resume.FullDiskStopsTheRunAndKeepsTheLastCheckpoint
  # A run of ~90 000 steps followed by an h5py reader: 5.6 s in Release; not timed sanitized.
  LiveRun.SwmrReaderSeesTheRunGrowAndTheFinishedFileHoldsWhatItSaw
  # `mdem sweep`: 9 child runs of 0.4 s each (1.4 s in Release with 2 jobs), and 18 of them, half
  # under mpirun -n 3 (5 s); each child is a whole sanitized `mdem run`. The smaller sweeps
  # (a killed child, a rerun, Sa levels, bad files) stay in.
  Sweep.SerialSweepOfThreeRecordsAtThreeLevels
  Sweep.MpiRunFilesAreByteIdenticalToTheSerialSweep
  # A sweep signalled mid-run and run again: 3 child runs of 2 s of a 75-disc block (100 000
  # steps each; 20 s in Release on a busy machine).
  Sweep.SigtermStopsTheRunsUnderWayAndARerunResumesThem
)
# The tests only exist once gtest_discover_tests has listed them, at ctest time, so the label
# is set by a file ctest includes after the discovered tests. A name that matches no test is
# ignored there; the Makefile checks the count against slow_under_sanitizers.txt.
string(REPLACE ";" "\n" names_lines "${MDEM_SLOW_UNDER_SANITIZERS}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/slow_under_sanitizers.txt "${names_lines}\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/slow_under_sanitizers.cmake
  "set_tests_properties(${MDEM_SLOW_UNDER_SANITIZERS} PROPERTIES LABELS slow_under_sanitizers)\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/slow_under_sanitizers.cmake)

# Libraries include only each other's public headers (the list is in the script and in
# docs/architecture.md); a plain script, no build needed.
add_test(NAME IncludeRules.LibrariesUseOnlyPublicHeadersOfOthers
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/include_rules.sh ${PROJECT_SOURCE_DIR})
