# libFuzzer targets, built when SHERLOCK_FUZZ=ON (clang only). Each <name>_fuzz.cc here is a
# target <name>_fuzz, with its seed corpus in corpus/<name>/ and an optional dictionary
# <name>.dict; scripts/fuzz builds them all (target sherlock_fuzz_targets) and runs each.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SHERLOCK_FUZZ=ON needs clang for libFuzzer: configure with "
                      "CC=clang CXX=clang++ (scripts/fuzz does)")
endif()

set(SHERLOCK_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
add_custom_target(sherlock_fuzz_targets)

# sherlock_fuzzer(name [SOURCES extra.cc...] [LIBS lib...]): the fuzzer <name>_fuzz from
# <name>_fuzz.cc and the extra sources (compiled into it, so a single file of a big library is
# fuzzed without building the whole library with clang); the libraries it tests get libFuzzer's
# coverage instrumentation and the sanitizers too.
function(sherlock_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name}_fuzz ${name}_fuzz.cc ${ARG_SOURCES})
  sherlock_warnings(${name}_fuzz)
  target_compile_options(${name}_fuzz PRIVATE ${SHERLOCK_FUZZ_FLAGS})
  target_link_options(${name}_fuzz PRIVATE ${SHERLOCK_FUZZ_FLAGS})
  target_link_libraries(${name}_fuzz PRIVATE ${ARG_LIBS})
  foreach(lib ${ARG_LIBS})
    get_target_property(real ${lib} ALIASED_TARGET)
    if(NOT real)
      set(real ${lib})
    endif()
    target_compile_options(${real} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                           -fno-sanitize-recover=all)
  endforeach()
  add_dependencies(sherlock_fuzz_targets ${name}_fuzz)
endfunction()

sherlock_fuzzer(query LIBS sherlock::query)
# The daemon config loader alone (sherlock::daemon would pull in the whole daemon).
sherlock_fuzzer(daemon_config SOURCES ${PROJECT_SOURCE_DIR}/server/daemon/daemon_config.cc
                LIBS sherlock::base)
target_link_libraries(daemon_config_fuzz PRIVATE yaml-cpp)
# The file readers: PCD (PCL), PNG pairs (OpenCV) and recordings (Protobuf), in sherlock::engine.
sherlock_fuzzer(pcd LIBS sherlock::engine)
sherlock_fuzzer(png LIBS sherlock::engine)
sherlock_fuzzer(recording LIBS sherlock::engine)
# The sample handlers: a received Query sample becoming work (QueryFromWire + the parse), and a
# received Frame sample becoming a frame the pipeline takes (FrameFromWire + the cloud view).
sherlock_fuzzer(query_sample SOURCES ${PROJECT_SOURCE_DIR}/server/service/query_wire.cc
                LIBS sherlock::query)
target_link_libraries(query_sample_fuzz PRIVATE sherlock::base sherlock::idl)
sherlock_fuzzer(frame_sample SOURCES ${PROJECT_SOURCE_DIR}/server/daemon/frame_wire.cc
                ${PROJECT_SOURCE_DIR}/client/dds/frame_checks.cc LIBS sherlock::engine)
target_link_libraries(frame_sample_fuzz PRIVATE sherlock::idl)
