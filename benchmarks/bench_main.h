// The benchmarks' main: what a run throws (a missing file, a bad number) is reported on stderr
// with the program's name, and the exit code is 2, as the command-line tool's bad input is.
#ifndef OMPL_INFEAS_BENCHMARKS_BENCH_MAIN_H
#define OMPL_INFEAS_BENCHMARKS_BENCH_MAIN_H

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace bench_main
{
    /// run(arguments after the program name), or 2 when it throws.
    template <class Run>
    int reportingErrors(const char *program, int argc, char **argv, Run &&run)
    {
        try
        {
            return run(std::vector<std::string>(argv + 1, argv + argc));
        }
        catch (const std::exception &e)
        {
            std::fprintf(stderr, "%s: %s\n", program, e.what());
            return 2;
        }
    }
}  // namespace bench_main

#endif
