#ifndef OMPL_INFEAS_CUDA_FACET_CERTIFIER_H
#define OMPL_INFEAS_CUDA_FACET_CERTIFIER_H

#include <cstddef>
#include <functional>
#include <memory>

#include "ompl_infeas/proof/certification_tables.h"

namespace ompl_infeas::cuda
{
    /// \brief Examines facets of a proof's surface on a CUDA device: one thread per facet walks
    /// its pieces with the CPU's code (proof/piece_certifier.h) on a stack of fixed depth, in
    /// double precision with the portable exp and sin/cos, so that a facet it certifies is one
    /// the CPU certifies, with the same counts. A facet it does not certify (free, uncertified,
    /// or deeper than its stack) is left to the CPU.
    class DeviceFacetCertifier
    {
    public:
        /// \brief Uploads \e tables (the scene's arrays their view points at, the speed and
        /// curvature bounds) to \e device. Throws CudaError when no device is usable or the
        /// library was built without the CUDA backend.
        explicit DeviceFacetCertifier(const proof::CertificationTables &tables, int device = 0);
        ~DeviceFacetCertifier();
        DeviceFacetCertifier(const DeviceFacetCertifier &) = delete;
        DeviceFacetCertifier &operator=(const DeviceFacetCertifier &) = delete;

        /// \brief One FacetPrecheck per facet of \e simplices (proof::FacetBatchExaminer's
        /// layout). Safe to call from several threads: their batches take turns on the device.
        /// Batches are sized to the device memory; an out-of-memory answer halves them first.
        void examine(const double *simplices, std::size_t count, proof::FacetPrecheck *out);

        /// \brief Uploads a proof's surface (its function, lattice map and traced edges) for
        /// examineEdges; a later call replaces it.
        void attachSurface(const proof::SurfaceTables &surface);

        /// \brief proof::EdgeBatchExaminer on the device: one thread per edge enumerates the
        /// facets it owns and examines them (proof::precheckEdge). Needs attachSurface first.
        void examineEdges(std::size_t first, std::size_t count, std::size_t stride, proof::EdgePrecheck *out);

        /// \brief The depth of the device's stack of pieces: facets that need more are the CPU's.
        static int stackDepth();
        /// \brief Kernel time of all examine calls so far, from CUDA events, in milliseconds.
        double kernelMilliseconds() const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };

    /// \brief For CertificationOptions::batchExaminer: makes a DeviceFacetCertifier on \e device
    /// for each certification's tables (throws CudaError, as its constructor does, and the
    /// certification then runs on the CPU alone).
    std::function<proof::FacetBatchExaminer(const proof::CertificationTables &)> deviceFacetExaminer(int device = 0);

    /// \brief For CertificationOptions::edgeExaminer: a DeviceFacetCertifier on \e device with the
    /// certification's surface attached, examining whole edges.
    std::function<proof::EdgeBatchExaminer(const proof::CertificationTables &, const proof::SurfaceTables &)>
    deviceEdgeExaminer(int device = 0);
}  // namespace ompl_infeas::cuda

#endif
