#include "ompl_infeas/learning/kernel_row_cache.h"

#include <algorithm>
#include <cmath>

#include "ompl_infeas/manifold/function_views.h"

namespace ompl_infeas::learning
{
    namespace
    {
        constexpr double kFloatUnderflowExponent = 104.0;
    }  // namespace

    KernelRowCache::KernelRowCache(const double *points, std::size_t count, int dimension, double gamma,
                                   double megabytes)
      : points_(points), count_(count), dimension_(dimension), gamma_(gamma), rowSlot_(count, -1)
    {
        const double rowBytes = static_cast<double>(std::max<std::size_t>(count, 1)) * sizeof(float);
        const auto budget = static_cast<std::size_t>(std::max(0.0, megabytes) * 1024.0 * 1024.0 / rowBytes);
        maxSlots_ = std::clamp<std::size_t>(budget, 2, std::max<std::size_t>(count, 2));
    }

    const float *KernelRowCache::row(std::size_t s, const std::vector<std::size_t> &active, std::uint64_t generation)
    {
        ++clock_;
        std::int64_t slot = rowSlot_[s];
        if (slot < 0)
        {
            if (slots_.size() < maxSlots_)
            {
                // Slots are allocated as rows arrive (uninitialised: only computed entries are
                // read), so a small problem never pays for the whole budget.
                slots_.push_back(std::unique_ptr<float[]>(new float[count_]));
                slotRow_.push_back(-1);
                lastUse_.push_back(0);
                generation_.push_back(0);
                slot = static_cast<std::int64_t>(slots_.size() - 1);
            }
            else
            {
                // Evicting by a scan is O(slots) <= O(count), no more than computing the row.
                slot = static_cast<std::int64_t>(std::min_element(lastUse_.begin(), lastUse_.end()) -
                                                 lastUse_.begin());
                rowSlot_[static_cast<std::size_t>(slotRow_[slot])] = -1;
            }
            slotRow_[slot] = static_cast<std::int64_t>(s);
            rowSlot_[s] = slot;
            generation_[slot] = generation + 1;  // forces the computation below
        }
        float *out = slots_[static_cast<std::size_t>(slot)].get();
        if (generation_[slot] != generation)
        {
            compute(s, active, out);
            generation_[slot] = generation;
            ++misses_;
        }
        lastUse_[slot] = clock_;
        return out;
    }

    float KernelRowCache::value(std::size_t s, std::size_t t) const
    {
        const double exponent =
            gamma_ * manifold::squaredDistance(points_ + s * dimension_, points_ + t * dimension_, dimension_);
        // exp(-104) < 7.0e-46, under half the smallest float denormal: the float is 0 either way,
        // and with a narrow kernel most pairs are that far apart.
        if (exponent > kFloatUnderflowExponent)
            return 0.0f;
        return static_cast<float>(std::exp(-exponent));
    }

    void KernelRowCache::compute(std::size_t s, const std::vector<std::size_t> &active, float *out) const
    {
        for (const std::size_t t : active)
            out[t] = value(s, t);
    }
}  // namespace ompl_infeas::learning
