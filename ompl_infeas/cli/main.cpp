// ompl_infeas: the command-line tool. Subcommands arrive with the modules they drive (the planner
// brings `prove`, the scene loader `check`); today it reports its build and the GPU it sees.
#include <cstring>
#include <iostream>

#include "ompl_infeas/core/version.h"

namespace
{
    void printUsage(std::ostream &out)
    {
        out << "usage: ompl_infeas --version   this build, its libraries and the CUDA devices it sees\n"
               "       ompl_infeas --help      this text\n";
    }
}  // namespace

int main(int argc, char **argv)
{
    if (argc == 2 && (std::strcmp(argv[1], "--version") == 0 || std::strcmp(argv[1], "-V") == 0))
    {
        std::cout << ompl_infeas::buildReport();
        return 0;
    }
    if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0))
    {
        printUsage(std::cout);
        return 0;
    }
    if (argc >= 2)
        std::cerr << "ompl_infeas: unknown command '" << argv[1] << "'\n";
    printUsage(std::cerr);
    return 2;
}
