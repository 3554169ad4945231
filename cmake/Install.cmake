# Installs the library, its headers, the command-line tool and a CMake package, so that a
# downstream project can find_package(ompl_infeas) and link ompl_infeas::ompl_infeas.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(OMPL_INFEAS_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/ompl_infeas")
set(_export_targets ompl_infeas ompl_infeas_headers ompl_infeas_warnings)
if(OMPL_INFEAS_HAVE_CUDA)
  list(APPEND _export_targets ompl_infeas_kernels)
endif()

install(TARGETS ${_export_targets} EXPORT ompl_infeasTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ompl_infeas_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY "${PROJECT_SOURCE_DIR}/ompl_infeas/" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ompl_infeas
  FILES_MATCHING PATTERN "*.h" PATTERN "cli" EXCLUDE)
install(FILES "${PROJECT_BINARY_DIR}/include/ompl_infeas/core/config.h"
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ompl_infeas/core)

install(EXPORT ompl_infeasTargets NAMESPACE ompl_infeas:: DESTINATION ${OMPL_INFEAS_CMAKE_DIR})
set(OMPL_INFEAS_STATIC_LIBRARY OFF)
if(NOT BUILD_SHARED_LIBS)
  set(OMPL_INFEAS_STATIC_LIBRARY ON)
endif()
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/ompl_infeasConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/ompl_infeasConfig.cmake" INSTALL_DESTINATION ${OMPL_INFEAS_CMAKE_DIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/ompl_infeasConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${PROJECT_BINARY_DIR}/ompl_infeasConfig.cmake"
  "${PROJECT_BINARY_DIR}/ompl_infeasConfigVersion.cmake"
  "${PROJECT_SOURCE_DIR}/cmake/ompl_infeasOmplTarget.cmake"
  "${PROJECT_SOURCE_DIR}/cmake/FindNLoptCxx.cmake"
  DESTINATION ${OMPL_INFEAS_CMAKE_DIR})
