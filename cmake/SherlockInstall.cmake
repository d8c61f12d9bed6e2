# Installs the client library as users see it (component "client"):
#   lib/libsherlock_client.so   shared; Sherlock's internal static libraries (DDS helpers, wire
#                               types, Status) are linked in and hidden (cmake/sherlock_client.map), so
#                               the only dependency left is the system's libddsc
#   include/sherlock/*.h        the public headers, standard C++ only
#   lib/cmake/Sherlock/         find_package(Sherlock) -> sherlock::client
#   lib/pkgconfig/sherlock.pc   pkg-config --cflags --libs sherlock
# sherlock_install_client(<shared target> <public include dir>)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

function(sherlock_install_client target include_dir)
  install(TARGETS ${target} EXPORT SherlockTargets COMPONENT client
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${include_dir}/sherlock DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          COMPONENT client FILES_MATCHING PATTERN "*.h")
  set(cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/Sherlock)
  install(EXPORT SherlockTargets NAMESPACE sherlock:: DESTINATION ${cmake_dir} COMPONENT client)
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/SherlockConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/cmake/SherlockConfig.cmake
                                INSTALL_DESTINATION ${cmake_dir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/SherlockConfigVersion.cmake
                                   VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/cmake/SherlockConfig.cmake
                ${PROJECT_BINARY_DIR}/cmake/SherlockConfigVersion.cmake
          DESTINATION ${cmake_dir} COMPONENT client)
  # The prefix is read at install time, so `cmake --install --prefix <p>` gives a .pc for <p>.
  install(CODE "
    set(CMAKE_INSTALL_LIBDIR \"${CMAKE_INSTALL_LIBDIR}\")
    set(CMAKE_INSTALL_INCLUDEDIR \"${CMAKE_INSTALL_INCLUDEDIR}\")
    set(PROJECT_VERSION \"${PROJECT_VERSION}\")
    configure_file(\"${PROJECT_SOURCE_DIR}/cmake/sherlock.pc.in\"
                   \"${PROJECT_BINARY_DIR}/cmake/sherlock.pc\" @ONLY)
    file(INSTALL \"${PROJECT_BINARY_DIR}/cmake/sherlock.pc\"
         DESTINATION \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig\")"
          COMPONENT client)
endfunction()
