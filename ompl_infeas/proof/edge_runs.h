#ifndef OMPL_INFEAS_PROOF_EDGE_RUNS_H
#define OMPL_INFEAS_PROOF_EDGE_RUNS_H

/// \file
/// \brief How certification shares a proof's traced edges among its CPU workers and a device:
/// runs of consecutive edges handed out as workers come free, the device's run sized to its
/// measured speed against the CPU workers'. Which worker takes which edges changes no count and
/// no example: each run is tallied alone and the tallies are merged in edge order.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <mutex>

namespace ompl_infeas::proof::detail
{
    /// \brief Hands out runs of consecutive edges of [0, edges) and keeps the device's turn.
    ///
    /// Why not fixed slices, one per thread, each worker waiting its turn on the device (as
    /// certification did until 2026-12-23): a device slower than the CPU workers together then
    /// sets the pace of all of them, and a slice of expensive facets keeps one worker busy
    /// after the rest are done. Here a worker that finds the device busy walks a short run
    /// itself, so the device only adds to what the CPU does; and near the end the device takes
    /// only the share of what is left that it should finish when the CPU workers do.
    class EdgeRuns
    {
    public:
        /// \param edges the traced edges; \param workers the CPU workers sharing them (one of which
        /// feeds the device while it holds its turn); \param cpuRun a CPU worker's run; \param
        /// deviceRun the longest run the device is given.
        EdgeRuns(std::size_t edges, std::size_t workers, std::size_t cpuRun, std::size_t deviceRun)
          : edges_(edges)
          , workers_(std::max<std::size_t>(1, workers))
          , cpuRun_(std::max<std::size_t>(1, cpuRun))
          , deviceRun_(std::max<std::size_t>(1, deviceRun))
        {
        }

        /// \brief Claims the next run of up to \e length edges: false when none is left.
        bool claim(std::size_t length, std::size_t &begin, std::size_t &end)
        {
            begin = next_.fetch_add(length);
            if (begin >= edges_)
                return false;
            end = std::min(edges_, begin + length);
            return true;
        }

        std::size_t cpuRun() const
        {
            return cpuRun_;
        }

        /// \brief The device's next run: what it would finish, at the speeds measured so far,
        /// when the CPU workers other than its feeder finish the rest (before any measurement,
        /// an equal share), at least a CPU run (or the device's longest, if shorter) and at most the
        /// device's longest.
        std::size_t deviceRun() const
        {
            const std::size_t claimed = next_.load();
            const std::size_t left = claimed < edges_ ? edges_ - claimed : 0;
            double share = 1.0 / static_cast<double>(workers_);
            {
                const std::lock_guard<std::mutex> lock(rates_);
                const double device = deviceSeconds_ > 0.0 ? deviceEdges_ / deviceSeconds_ : 0.0;
                const double cpu = cpuSeconds_ > 0.0 ? cpuEdges_ / cpuSeconds_ : 0.0;
                const double others = static_cast<double>(workers_ > 1 ? workers_ - 1 : 1) * cpu;
                if (device > 0.0 && cpu > 0.0)
                    share = device / (device + others);
            }
            const auto length = static_cast<std::size_t>(share * static_cast<double>(left));
            return std::clamp(length, std::min(cpuRun_, deviceRun_), deviceRun_);
        }

        /// \brief Takes the device's turn if no worker holds it: true when this worker now does.
        bool takeDevice()
        {
            return !deviceHeld_.exchange(true);
        }

        void releaseDevice()
        {
            deviceHeld_.store(false);
        }

        /// \brief One run's edges and wall time, walked by a CPU worker or examined on the device.
        void recordCpu(std::size_t edges, double seconds)
        {
            const std::lock_guard<std::mutex> lock(rates_);
            cpuEdges_ += static_cast<double>(edges);
            cpuSeconds_ += seconds;
        }

        void recordDevice(std::size_t edges, double seconds)
        {
            const std::lock_guard<std::mutex> lock(rates_);
            deviceEdges_ += static_cast<double>(edges);
            deviceSeconds_ += seconds;
        }

    private:
        const std::size_t edges_, workers_, cpuRun_, deviceRun_;
        std::atomic<std::size_t> next_{0};
        std::atomic<bool> deviceHeld_{false};
        mutable std::mutex rates_;
        double cpuEdges_{0.0}, cpuSeconds_{0.0}, deviceEdges_{0.0}, deviceSeconds_{0.0};
    };
}  // namespace ompl_infeas::proof::detail

#endif
