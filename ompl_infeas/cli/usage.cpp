#include "usage.h"

namespace ompl_infeas::cli
{
    const char *const kProveUsage =
        "usage: ompl_infeas prove SCENE [--time S] [--backend auto|cpu|cuda] [--proof FILE] [--seed N]\n"
        "                            [--lambda L] [--subdivision K] [--set PARAMETER=VALUE]...\n"
        "                            [--render FILE.svg|.png|.html] [--refused FILE] [--keep-inert-joints] [--quiet]\n"
        "finds a path or proves that none exists (default --time 60)\n"
        "--set: any planner parameter by name, as MoveIt sets them (e.g. svm_gamma=2000,\n"
        "       colliding_labels=nearest); docs/planner.md lists them\n"
        "--refused: with proof_level=certified and no proof certified, write the refused proof that left\n"
        "       the least to mend (level vertices), for `ompl_infeas certify`\n"
        "--keep-inert-joints: plan in every active joint, also those that move no collision geometry\n"
        "       (by default they are held at their start values: docs/soundness.md, \"Held joints\")\n"
        "exit: 0 path found, 10 proven infeasible, 20 time limit reached, 2 bad input\n";

    const char *const kVerifyUsage =
        "usage: ompl_infeas verify SCENE PROOF\n"
        "checks PROOF against SCENE on its own and prints the level reached: certified (every point of the\n"
        "surface in collision) or vertices (every intersection point)\n"
        "exit: 0 valid, 1 invalid, 2 bad input\n";

    const char *const kCertifyUsage =
        "usage: ompl_infeas certify SCENE PROOF OUT [--levels N] [--patches R] [--patch-width W] [--patch-step S]\n"
        "                              [--patch-target value|probe] [--patch-shape gaussian|wendland] [--finer F]\n"
        "                              [--backend auto|cpu|cuda] [--retry-facets T] [--refused FILE]\n"
        "certifies PROOF's facets (with --finer, of its function traced again on a lattice F times finer, 1-4,\n"
        "default 1: as the proof's own); where certification fails on one side of its surface only, traces its\n"
        "function again at up to N shifted levels (default 3); then, from each refused level in turn (the fewest\n"
        "failures first), up to R rounds of local patches at the failures (default 0), while each round leaves fewer\n"
        "(one that leaves no fewer is tried again with half its change, up to 3 times while each half leaves fewer\n"
        "than the try before), each W fine simplices wide (default 3), changing the function by S times its value at\n"
        "each failure (default 1.5), or with --patch-target probe by what moves the surface to the middle of the band\n"
        "of collision found along the gradient there; a round that met free space at no more than 256 vertices steps\n"
        "back there, by half of its change; then, from each shifted level that met free space at no more than 256\n"
        "vertices (the fewest first), up to R rounds of patches at those vertices that take it back toward M = 0\n"
        "there; --patch-shape wendland makes each patch a bump that is zero beyond about four and a half widths\n"
        "(default gaussian), so that it leaves the rest of the surface where it was; writes the first proof certified\n"
        "to OUT; --backend cuda (auto: where a device is usable) examines the facets on the GPU first, with the same\n"
        "verdicts; where a surface examined whole has at most T facets without a witness (default 64, at most 1000:\n"
        "what verify retries), each is examined again in up to 65536 pieces, so that patches go only where facets\n"
        "still fail; --refused FILE: writes the refused surface that left the fewest failures so far to FILE each\n"
        "time a step leaves fewer (a proof at level vertices, its patches included), for a later certify to start\n"
        "from\n"
        "exit: 0 certified (OUT written), 1 not certified (OUT not written), 2 bad input\n";

    const char *const kInfoUsage =
        "usage: ompl_infeas info SCENE\n"
        "describes SCENE: its robot, joints, obstacles, start and goal, and what it expects\n"
        "exit: 0, 2 bad input\n";

    const char *const kRepackUsage =
        "usage: ompl_infeas repack PROOF OUT [--points computed|stored]\n"
        "writes PROOF again as OUT: --points computed (default) leaves its intersection points out, which\n"
        "every command computes again on reading from its edges and function (a quarter of the size for a\n"
        "6-DoF proof); --points stored writes them in. Its edges and function are unchanged: a point computed\n"
        "again that differs from the stored one by more than verify allows (1e-9) is an error, and OUT is not\n"
        "written\n"
        "exit: 0 written, 1 points differ (OUT not written), 2 bad input\n";

    const char *const kRenderUsage =
        "usage: ompl_infeas render SCENE [--proof FILE] [--out FILE.svg|.png|.html] [--view auto|cspace|workspace]\n"
        "  .svg/.png: 2-3 DoF the configuration space, more the workspace from three sides;\n"
        "  .html: a 3-D viewer of the robot scene (works opened from disk)\n"
        "exit: 0 written, 2 bad input\n";

    const char *const kToolUsage =
        "usage: ompl_infeas prove SCENE [OPTIONS]              a path, or a proof that none exists\n"
        "       ompl_infeas verify SCENE PROOF                 checks a saved proof, and says its level\n"
        "       ompl_infeas certify SCENE PROOF OUT [OPTIONS]  brings a proof to level certified where it can\n"
        "       ompl_infeas info SCENE                         describes a scene\n"
        "       ompl_infeas repack PROOF OUT [OPTIONS]         writes a proof with its points or without\n"
        "       ompl_infeas render SCENE [OPTIONS]             draws a scene, and a proof\n"
        "       ompl_infeas --version                          this build, its libraries and the CUDA devices it sees\n"
        "       ompl_infeas --help                             this text\n"
        "ompl_infeas COMMAND --help: the command's options and exit codes\n";

    const char *commandUsage(const std::string &command)
    {
        if (command == "prove")
            return kProveUsage;
        if (command == "verify")
            return kVerifyUsage;
        if (command == "certify")
            return kCertifyUsage;
        if (command == "info")
            return kInfoUsage;
        if (command == "repack")
            return kRepackUsage;
        if (command == "render")
            return kRenderUsage;
        return nullptr;
    }
}  // namespace ompl_infeas::cli
