add_executable(ompl_infeas_cli main.cpp prove_command.cpp verify_command.cpp certify_command.cpp info_command.cpp repack_command.cpp render_command.cpp
  render_output.cpp data_dir.cpp usage.cpp)
set_target_properties(ompl_infeas_cli PROPERTIES
  OUTPUT_NAME ompl_infeas
  RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
target_link_libraries(ompl_infeas_cli PRIVATE ompl_infeas ompl_infeas_warnings)
