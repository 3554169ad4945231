#ifndef OMPL_INFEAS_CUDA_DEVICE_LIST_H
#define OMPL_INFEAS_CUDA_DEVICE_LIST_H

#include <string>
#include <vector>

namespace ompl_infeas::cuda
{
    /// \brief The planner's `devices` parameter: "all" (every usable device, once each) or a
    /// comma-separated list of device indices. An index may repeat: each entry is one share of
    /// the batch triangulation, so "0,0" splits it in two on one GPU (the test that a split
    /// gives one GPU's result, on a machine with one).
    struct DeviceList
    {
        bool all{true};
        std::vector<int> indices;
    };

    /// \brief Parses \e text ("all", or indices such as "0,1,2" with optional spaces). Throws
    /// std::invalid_argument that quotes the text and says what was expected.
    DeviceList parseDeviceList(const std::string &text);

    /// \brief The text parseDeviceList reads back to \e list.
    std::string deviceListName(const DeviceList &list);

    /// \brief The device of each share given \e usable devices: 0..usable-1 for "all", else the
    /// listed indices. Throws std::invalid_argument naming an index that is not below \e usable,
    /// or when "all" meets no device.
    std::vector<int> resolveDeviceList(const DeviceList &list, int usable);
}  // namespace ompl_infeas::cuda

#endif
