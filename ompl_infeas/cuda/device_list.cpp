#include "ompl_infeas/cuda/device_list.h"

#include <cctype>
#include <stdexcept>

namespace ompl_infeas::cuda
{
    namespace
    {
        // More shares than this is a typo, not a host: eight GPUs with a few shares each.
        constexpr std::size_t kMostEntries = 64;

        [[noreturn]] void refuse(const std::string &text, const std::string &why)
        {
            throw std::invalid_argument("devices '" + text + "': " + why +
                                        "; expected 'all' or device indices separated by commas, such as '0,1'");
        }
    }  // namespace

    DeviceList parseDeviceList(const std::string &text)
    {
        std::string compact;
        for (const char c : text)
            if (std::isspace(static_cast<unsigned char>(c)) == 0)
                compact += c;
        DeviceList list;
        if (compact == "all")
            return list;
        list.all = false;
        if (compact.empty())
            refuse(text, "empty");
        std::size_t at = 0;
        while (at <= compact.size())
        {
            const std::size_t comma = compact.find(',', at);
            const std::string entry = compact.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
            if (entry.empty())
                refuse(text, "an empty entry");
            if (entry.size() > 4)
                refuse(text, "index '" + entry + "' is too long");
            int index = 0;
            for (const char c : entry)
            {
                if (std::isdigit(static_cast<unsigned char>(c)) == 0)
                    refuse(text, "'" + entry + "' is not a device index");
                index = index * 10 + (c - '0');
            }
            list.indices.push_back(index);
            if (list.indices.size() > kMostEntries)
                refuse(text, "more than " + std::to_string(kMostEntries) + " entries");
            if (comma == std::string::npos)
                break;
            at = comma + 1;
        }
        return list;
    }

    std::string deviceListName(const DeviceList &list)
    {
        if (list.all)
            return "all";
        std::string name;
        for (const int index : list.indices)
            name += (name.empty() ? "" : ",") + std::to_string(index);
        return name;
    }

    std::vector<int> resolveDeviceList(const DeviceList &list, int usable)
    {
        if (list.all)
        {
            if (usable < 1)
                throw std::invalid_argument("devices 'all': no usable CUDA device");
            std::vector<int> every(static_cast<std::size_t>(usable));
            for (int i = 0; i < usable; ++i)
                every[static_cast<std::size_t>(i)] = i;
            return every;
        }
        for (const int index : list.indices)
            if (index >= usable)
                throw std::invalid_argument("devices '" + deviceListName(list) + "': device " + std::to_string(index) +
                                            " does not exist (" + std::to_string(usable) + " usable)");
        return list.indices;
    }
}  // namespace ompl_infeas::cuda
