#ifndef OMPL_INFEAS_CORE_PARSE_NUMBER_H
#define OMPL_INFEAS_CORE_PARSE_NUMBER_H

#include <exception>
#include <string>

namespace ompl_infeas
{
    /// \brief Parses the whole of \e text as a number; false for empty text, trailing characters
    /// or out-of-range values (so "12abc" and "" are errors, not 12 and 0).
    inline bool parseWhole(const std::string &text, double &out)
    {
        try
        {
            std::size_t used = 0;
            out = std::stod(text, &used);
            return used == text.size();
        }
        catch (const std::exception &)
        {
            return false;
        }
    }

    inline bool parseWhole(const std::string &text, long &out)
    {
        try
        {
            std::size_t used = 0;
            out = std::stol(text, &used);
            return used == text.size();
        }
        catch (const std::exception &)
        {
            return false;
        }
    }
}  // namespace ompl_infeas

#endif
