# Compiler launcher, warnings and sanitizers shared by every Sherlock target.

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(SHERLOCK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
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
