#ifndef OMPL_INFEAS_LEARNING_UNIT_CLOUD_H
#define OMPL_INFEAS_LEARNING_UNIT_CLOUD_H

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace ompl_infeas::learning
{
    /// \brief Configurations mapped into the unit cube of the bounds, with a k-d tree over them
    /// for exact nearest-neighbour distances. Queries are const and safe from many threads.
    class UnitCloud
    {
    public:
        UnitCloud(const std::vector<std::vector<double>> &rows, const Eigen::VectorXd &lower,
                  const Eigen::VectorXd &width);

        std::size_t size() const
        {
            return count_;
        }
        /// \brief Row \e r (input order) in unit coordinates.
        const double *row(std::size_t r) const
        {
            return coordinates_.data() + r * static_cast<std::size_t>(n_);
        }
        /// \brief Distance from \e q (unit coordinates) to the nearest row; +inf when empty.
        double nearestDistance(const double *q) const;

    private:
        struct Node
        {
            std::uint32_t begin, end;  // rows order_[begin, end) below this node
            std::int32_t axis;         // split axis, -1 for a leaf
            double split;
            std::uint32_t left, right;
        };
        std::uint32_t build(std::uint32_t begin, std::uint32_t end, int depthLeft);
        void search(std::uint32_t node, const double *q, double &best) const;

        int n_;
        std::size_t count_;
        std::vector<double> coordinates_;
        std::vector<std::uint32_t> order_;
        std::vector<Node> nodes_;
    };
}  // namespace ompl_infeas::learning

#endif
