# Tests of engine/, one target per component.
foreach(sub cas pipeline query sources scene recording belief)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
