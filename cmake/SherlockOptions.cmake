# Compiler launcher, warnings and sanitizers shared by every Sherlock target.

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Debug information as line tables (-g1), compressed (-gz): enough for backtraces, sanitizer
# reports, perf, callgrind and valgrind, and a tenth of full -g on disk. With full -g the release,
# ASan and TSan builds together filled a CI machine's disk (No space left on device while linking,
# CI run after 623e120): one PCL-heavy object was 5.2 MB with -g and 0.46 MB with -g1 -gz, and every
# test binary carries the static libraries' share. SHERLOCK_FULL_DEBUG_INFO=ON brings variables and
# types back for a gdb session.
option(SHERLOCK_FULL_DEBUG_INFO "Full debug information instead of line tables" OFF)
if(NOT SHERLOCK_FULL_DEBUG_INFO)
  add_compile_options(-g1)  # after the build type's -g on the command line, so it wins
endif()
add_compile_options(-gz)
add_link_options(-gz)

if(SHERLOCK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # Under ASan, Eigen stops trusting malloc's 16-byte alignment and frees through its own
  # "handmade" header, but Debian's PCL was built without ASan and allocates with plain malloc:
  # a PCL-allocated cloud freed in our code read 8 bytes before the block (VFHSignature308, CI).
  # ASan's malloc on x86-64 returns 16-byte aligned blocks, so both sides agree on plain malloc.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings are errors in our own code only; generated and third-party code keeps its own rules.
function(sherlock_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           $<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor>
                                           -Wno-missing-field-initializers -Werror)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
endfunction()

# sherlock_library(NAME folder SOURCES ... ) makes sherlock_<name> with the alias sherlock::<name>.
function(sherlock_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_library(sherlock_${name} STATIC ${ARG_SOURCES})
  add_library(sherlock::${name} ALIAS sherlock_${name})
  set_target_properties(sherlock_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  sherlock_warnings(sherlock_${name})
endfunction()
