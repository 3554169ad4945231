// ompl_infeas: the command-line tool. prove finds a path or proves none exists; verify re-checks
// a saved proof; certify brings one to level certified where it can; info describes a scene;
// render draws it (and a proof); repack writes a proof with or without its points; --version
// reports the build and the GPU it sees.
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "commands.h"
#include "usage.h"
#include "ompl_infeas/core/version.h"

namespace
{
    bool asksForHelp(const std::vector<std::string> &args)
    {
        return args.size() == 1 && (args[0] == "--help" || args[0] == "-h");
    }
}  // namespace

int main(int argc, char **argv)
{
    const std::vector<std::string> rest(argv + (argc > 1 ? 2 : 1), argv + argc);
    const std::string command = argc > 1 ? argv[1] : "";
    if (command == "--version" || command == "-V")
    {
        std::cout << ompl_infeas::buildReport();
        return 0;
    }
    if (command == "--help" || command == "-h")
    {
        std::cout << ompl_infeas::cli::kToolUsage;
        return 0;
    }
    // Each command's full options, on stdout: what a user asks for is not an error.
    if (const char *usage = ompl_infeas::cli::commandUsage(command); usage != nullptr && asksForHelp(rest))
    {
        std::cout << usage;
        return 0;
    }
    if (command == "prove")
        return ompl_infeas::cli::prove(rest);
    if (command == "verify")
        return ompl_infeas::cli::verify(rest);
    if (command == "certify")
        return ompl_infeas::cli::certify(rest);
    if (command == "info")
        return ompl_infeas::cli::info(rest);
    if (command == "repack")
        return ompl_infeas::cli::repack(rest);
    if (command == "render")
        return ompl_infeas::cli::render(rest);
    if (!command.empty())
        std::cerr << "ompl_infeas: unknown command '" << command << "'\n";
    std::cerr << ompl_infeas::cli::kToolUsage;
    return 2;
}
