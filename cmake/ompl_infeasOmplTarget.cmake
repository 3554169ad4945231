# Gives OMPL an imported target, ompl::ompl, where its package does not export one.
# OMPL 1.6 sets variables only (OMPL_INCLUDE_DIRS, OMPL_LIBRARIES); 1.7 exports ompl::ompl.
# Installed beside ompl_infeasConfig.cmake, so downstream projects get the same target.
if(NOT TARGET ompl::ompl)
  if(NOT OMPL_LIBRARIES OR NOT OMPL_INCLUDE_DIRS)
    message(FATAL_ERROR "OMPL ${ompl_VERSION} found in ${ompl_DIR} sets no OMPL_LIBRARIES/OMPL_INCLUDE_DIRS")
  endif()
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
