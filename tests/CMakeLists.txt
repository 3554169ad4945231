# The test suite. Catch2 v3 tests are registered one ctest test per TEST_CASE; those tagged
# [cuda] SKIP (Catch2 exit code 4, reported by ctest as skipped) when no GPU is usable.
include(Catch)

# ompl_infeas_add_catch_test(NAME SOURCES... [LIBS ...] [LABELS ...])
function(ompl_infeas_add_catch_test name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE Catch2::Catch2WithMain ompl_infeas ompl_infeas_warnings ${arg_LIBS})
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/support")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
  if(arg_LABELS)
    catch_discover_tests(${name} TEST_PREFIX "${name}: " DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "${arg_LABELS}")
  else()
    catch_discover_tests(${name} TEST_PREFIX "${name}: " DISCOVERY_MODE PRE_TEST)
  endif()
endfunction()

ompl_infeas_add_catch_test(unit_tests SOURCES
  unit/test_key_hash.cpp
  unit/test_version.cpp
  unit/test_implicit_functions.cpp
  unit/test_portable_exp.cpp
  unit/test_portable_trig.cpp
  unit/test_matrix_game.cpp
  unit/test_surface_points.cpp
  unit/test_level_search.cpp
  unit/test_edge_runs.cpp)

# The Coxeter triangulation against GUDHI, the oracle.
ompl_infeas_add_catch_test(coxeter_tests SOURCES
  unit/test_coxeter_simplex.cpp
  unit/test_coxeter_triangulation.cpp
  unit/test_edge_key.cpp
  unit/test_facet_ownership.cpp
  unit/test_edge_vertex_values.cpp
  LIBS GUDHI::GUDHI)

ompl_infeas_add_catch_test(tracing_tests SOURCES
  unit/test_manifold_tracer.cpp
  unit/test_batch_triangulation.cpp
  unit/test_edge_budget.cpp
  unit/test_subdivision_shares.cpp
  LIBS GUDHI::GUDHI)

# Robots, scenes and collision checking (FCL is the oracle for the primitive tests).
ompl_infeas_add_catch_test(scene_tests SOURCES
  scene/test_primitives_fcl.cpp
  scene/test_scene_loader.cpp
  scene/test_kinematics.cpp
  scene/test_shipped_scenes.cpp
  scene/test_scene_checker.cpp
  scene/test_motion_resolution.cpp
  scene/test_inert_joints.cpp
  LIBS fcl)
target_compile_definitions(scene_tests PRIVATE
  OMPL_INFEAS_SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes"
  OMPL_INFEAS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

ompl_infeas_add_catch_test(learning_tests SOURCES learning/test_learning.cpp learning/test_smo_solver.cpp
  LIBS libsvm::libsvm)
target_compile_definitions(learning_tests PRIVATE OMPL_INFEAS_SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes")

# Pictures (PNG pixels read back with Cairo) and the viewer's data, with a saved proof of the
# point robot's enclosed goal (`ompl_infeas prove ... --seed 1 --proof`; it verifies).
ompl_infeas_add_catch_test(render_tests SOURCES render/test_render.cpp LIBS PkgConfig::cairo)
target_compile_definitions(render_tests PRIVATE OMPL_INFEAS_SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes"
  OMPL_INFEAS_TEST_PROOF="${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof")

ompl_infeas_add_catch_test(planner_tests SOURCES planner/test_infeasibility_prm.cpp planner/test_no_false_proofs.cpp
  planner/test_certified_proofs.cpp planner/test_level_patches.cpp planner/test_finer_lattice.cpp
  planner/test_proof_points.cpp planner/test_termination.cpp
  planner/test_collision_memory.cpp)
target_compile_definitions(planner_tests PRIVATE OMPL_INFEAS_SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes"
  OMPL_INFEAS_TEST_PROOF="${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof"
  OMPL_INFEAS_CHORD_PROOF="${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal_chord.proof")

# Long soaks against false proofs (label "soak", outside the default run: ctest -L soak).
ompl_infeas_add_catch_test(soak_tests SOURCES planner/test_soak.cpp LABELS soak)
target_compile_definitions(soak_tests PRIVATE OMPL_INFEAS_SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes")

# GPU tests compile in every build; without the backend or a device they report SKIPPED.
if(OMPL_INFEAS_HAVE_CUDA)
  ompl_infeas_add_catch_test(cuda_tests SOURCES cuda/test_cuda_key_hash.cpp cuda/test_cuda_collision.cpp cuda/test_cuda_rbf.cpp
    cuda/test_cuda_subdivider.cpp cuda/test_cuda_tracer.cpp cuda/test_cuda_faults.cpp cuda/test_cuda_shares.cpp
    cuda/test_cuda_certification.cpp LIBS ompl_infeas_kernels)
  target_include_directories(cuda_tests PRIVATE "${PROJECT_SOURCE_DIR}/kernels")
else()
  ompl_infeas_add_catch_test(cuda_tests SOURCES cuda/test_cuda_key_hash.cpp cuda/test_cuda_collision.cpp cuda/test_cuda_rbf.cpp
    cuda/test_cuda_subdivider.cpp cuda/test_cuda_tracer.cpp cuda/test_cuda_faults.cpp cuda/test_cuda_shares.cpp
    cuda/test_cuda_certification.cpp)
endif()
target_compile_definitions(cuda_tests PRIVATE OMPL_INFEAS_SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes")

add_subdirectory(cli)
add_subdirectory(fuzz)
add_subdirectory(downstream)

# The set-up scripts' OMPL cache check (skipped when OMPL was not built by scripts/build-ompl).
if(ompl_DIR MATCHES "^(.*)/share/ompl/cmake$")
  add_test(NAME "setup: OMPL cache check rejects partial caches"
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/setup/check_ompl_cache.sh" "${PROJECT_SOURCE_DIR}" "${CMAKE_MATCH_1}")
  set_tests_properties("setup: OMPL cache check rejects partial caches" PROPERTIES LABELS setup SKIP_RETURN_CODE 4)
endif()

# The device's chain scripts, run here on the CPU with this build's binary.
add_test(NAME "gpu scripts: the prove-certify-verify chains run detached and come back"
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/gpu_scripts/check_chains_on_cpu.sh" "${PROJECT_SOURCE_DIR}"
          $<TARGET_FILE:ompl_infeas_cli> "${CMAKE_CURRENT_BINARY_DIR}/gpu_chains")
set_tests_properties("gpu scripts: the prove-certify-verify chains run detached and come back" PROPERTIES
  LABELS scripts TIMEOUT 240)

# The HTML viewer opened from disk in headless Chromium (needs the vendored three.js).
if(OMPL_INFEAS_HAVE_VIEWER)
  add_test(NAME "render: the HTML viewer renders in Chromium"
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/render/check_viewer.sh" $<TARGET_FILE:ompl_infeas_cli>
            "${PROJECT_SOURCE_DIR}/scenes/point2d_enclosed_goal.yaml"
            "${CMAKE_CURRENT_SOURCE_DIR}/data/point2d_enclosed_goal.proof" "${CMAKE_CURRENT_BINARY_DIR}/viewer")
  set_tests_properties("render: the HTML viewer renders in Chromium" PROPERTIES LABELS render SKIP_RETURN_CODE 4
    TIMEOUT 180)
endif()
