#ifndef OMPL_INFEAS_PROOF_PROOF_FILE_H
#define OMPL_INFEAS_PROOF_PROOF_FILE_H

#include <stdexcept>
#include <string>

#include "ompl_infeas/proof/infeasibility_proof.h"

namespace ompl_infeas::proof
{
    /// \brief A proof file that cannot be read: the message names the file and what is wrong.
    class ProofFileError : public std::runtime_error
    {
    public:
        explicit ProofFileError(const std::string &what) : std::runtime_error(what)
        {
        }
    };

    /// \brief Whether a proof file holds its intersection points or leaves them to the reader.
    enum class ProofPoints
    {
        Stored,   ///< in the payload (format versions 1-4, as each proof was always written)
        Computed  ///< left out; loadProof computes them from the edges and the function (version 5)
    };

    /// \brief Writes a proof (docs/proof-format.md): a text header of "key value" lines ending
    /// with "end_header", then raw little-endian arrays, with the payload's length and FNV-1a
    /// checksum in the header; the oldest version that holds the proof. With ProofPoints::Computed
    /// the points are left out (version 5), which makes a 6-DoF proof about a quarter of the size.
    /// Throws ProofFileError on I/O failure.
    void saveProof(const InfeasibilityProof &proof, const std::string &path, ProofPoints points = ProofPoints::Stored);

    /// \brief Reads a proof written by saveProof, computing its points where the file left them
    /// out (proof/intersection_points.h); a truncated, corrupted or foreign file is a
    /// ProofFileError naming the file and the field. Where \e held is given, it says whether the
    /// file stored the points or they were computed.
    InfeasibilityProof loadProof(const std::string &path, ProofPoints *held = nullptr);
}  // namespace ompl_infeas::proof

#endif
