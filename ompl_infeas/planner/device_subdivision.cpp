#include "ompl_infeas/planner/device_subdivision.h"

#include <stdexcept>

namespace ompl_infeas::detail
{
    DeviceSubdivision::DeviceSubdivision(const manifold::RbfView &function, const cuda::SubdivisionGeometry &geometry,
                                         const std::vector<int> &devices,
                                         const std::vector<cuda::DeviceCollisionChecker *> &checkers,
                                         const double *lower, const double *width, std::size_t memoryCap)
    {
        if (devices.empty() || checkers.size() != devices.size())
            throw std::invalid_argument("DeviceSubdivision: " + std::to_string(devices.size()) + " devices and " +
                                        std::to_string(checkers.size()) +
                                        " checkers; expected at least one device and one checker slot each");
        std::vector<tracing::SubdivisionShare> shares;
        for (std::size_t i = 0; i < devices.size(); ++i)
        {
            auto subdivider = std::make_unique<cuda::DeviceSubdivider>(function, geometry, devices[i]);
            if (memoryCap > 0)
                subdivider->setMemoryCap(memoryCap);
            if (checkers[i] != nullptr)
                subdivider->checkPointsWith(checkers[i], lower, width);
            cuda::DeviceSubdivider *s = subdivider.get();
            shares.push_back({[s](const std::int32_t *bases, const std::uint8_t *orders, std::size_t count,
                                  tracing::FineCrossingBatch &out) { s->subdivide(bases, orders, count, out); },
                              [s](const coxeter::EdgeKey *edges, std::size_t count, const std::int32_t *processedBases,
                                  const std::uint8_t *processedOrders, std::size_t processedCount,
                                  std::vector<std::int32_t> &bases, std::vector<std::uint8_t> &orders) {
                                  s->uncovered(edges, count, processedBases, processedOrders, processedCount, bases,
                                               orders);
                              }});
            subdividers_.push_back(std::move(subdivider));
        }
        if (shares.size() == 1)
        {
            attached_ = shares.front();
            return;
        }
        joined_ = std::make_unique<tracing::SubdivisionShares>(std::move(shares), geometry.dimension);
        tracing::SubdivisionShares *joined = joined_.get();
        attached_.subdivide = [joined](const std::int32_t *bases, const std::uint8_t *orders, std::size_t count,
                                       tracing::FineCrossingBatch &out) { joined->subdivide(bases, orders, count, out); };
        attached_.uncovered = [joined](const coxeter::EdgeKey *edges, std::size_t count,
                                       const std::int32_t *processedBases, const std::uint8_t *processedOrders,
                                       std::size_t processedCount, std::vector<std::int32_t> &bases,
                                       std::vector<std::uint8_t> &orders) {
            joined->uncovered(edges, count, processedBases, processedOrders, processedCount, bases, orders);
        };
    }

    void DeviceSubdivision::attach(tracing::BatchOptions &batch, std::size_t perShare)
    {
        batch.batchSize = perShare * subdividers_.size();
        batch.subdivideBatch = attached_.subdivide;
        batch.uncoveredBatch = attached_.uncovered;
    }
}  // namespace ompl_infeas::detail
