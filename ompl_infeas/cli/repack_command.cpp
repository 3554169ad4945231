#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "usage.h"
#include "ompl_infeas/proof/intersection_points.h"
#include "ompl_infeas/proof/proof_file.h"

namespace ompl_infeas::cli
{
    int repack(const std::vector<std::string> &args)
    {
        std::vector<std::string> files;
        proof::ProofPoints points = proof::ProofPoints::Computed;
        for (std::size_t a = 0; a < args.size(); ++a)
        {
            if (args[a] == "--points")
            {
                if (a + 1 >= args.size())
                    return badInput("repack", "--points needs a value", kRepackUsage);
                const std::string &value = args[++a];
                if (value != "computed" && value != "stored")
                    return badInput("repack", "--points must be computed or stored, got '" + value + "'", kRepackUsage);
                points = value == "computed" ? proof::ProofPoints::Computed : proof::ProofPoints::Stored;
            }
            else if (!args[a].empty() && args[a][0] == '-')
                return badInput("repack", "unknown option '" + args[a] + "'", kRepackUsage);
            else
                files.push_back(args[a]);
        }
        if (files.size() != 2)
            return badInput("repack", "expected PROOF and OUT", kRepackUsage);
        try
        {
            if (std::filesystem::exists(files[1]) && std::filesystem::equivalent(files[0], files[1]))
                return badInput("repack", "OUT is PROOF: write the repacked proof to another file", kRepackUsage);
            proof::ProofPoints held = proof::ProofPoints::Stored;
            const proof::InfeasibilityProof p = proof::loadProof(files[0], &held);
            if (held == proof::ProofPoints::Computed)
                std::printf("%s: %zu edges; their points computed as it was read (it stores none)\n", files[0].c_str(),
                            p.edges.size());
            else
            {
                // Stored points must agree with those the edges and function give, or the
                // repacked proof would be another.
                const proof::PointsAgreement agreement = proof::comparePoints(p, proof::intersectionPoints(p));
                std::printf("%s: %zu edges; %zu of their points computed again bit for bit, %zu more than %.0e off "
                            "(at most %.3g)\n",
                            files[0].c_str(), p.edges.size(), agreement.identical, agreement.beyondTolerance,
                            proof::kPointTolerance, agreement.largest);
                if (agreement.beyondTolerance > 0)
                {
                    std::printf("not written: %zu stored points are not where the proof's edges and function put "
                                "them\n",
                                agreement.beyondTolerance);
                    return 1;
                }
            }
            proof::saveProof(p, files[1], points);
            std::printf("wrote %s (points %s, %ju bytes)\n", files[1].c_str(),
                        points == proof::ProofPoints::Computed ? "computed" : "stored",
                        static_cast<std::uintmax_t>(std::filesystem::file_size(files[1])));
            return 0;
        }
        catch (const std::exception &e)
        {
            std::cerr << "ompl_infeas repack: " << e.what() << "\n";
            return kBadInput;
        }
    }
}  // namespace ompl_infeas::cli
