#ifndef OMPL_INFEAS_TRACING_KEY_TABLE_H
#define OMPL_INFEAS_TRACING_KEY_TABLE_H

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ompl_infeas/coxeter/edge_key.h"

namespace ompl_infeas::tracing
{
    /// \brief Hash of packed edge or vertex keys.
    struct EdgeKeyHash
    {
        std::uint64_t operator()(const coxeter::EdgeKey &k) const
        {
            return coxeter::hashEdgeKey(k);
        }
    };

    /// \brief Open-addressing hash map from plain keys (compared with ==, hashed by Hash) to
    /// small values (linear probing, power-of-two capacity, at most half full). The CPU
    /// counterpart of the device hash set: one flat allocation, no per-entry nodes. find() is safe
    /// from several threads while no thread inserts.
    template <class Value, class Key = coxeter::EdgeKey, class Hash = EdgeKeyHash>
    class KeyTable
    {
    public:
        explicit KeyTable(std::size_t expected = 1024)
        {
            rehash(capacityFor(expected));
        }

        std::size_t size() const
        {
            return size_;
        }

        const Value *find(const Key &key) const
        {
            for (std::size_t i = slot(key);; i = (i + 1) & mask_)
            {
                if (used_[i] == 0)
                    return nullptr;
                if (keys_[i] == key)
                    return &values_[i];
            }
        }

        /// \brief Inserts key -> value unless the key is present; returns true if inserted.
        bool insert(const Key &key, const Value &value)
        {
            if (2 * (size_ + 1) > keys_.size())
                rehash(keys_.size() * 2);
            for (std::size_t i = slot(key);; i = (i + 1) & mask_)
            {
                if (used_[i] == 0)
                {
                    used_[i] = 1;
                    keys_[i] = key;
                    values_[i] = value;
                    ++size_;
                    return true;
                }
                if (keys_[i] == key)
                    return false;
            }
        }

        /// \brief Makes room for \e count entries in all without rehashing.
        void reserve(std::size_t count)
        {
            const std::size_t wanted = capacityFor(count);
            if (wanted > keys_.size())
                rehash(wanted);
        }

    private:
        static std::size_t capacityFor(std::size_t count)
        {
            std::size_t c = 16;
            while (c < 2 * count)
                c *= 2;
            return c;
        }

        std::size_t slot(const Key &key) const
        {
            return static_cast<std::size_t>(Hash{}(key)) & mask_;
        }

        void rehash(std::size_t capacity)
        {
            std::vector<Key> keys(capacity);
            std::vector<Value> values(capacity);
            std::vector<std::uint8_t> used(capacity, 0);
            keys.swap(keys_);
            values.swap(values_);
            used.swap(used_);
            mask_ = capacity - 1;
            size_ = 0;
            for (std::size_t i = 0; i < used.size(); ++i)
                if (used[i] != 0)
                    insert(keys[i], values[i]);
        }

        std::vector<Key> keys_;
        std::vector<Value> values_;
        std::vector<std::uint8_t> used_;
        std::size_t mask_{0};
        std::size_t size_{0};
    };
}  // namespace ompl_infeas::tracing

#endif
