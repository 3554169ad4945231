// The subcommands of the ompl_infeas tool. Each returns the process exit code.
#ifndef OMPL_INFEAS_CLI_COMMANDS_H
#define OMPL_INFEAS_CLI_COMMANDS_H

#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace ompl_infeas::cli
{
    /// Exit codes of `prove` (documented in the usage text and README).
    constexpr int kPathFound = 0;
    constexpr int kBadInput = 2;
    constexpr int kInfeasible = 10;
    constexpr int kTimeLimit = 20;

    /// Writes "ompl_infeas COMMAND: MESSAGE" and the command's usage to stderr; returns kBadInput.
    inline int badInput(const char *command, const std::string &message, const char *usage)
    {
        std::cerr << "ompl_infeas " << command << ": " << message << "\n" << usage;
        return kBadInput;
    }

    /// An argument that matched none of a command's options: an unknown option, the scene file,
    /// or one scene file too many. Returns the error message, or nothing when \e a was taken as
    /// the scene file.
    inline std::optional<std::string> takeSceneArgument(const std::string &a, std::string &sceneFile)
    {
        if (!a.empty() && a[0] == '-')
            return "unknown option '" + a + "'";
        if (!sceneFile.empty())
            return std::string("more than one scene file given");
        sceneFile = a;
        return std::nullopt;
    }

    int prove(const std::vector<std::string> &args);
    int verify(const std::vector<std::string> &args);
    int certify(const std::vector<std::string> &args);
    int info(const std::vector<std::string> &args);
    int repack(const std::vector<std::string> &args);
    int render(const std::vector<std::string> &args);
}  // namespace ompl_infeas::cli

#endif
