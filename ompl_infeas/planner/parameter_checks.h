#ifndef OMPL_INFEAS_PLANNER_PARAMETER_CHECKS_H
#define OMPL_INFEAS_PLANNER_PARAMETER_CHECKS_H

// The checks every planner parameter's setter makes, so that a value set by name (MoveIt's
// ompl_planning.yaml, `prove --set`, OMPL's benchmark harness) that the planner cannot use is
// refused at once with the same wording, instead of being clamped or read as "auto" in silence.

#include <cmath>
#include <initializer_list>
#include <sstream>
#include <string>

#include <ompl/util/Exception.h>

namespace ompl_infeas::detail
{
    /// \brief The integer \p value of parameter \p name, or ompl::Exception("NAME must be >= MIN, got VALUE").
    inline int checkedAtLeast(const std::string &planner, const char *name, int value, int min)
    {
        if (value < min)
            throw ompl::Exception(planner, std::string(name) + " must be >= " + std::to_string(min) + ", got " +
                                               std::to_string(value));
        return value;
    }

    /// \brief The integer \p value of parameter \p name, or ompl::Exception("NAME must be
    /// MIN-MAX, got VALUE").
    inline int checkedBetween(const std::string &planner, const char *name, int value, int min, int max)
    {
        if (value < min || value > max)
            throw ompl::Exception(planner, std::string(name) + " must be " + std::to_string(min) + "-" +
                                               std::to_string(max) + ", got " + std::to_string(value));
        return value;
    }

    /// \brief The real \p value of parameter \p name: finite and at least \p min (above it when
    /// \p strict), or ompl::Exception("NAME must be a finite number >= MIN, got VALUE").
    inline double checkedFinite(const std::string &planner, const char *name, double value, double min,
                                bool strict = false)
    {
        if (!std::isfinite(value) || value < min || (strict && value == min))
        {
            std::ostringstream why;
            why << name << " must be a finite number " << (strict ? "> " : ">= ") << min << ", got " << value;
            throw ompl::Exception(planner, why.str());
        }
        return value;
    }

    /// \brief The text \p value of parameter \p name if it is one of \p choices, or
    /// ompl::Exception("NAME must be 'A', 'B' or 'C', got 'VALUE'").
    inline const std::string &checkedChoice(const std::string &planner, const char *name, const std::string &value,
                                            std::initializer_list<const char *> choices)
    {
        std::string listed;
        std::size_t k = 0;
        for (const char *choice : choices)
        {
            if (value == choice)
                return value;
            listed += (k == 0 ? "" : k + 1 == choices.size() ? " or " : ", ") + std::string("'") + choice + "'";
            ++k;
        }
        throw ompl::Exception(planner, std::string(name) + " must be " + listed + ", got '" + value + "'");
    }
}  // namespace ompl_infeas::detail

#endif
