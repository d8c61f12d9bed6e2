# libFuzzer targets, built when SHERLOCK_FUZZ=ON (clang only). Each <name>_fuzz.cc here is a
# target <name>_fuzz, with its seed corpus in corpus/<name>/ and an optional dictionary
# <name>.dict; scripts/fuzz builds them all (target sherlock_fuzz_targets) and runs each.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SHERLOCK_FUZZ=ON needs clang for libFuzzer: configure with "
                      "CC=clang CXX=clang++ (scripts/fuzz does)")
endif()

set(SHERLOCK_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
add_custom_target(sherlock_fuzz_targets)

# sherlock_fuzzer(name LIBS lib...): the fuzzer <name>_fuzz from <name>_fuzz.cc; the libraries it
# tests get libFuzzer's coverage instrumentation and the sanitizers too.
function(sherlock_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name}_fuzz ${name}_fuzz.cc)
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
