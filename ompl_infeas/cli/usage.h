// The usage text of each ompl_infeas command, in one place: the command prints it on bad input,
// `ompl_infeas COMMAND --help` prints it to stdout, and `ompl_infeas --help` lists every command.
#ifndef OMPL_INFEAS_CLI_USAGE_H
#define OMPL_INFEAS_CLI_USAGE_H

#include <string>

namespace ompl_infeas::cli
{
    extern const char *const kProveUsage;
    extern const char *const kVerifyUsage;
    extern const char *const kCertifyUsage;
    extern const char *const kInfoUsage;
    extern const char *const kRepackUsage;
    extern const char *const kRenderUsage;

    /// \brief The usage text of \e command, or nullptr when there is no such command.
    const char *commandUsage(const std::string &command);

    /// \brief The tool's own usage: one synopsis line per command, and where their options are.
    extern const char *const kToolUsage;
}  // namespace ompl_infeas::cli

#endif
