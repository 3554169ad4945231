// A hash set (optionally map) of packed 128-bit keys in device memory, filled concurrently by
// kernel threads: open addressing with linear probing from the shared hashEdgeKey, capacity a
// power of two. The set is also the dedupe: the thread whose insert puts a key in is the only
// one told so. No allocation inside a kernel; the host grows a table by rehashing into a
// larger one between launches.
#ifndef OMPL_INFEAS_KERNELS_DEVICE_KEY_TABLE_CUH
#define OMPL_INFEAS_KERNELS_DEVICE_KEY_TABLE_CUH

#include <cstddef>
#include <stdexcept>
#include <utility>

#include "cuda_check.h"
#include "device_buffer.h"
#include "ompl_infeas/coxeter/edge_key.h"

namespace ompl_infeas::cuda::detail
{
    /// Slot states. A key takes 128 bits, more than one atomic compare-and-swap covers, so a
    /// thread claims the slot's state first, writes the key, then publishes it.
    constexpr unsigned kSlotEmpty = 0, kSlotWriting = 1, kSlotFull = 2;
    constexpr unsigned long long kNoSlot = ~0ULL;

    struct KeyTableView
    {
        coxeter::EdgeKey *keys;
        unsigned *state;
        unsigned long long capacity;  // a power of two
    };

    /// Inserts \e key; returns its slot (kNoSlot when the table is full) and sets \e inserted
    /// when this call put it in.
    __device__ inline unsigned long long tableInsert(const KeyTableView &t, const coxeter::EdgeKey &key,
                                                     bool &inserted)
    {
        inserted = false;
        const unsigned long long mask = t.capacity - 1;
        unsigned long long slot = coxeter::hashEdgeKey(key) & mask;
        for (unsigned long long probe = 0; probe < t.capacity; ++probe, slot = (slot + 1) & mask)
        {
            unsigned s = atomicCAS(&t.state[slot], kSlotEmpty, kSlotWriting);
            if (s == kSlotEmpty)
            {
                t.keys[slot] = key;
                __threadfence();  // the key is visible before the state says so
                atomicExch(&t.state[slot], kSlotFull);
                inserted = true;
                return slot;
            }
            while (s != kSlotFull)  // another thread is writing this slot's key
                s = atomicAdd(&t.state[slot], 0u);
            __threadfence();
            const coxeter::EdgeKey there{__ldcg(&t.keys[slot].hi), __ldcg(&t.keys[slot].lo)};
            if (there == key)
                return slot;
        }
        return kNoSlot;
    }

    /// The slot of \e key, or kNoSlot; only after the launches that insert have finished.
    __device__ inline unsigned long long tableFind(const KeyTableView &t, const coxeter::EdgeKey &key)
    {
        const unsigned long long mask = t.capacity - 1;
        unsigned long long slot = coxeter::hashEdgeKey(key) & mask;
        for (unsigned long long probe = 0; probe < t.capacity; ++probe, slot = (slot + 1) & mask)
        {
            if (t.state[slot] == kSlotEmpty)
                return kNoSlot;
            if (t.keys[slot] == key)
                return slot;
        }
        return kNoSlot;
    }

    /// The host side of one table: its buffers, and a value per slot when it is a map.
    template <class Value>
    struct KeyTableStorage
    {
        DeviceBuffer<coxeter::EdgeKey> keys;
        DeviceBuffer<unsigned> state;
        DeviceBuffer<Value> values;  // empty for a set
        unsigned long long capacity{0};
        unsigned long long size{0};

        KeyTableView view() const
        {
            return {keys.data(), state.data(), capacity};
        }
        static std::size_t bytesPerSlot(bool withValues)
        {
            return sizeof(coxeter::EdgeKey) + sizeof(unsigned) + (withValues ? sizeof(Value) : 0);
        }
        std::size_t bytes() const
        {
            return static_cast<std::size_t>(capacity) * bytesPerSlot(values.size() > 0);
        }
    };

    /// An empty table of \e slots slots (a power of two), with a value per slot when asked.
    template <class Value>
    void makeTable(KeyTableStorage<Value> &table, unsigned long long slots, bool withValues)
    {
        table.keys = DeviceBuffer<coxeter::EdgeKey>(slots);
        table.state = DeviceBuffer<unsigned>(slots);
        table.values = withValues ? DeviceBuffer<Value>(slots) : DeviceBuffer<Value>();
        OMPL_INFEAS_CUDA_CHECK(cudaMemset(table.state.data(), 0, slots * sizeof(unsigned)));
        table.capacity = slots;
        table.size = 0;
    }

    namespace
    {
        // Every full slot of \e from into \e to (and its value, for a map); sets *full when
        // \e to has no room (its sizing makes that a bug).
        template <class Value>
        __global__ void rehashKernel(KeyTableView from, const Value *fromValues, KeyTableView to, Value *toValues,
                                     int *full)
        {
            const unsigned long long i = static_cast<unsigned long long>(blockIdx.x) * blockDim.x + threadIdx.x;
            if (i >= from.capacity || from.state[i] != kSlotFull)
                return;
            bool inserted = false;
            const unsigned long long slot = tableInsert(to, from.keys[i], inserted);
            if (slot == kNoSlot)
                atomicOr(full, 1);
            else if (toValues != nullptr)
                toValues[slot] = fromValues[i];
        }
    }  // namespace

    /// The number of slots, \e atLeast doubled as often as needed (a power of two when it is),
    /// at which a table holds \e keys keys at most half full: linear probing stays short, and no
    /// insert of those keys can fail.
    inline unsigned long long slotsFor(std::size_t keys, unsigned long long atLeast)
    {
        unsigned long long slots = atLeast;
        while (2 * static_cast<unsigned long long>(keys) > slots)
            slots *= 2;
        return slots;
    }

    /// The slots at which \e table holds \e adding more keys at most half full (its own
    /// capacity when it already does).
    template <class Value>
    unsigned long long slotsForRoom(const KeyTableStorage<Value> &table, std::size_t adding)
    {
        return slotsFor(table.size + adding, table.capacity);
    }

    /// Rehashes \e table into \e slots slots on the device. \e flag: one device int for the
    /// kernel's report. Throws std::logic_error if the new table overflowed (it cannot).
    template <class Value>
    void growTable(KeyTableStorage<Value> &table, unsigned long long slots, int *flag)
    {
        const bool withValues = table.values.size() > 0;
        KeyTableStorage<Value> grown;
        makeTable(grown, slots, withValues);
        OMPL_INFEAS_CUDA_CHECK(cudaMemset(flag, 0, sizeof(int)));
        constexpr int block = 128;
        const auto grid = static_cast<unsigned>((table.capacity + block - 1) / block);
        rehashKernel<Value><<<grid, block>>>(table.view(), withValues ? table.values.data() : nullptr, grown.view(),
                                             withValues ? grown.values.data() : nullptr, flag);
        OMPL_INFEAS_CUDA_CHECK_LAUNCH("rehashKernel");
        int full = 0;
        OMPL_INFEAS_CUDA_CHECK(cudaMemcpy(&full, flag, sizeof(full), cudaMemcpyDeviceToHost));
        if (full != 0)
            throw std::logic_error("device key table: a rehash ran out of slots");
        grown.size = table.size;
        table = std::move(grown);
    }
}  // namespace ompl_infeas::cuda::detail

#endif
