// The benchmarks' main: what a run throws (a missing file, a bad number) is reported on stderr
// with the program's name, and the exit code is 2, as the command-line tool's bad input is.
#ifndef OMPL_INFEAS_BENCHMARKS_BENCH_MAIN_H
#define OMPL_INFEAS_BENCHMARKS_BENCH_MAIN_H

#include <cmath>
#include <cstdio>
#include <exception>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>
#include "ompl_infeas/core/parse_number.h"

namespace bench_main
{
    /// A benchmark that ran its defaults on a mistyped option would report numbers for a run
    /// nobody asked for, so an argument it does not know is an error, with its usage line.
    [[noreturn]] inline void unknownArgument(const std::string &argument, const char *usage)
    {
        throw std::invalid_argument("unknown argument '" + argument + "'; usage: " + usage);
    }

    /// Throws unknownArgument for the first argument that looks like an option ("--..."): for
    /// the positional arguments left once a benchmark has taken its options.
    inline void noOptionsLeft(const std::vector<std::string> &args, const char *usage)
    {
        for (const std::string &a : args)
            if (a.rfind("--", 0) == 0)
                unknownArgument(a, usage);
    }

    /// Throws unknownArgument unless every argument is one of \e allowed.
    inline void onlyFlags(const std::vector<std::string> &args, std::initializer_list<const char *> allowed,
                          const char *usage)
    {
        for (const std::string &a : args)
        {
            bool known = false;
            for (const char *flag : allowed)
                known = known || a == flag;
            if (!known)
                unknownArgument(a, usage);
        }
    }

    /// An option's value as a whole number >= \e minimum; otherwise an error naming the option.
    inline long wholeNumber(const std::string &option, const std::string &text, long minimum)
    {
        long value = 0;
        if (!ompl_infeas::parseWhole(text, value) || value < minimum)
            throw std::invalid_argument(option + " expects a whole number >= " + std::to_string(minimum) + ", got '" +
                                        text + "'");
        return value;
    }

    /// An option's value as a number > 0; otherwise an error naming the option.
    inline double positiveNumber(const std::string &option, const std::string &text)
    {
        double value = 0.0;
        if (!ompl_infeas::parseWhole(text, value) || !std::isfinite(value) || !(value > 0.0))
            throw std::invalid_argument(option + " expects a number > 0, got '" + text + "'");
        return value;
    }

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
