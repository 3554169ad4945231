# Benchmarks: performance targets are ratios measured side by side in one run (never in tests).
# Each program has a --quick mode that ctest runs as a smoke test (label "bench"), so that the
# benchmarks keep building and running; their full results go to benchmarks/RESULTS.md.

add_executable(tracer_bench tracer_bench.cpp)
target_link_libraries(tracer_bench PRIVATE ompl_infeas ompl_infeas_warnings GUDHI::GUDHI)
target_include_directories(tracer_bench PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
set_target_properties(tracer_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/benchmarks")

if(OMPL_INFEAS_BUILD_TESTS)
  add_test(NAME "bench: tracer_bench --quick" COMMAND tracer_bench --quick)
  set_tests_properties("bench: tracer_bench --quick" PROPERTIES LABELS bench)
endif()

add_executable(collision_bench collision_bench.cpp)
target_link_libraries(collision_bench PRIVATE ompl_infeas ompl_infeas_warnings fcl)
target_compile_definitions(collision_bench PRIVATE OMPL_INFEAS_SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes")
target_include_directories(collision_bench PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
set_target_properties(collision_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/benchmarks")
if(OMPL_INFEAS_BUILD_TESTS)
  add_test(NAME "bench: collision_bench --quick" COMMAND collision_bench --quick)
  set_tests_properties("bench: collision_bench --quick" PROPERTIES LABELS bench)
endif()

add_executable(ompl_benchmark ompl_benchmark.cpp)
target_link_libraries(ompl_benchmark PRIVATE ompl_infeas ompl_infeas_warnings)
set_target_properties(ompl_benchmark PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/benchmarks")
if(OMPL_INFEAS_BUILD_TESTS)
  # The harness end to end: logs from a tiny benchmark, the SQLite database, a query (seconds).
  add_test(NAME "bench: OMPL benchmark log to database"
    COMMAND bash -c "set -e
      $<TARGET_FILE:ompl_benchmark> ${PROJECT_SOURCE_DIR}/scenes/point2d_enclosed_goal.yaml --runs 2 --time 60 --planners InfeasibilityPRM,SPARS --log enclosed.log
      $<TARGET_FILE:ompl_benchmark> ${PROJECT_SOURCE_DIR}/scenes/point2d_open_goal.yaml --runs 2 --time 10 --planners InfeasibilityPRM,RRTConnect --log open.log
      rm -f bench.db
      ${PROJECT_SOURCE_DIR}/scripts/benchmark-db bench.db enclosed.log open.log
      python3 ${PROJECT_SOURCE_DIR}/tests/bench/check_benchmark_db.py bench.db point2d_enclosed_goal point2d_open_goal"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties("bench: OMPL benchmark log to database" PROPERTIES LABELS bench TIMEOUT 600)
endif()
