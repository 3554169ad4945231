# Benchmarks: performance targets are ratios measured side by side in one run (never in tests).
# FCL (a baseline for collision checking) and GUDHI (a baseline for tracing) are found by
# cmake/Dependencies.cmake when OMPL_INFEAS_BUILD_BENCHMARKS is ON; the benchmark programs arrive
# with the modules they measure, and their results go to benchmarks/RESULTS.md.
