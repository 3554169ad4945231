// ompl_infeas: the command-line tool. prove finds a path or proves none exists; verify re-checks
// a saved proof; certify brings one to level certified where it can; info describes a scene;
// render draws it (and a proof); --version reports the build and the GPU it sees.
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "commands.h"
#include "ompl_infeas/core/version.h"

namespace
{
    void printUsage(std::ostream &out)
    {
        out << "usage: ompl_infeas prove SCENE [--time S] [--backend auto|cpu|cuda] [--proof FILE] [--seed N]\n"
               "                         [--render FILE.svg|.png|.html] [--quiet]\n"
               "       ompl_infeas verify SCENE PROOF\n"
               "       ompl_infeas certify SCENE PROOF OUT [--levels N] [--patches R] [--patch-width W]\n"
               "                                                    a proof at level certified, shifting or patching its level\n"
               "       ompl_infeas info SCENE\n"
               "       ompl_infeas render SCENE [--proof FILE] [--out FILE.svg|.png|.html] [--view auto|cspace|workspace]\n"
               "       ompl_infeas --version   this build, its libraries and the CUDA devices it sees\n"
               "       ompl_infeas --help      this text\n"
               "prove exits 0 (path found), 10 (proven infeasible), 20 (time limit), 2 (bad input);\n"
               "verify exits 0 (valid), 1 (invalid), 2 (bad input); certify 0 (certified, OUT written), 1 (not), 2.\n";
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
        printUsage(std::cout);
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
    if (command == "render")
        return ompl_infeas::cli::render(rest);
    if (!command.empty())
        std::cerr << "ompl_infeas: unknown command '" << command << "'\n";
    printUsage(std::cerr);
    return 2;
}
