# Benchmarks: performance targets are ratios measured side by side in one run (never in tests).
# Each program has a --quick mode that ctest runs as a smoke test (label "bench"), so that the
# benchmarks keep building and running; their full results go to benchmarks/RESULTS.md.

# ompl_infeas_add_benchmark(NAME LIBS ... [QUICK]): one program per source file NAME.cpp, built
# into build/benchmarks, with the test support headers; QUICK adds its --quick smoke test.
function(ompl_infeas_add_benchmark name)
  cmake_parse_arguments(arg "QUICK" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ompl_infeas ompl_infeas_warnings ${arg_LIBS})
  target_compile_definitions(${name} PRIVATE OMPL_INFEAS_SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes")
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests/support" "${CMAKE_CURRENT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/benchmarks")
  if(arg_QUICK AND OMPL_INFEAS_BUILD_TESTS)
    add_test(NAME "bench: ${name} --quick" COMMAND ${name} --quick)
    set_tests_properties("bench: ${name} --quick" PROPERTIES LABELS bench)
  endif()
  if(OMPL_INFEAS_BUILD_TESTS)
    # A mistyped option must stop the run (exit 2, the option named), not run the defaults.
    add_test(NAME "bench: ${name} refuses an unknown option"
      COMMAND bash -c "out=$($<TARGET_FILE:${name}> --no-such-option 2>&1); rc=$?; echo \"$out\"
        test $rc -eq 2 && echo \"$out\" | grep -q \"${name}: unknown argument '--no-such-option'\"")
    set_tests_properties("bench: ${name} refuses an unknown option" PROPERTIES LABELS bench)
  endif()
endfunction()

ompl_infeas_add_benchmark(tracer_bench QUICK LIBS GUDHI::GUDHI)
ompl_infeas_add_benchmark(collision_bench QUICK LIBS fcl)
ompl_infeas_add_benchmark(ompl_benchmark)
ompl_infeas_add_benchmark(svm_bench QUICK LIBS libsvm::libsvm)
ompl_infeas_add_benchmark(rbf_bench QUICK)
ompl_infeas_add_benchmark(subdivide_bench QUICK)
ompl_infeas_add_benchmark(ptc_latency QUICK)
ompl_infeas_add_benchmark(certify_bench QUICK)
target_compile_definitions(certify_bench PRIVATE
  OMPL_INFEAS_TEST_PROOF="${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof")
# Not a timing: the Monte Carlo check of a proof's surface, beside certification's bounds.
ompl_infeas_add_benchmark(surface_sample QUICK)
target_compile_definitions(surface_sample PRIVATE
  OMPL_INFEAS_TEST_PROOF="${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal.proof")
# Not a timing either: where a proof's certification fails, and tracing shifted levels.
ompl_infeas_add_benchmark(level_shift QUICK)
target_compile_definitions(level_shift PRIVATE
  OMPL_INFEAS_TEST_PROOF="${PROJECT_SOURCE_DIR}/tests/data/point2d_enclosed_goal_chord.proof")
if(OMPL_INFEAS_HAVE_CUDA)
  # The device's dedupe, two ways; it reaches into the kernels library's internals.
  ompl_infeas_add_benchmark(dedupe_bench QUICK LIBS ompl_infeas_kernels)
  target_include_directories(dedupe_bench PRIVATE "${PROJECT_SOURCE_DIR}/kernels")
endif()

if(OMPL_INFEAS_BUILD_TESTS)
  # A bad number in an option is named with the option (exit 2), never an uncaught "stoul".
  add_test(NAME "bench: bad numbers are named with their option"
    COMMAND bash -c "set -u
      expect() { out=$(\"$@\" 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 || { echo \"exit $rc: $*\"; exit 1; }; }
      expect $<TARGET_FILE:surface_sample> --edges 12x a b; echo \"$out\" | grep -q -- \"--edges expects a whole number\" || exit 1
      expect $<TARGET_FILE:ompl_benchmark> s --runs x; echo \"$out\" | grep -q -- \"--runs expects a whole number\" || exit 1
      expect $<TARGET_FILE:ompl_benchmark> s --time nan; echo \"$out\" | grep -q -- \"--time expects a number > 0\" || exit 1
      expect $<TARGET_FILE:ptc_latency> 0; echo \"$out\" | grep -q \"RUNS expects a whole number >= 1\" || exit 1
      expect $<TARGET_FILE:certify_bench> --threads -1 a b; echo \"$out\" | grep -q -- \"--threads expects a whole number\" || exit 1
      expect $<TARGET_FILE:level_shift> --edge-sample y a b; echo \"$out\" | grep -q -- \"--edge-sample expects a whole number\" || exit 1")
  set_tests_properties("bench: bad numbers are named with their option" PROPERTIES LABELS bench)

  # A proof whose held joint moves geometry in the scene given is of another problem: the proof
  # benchmarks refuse to measure it (exit 2, the joint named) rather than measure the wrong one.
  set(held_proof "${PROJECT_BINARY_DIR}/tests/cli/held.proof")
  set(offset_scene "${PROJECT_SOURCE_DIR}/tests/data/point2d_roll_offset.yaml")
  add_test(NAME "bench: proof benchmarks refuse a held joint that moves geometry"
    COMMAND bash -c "set -u
      for b in $<TARGET_FILE:certify_bench> $<TARGET_FILE:surface_sample> $<TARGET_FILE:level_shift>; do
        out=$(\"$b\" ${offset_scene} ${held_proof} 2>&1); rc=$?; echo \"$out\"
        test $rc -eq 2 || { echo \"exit $rc: $b\"; exit 1; }
        echo \"$out\" | grep -q \"point2d_roll_offset.yaml: the proof is not one of this scene's problem; the held joint 'roll' moves collision geometry\" || exit 1
      done")
  set_tests_properties("bench: proof benchmarks refuse a held joint that moves geometry" PROPERTIES LABELS bench
    DEPENDS "cli: prove-held-joint")

  # The harness end to end: logs from a tiny benchmark, the SQLite database, a query (seconds).
  add_test(NAME "bench: OMPL benchmark log to database"
    COMMAND bash -c "set -e
      $<TARGET_FILE:ompl_benchmark> ${PROJECT_SOURCE_DIR}/scenes/point2d_enclosed_goal.yaml --runs 2 --time 60 --planners InfeasibilityPRM,SPARS --log enclosed.log
      $<TARGET_FILE:ompl_benchmark> ${PROJECT_SOURCE_DIR}/scenes/point2d_open_goal.yaml --runs 2 --time 10 --planners InfeasibilityPRM,RRTConnect --log open.log
      rm -f bench.db
      ${PROJECT_SOURCE_DIR}/scripts/benchmark-db bench.db enclosed.log open.log
      python3 ${PROJECT_SOURCE_DIR}/tests/bench/check_benchmark_db.py bench.db point2d_enclosed_goal point2d_open_goal
      rm -f bench.svg bench.png
      ${PROJECT_SOURCE_DIR}/scripts/benchmark-plot bench.db bench.svg
      ${PROJECT_SOURCE_DIR}/scripts/benchmark-plot bench.db bench.png
      grep -q 'point2d_enclosed_goal: answers' bench.svg
      grep -q 'verified proof' bench.svg
      test \$(stat -c %s bench.png) -gt 10000"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties("bench: OMPL benchmark log to database" PROPERTIES LABELS bench TIMEOUT 600)
endif()
