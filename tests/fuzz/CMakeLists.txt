# Fuzz targets for the two loaders of untrusted files: scene files (YAML + URDF + spheres) and
# proof files. Every build has their replay programs, which the default suite runs over the kept
# corpora (seconds); with OMPL_INFEAS_FUZZ=ON (clang, everything under ASan and UBSan; set up by
# scripts/fuzz) the libFuzzer programs too.
foreach(target scene_files proof_file)
  add_executable(replay_${target} fuzz_${target}.cpp replay_main.cpp)
  target_link_libraries(replay_${target} PRIVATE ompl_infeas ompl_infeas_warnings)
  target_compile_definitions(replay_${target} PRIVATE OMPL_INFEAS_SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes")
  set_target_properties(replay_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
  if(OMPL_INFEAS_BUILD_TESTS)
    add_test(NAME "fuzz replay: ${target}" COMMAND replay_${target} "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}")
    set_tests_properties("fuzz replay: ${target}" PROPERTIES LABELS fuzz)
  endif()
  if(OMPL_INFEAS_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE ompl_infeas ompl_infeas_warnings)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(fuzz_${target} PRIVATE OMPL_INFEAS_SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes")
    set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/fuzz")
  endif()
endforeach()
