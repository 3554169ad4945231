# Installs this build into a scratch prefix, then configures, builds and runs a tiny project that
# uses find_package(ompl_infeas), as a downstream user would.
add_test(NAME "install: downstream find_package"
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    "-DPREFIX_PATH=${CMAKE_PREFIX_PATH}"
    -DGENERATOR=${CMAKE_GENERATOR}
    -DEXPECT_VERSION=${PROJECT_VERSION}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties("install: downstream find_package" PROPERTIES LABELS install TIMEOUT 600)
