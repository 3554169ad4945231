// A hash set (optionally map) of packed 128-bit keys in device memory, filled concurrently by
// kernel threads: open addressing with linear probing from the shared hashEdgeKey, capacity a
// power of two. The set is also the dedupe: the thread whose insert puts a key in is the only
// one told so. No allocation inside a kernel; the host grows a table by rehashing into a
// larger one between launches.
#ifndef OMPL_INFEAS_KERNELS_DEVICE_KEY_TABLE_CUH
#define OMPL_INFEAS_KERNELS_DEVICE_KEY_TABLE_CUH

#include <cstddef>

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
    };
}  // namespace ompl_infeas::cuda::detail

#endif
