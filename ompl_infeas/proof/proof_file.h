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

    /// \brief Writes a proof in format version 1 (docs/proof-format.md): a text header of
    /// "key value" lines ending with "end_header", then raw little-endian arrays, with the
    /// payload's length and FNV-1a checksum in the header. Throws ProofFileError on I/O failure.
    void saveProof(const InfeasibilityProof &proof, const std::string &path);

    /// \brief Reads a proof written by saveProof; a truncated, corrupted or foreign file is a
    /// ProofFileError naming the file and the field.
    InfeasibilityProof loadProof(const std::string &path);
}  // namespace ompl_infeas::proof

#endif
