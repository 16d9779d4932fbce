# fuzz: libFuzzer harnesses for the input readers, and the AddressSanitizer + UndefinedBehaviorSanitizer
# build of the whole tree (docs/robustness.md, "Fuzzing and sanitizers"). Only with MDEM_FUZZ=ON and clang.
#
# Design note: the sanitizer flags must reach every target, also the libraries and tests the
# top-level file defined before add_subdirectory(fuzz). Rather than editing each folder's
# CMakeLists.txt, this file walks the targets already defined and adds the flags to each:
#   compiled code:      -fsanitize=address,undefined,fuzzer-no-link (coverage counters for libFuzzer;
#                       inert in the unit tests, which do not link libFuzzer)
#   executables:        linked with -fsanitize=address,undefined
#   harnesses (below):  linked with -fsanitize=fuzzer, which brings libFuzzer's main().
# -fno-sanitize=vptr: the vptr check of UBSan needs RTTI of every polymorphic object it sees,
# and yaml-cpp / libstdc++ objects come from uninstrumented system libraries; the check adds
# nothing for our own code that ASan does not already cover (bad casts of live objects).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MDEM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()

set(MDEM_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-sanitize=vptr
    -fno-omit-frame-pointer -gline-tables-only)

function(mdem_sanitize_targets_in dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t ${targets})
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "STATIC_LIBRARY" OR type STREQUAL "SHARED_LIBRARY" OR type STREQUAL "OBJECT_LIBRARY"
       OR type STREQUAL "EXECUTABLE")
      target_compile_options(${t} PRIVATE ${MDEM_SANITIZE_FLAGS} -fsanitize=fuzzer-no-link)
    endif()
    if(type STREQUAL "EXECUTABLE" OR type STREQUAL "SHARED_LIBRARY")
      target_link_options(${t} PRIVATE -fsanitize=address,undefined)
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(s ${subdirs})
    mdem_sanitize_targets_in(${s})
  endforeach()
endfunction()
mdem_sanitize_targets_in(${PROJECT_SOURCE_DIR})

# One harness per reader; each links only the library it fuzzes. `mdem_fuzzers` builds them all.
add_custom_target(mdem_fuzzers)
function(mdem_fuzzer name lib)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${lib})
  target_compile_options(${name} PRIVATE ${MDEM_SANITIZE_FLAGS} -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(mdem_fuzzers ${name})
endfunction()

mdem_fuzzer(fuzz_scenario mdem_app)
mdem_fuzzer(fuzz_at2 mdem_records)
mdem_fuzzer(fuzz_text_record mdem_records)
mdem_fuzzer(fuzz_mix mdem_app)
