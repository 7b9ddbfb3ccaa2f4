#pragma once
// An open-addressing hash table that stores slot numbers with 32 bits of their key's hash;
// the keys live in the caller's dense arrays (an id array, an endpoint array) and are
// compared through a callback. That makes an index cost about 11 bytes per element
// instead of the 40+ of a node-based map, which matters for million-element meshes, and
// the stored hash bits spare almost every probe the random access into the key arrays.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "viewer/world/world_types.h"

namespace nb::viewer {

inline std::uint64_t mixHash(std::uint64_t x) {
    x ^= x >> 30;
    x *= 0xBF58476D1CE4E5B9ull;
    x ^= x >> 27;
    x *= 0x94D049BB133111EBull;
    x ^= x >> 31;
    return x;
}

class SlotHashTable {
public:
    // Expects `matches(slot)` to say whether `slot` holds the key hashed to `hash`.
    template <class Matches>
    Slot find(std::uint64_t hash, Matches&& matches) const {
        if (_table.empty()) {
            return kNoSlot;
        }
        const std::uint32_t tag = tagOf(hash);
        for (std::size_t i = home(hash);; i = next(i)) {
            const Entry& e = _table[i];
            if (e.slot == kEmpty) {
                return kNoSlot;
            }
            if (e.tag == tag && e.slot != kTombstone && matches(e.slot)) {
                return e.slot;
            }
        }
    }

    // Inserts `slot` (whose key hashes to `hash`); `hashOf(slot)` rehashes stored slots
    // when the table grows. Expects the key not to be present.
    template <class HashOf>
    void insert(std::uint64_t hash, Slot slot, HashOf&& hashOf) {
        if ((_used + 1) * 4 > _table.size() * 3) {
            rehash(std::max<std::size_t>(16, (_size + 1) * 2), hashOf);
        }
        std::size_t i = home(hash);
        while (_table[i].slot != kEmpty && _table[i].slot != kTombstone) {
            i = next(i);
        }
        if (_table[i].slot == kEmpty) {
            ++_used;
        }
        _table[i] = Entry{slot, tagOf(hash)};
        ++_size;
    }

    // Removes the entry of `slot` (whose key hashes to `hash`). Returns whether found.
    bool erase(std::uint64_t hash, Slot slot) {
        if (_table.empty()) {
            return false;
        }
        for (std::size_t i = home(hash);; i = next(i)) {
            const Slot s = _table[i].slot;
            if (s == kEmpty) {
                return false;
            }
            if (s == slot) {
                _table[i].slot = kTombstone;
                --_size;
                return true;
            }
        }
    }

    // Grows the table so that `count` entries fit without rehashing. Growth is
    // geometric (at least 2x), so a graph that arrives in many chunks, each reserving
    // for its own additions, rehashes O(log n) times rather than once per chunk.
    template <class HashOf>
    void reserve(std::size_t count, HashOf&& hashOf) {
        if ((count + 1) * 4 > _table.size() * 3) {
            rehash(std::max(count * 4 / 3 + 16, 2 * _table.size()), hashOf);
        }
    }

    // Shrinks a table that grew well beyond its entries (after a bulk load).
    template <class HashOf>
    void shrinkToFit(HashOf&& hashOf) {
        const std::size_t exact = _size * 4 / 3 + 16;
        if (_table.size() > exact + exact / 8) {
            rehash(exact, hashOf);
            _table.shrink_to_fit();
        }
    }

    void clear() {
        _table.clear();
        _table.shrink_to_fit();
        _size = 0;
        _used = 0;
    }

    std::size_t size() const { return _size; }
    std::size_t memoryBytes() const { return _table.capacity() * sizeof(Entry); }

private:
    static constexpr Slot kEmpty = 0xFFFFFFFFu;
    static constexpr Slot kTombstone = 0xFFFFFFFEu;

    struct Entry {
        Slot slot = kEmpty;
        std::uint32_t tag = 0;  // the low half of the key's hash (home() uses the high bits)
    };
    static std::uint32_t tagOf(std::uint64_t hash) { return std::uint32_t(hash); }

    // Any capacity works (not only powers of two): the home position is the hash scaled
    // to the table size, so a reserved table is sized to exactly 4/3 of its entries.
    std::size_t home(std::uint64_t hash) const {
        __extension__ using Wide = unsigned __int128;
        return std::size_t((Wide(hash) * _table.size()) >> 64);
    }
    std::size_t next(std::size_t i) const { return i + 1 == _table.size() ? 0 : i + 1; }

    template <class HashOf>
    void rehash(std::size_t minCapacity, HashOf&& hashOf) {
        const std::size_t capacity = std::max<std::size_t>(16, minCapacity);
        std::vector<Entry> old;
        old.swap(_table);
        _table.assign(capacity, Entry{});
        _used = 0;
        for (const Entry& e : old) {
            if (e.slot == kEmpty || e.slot == kTombstone) {
                continue;
            }
            std::size_t i = home(hashOf(e.slot));
            while (_table[i].slot != kEmpty) {
                i = next(i);
            }
            _table[i] = e;
            ++_used;
        }
    }

    std::vector<Entry> _table;
    std::size_t _size = 0;  // live entries
    std::size_t _used = 0;  // live entries + tombstones
};

}  // namespace nb::viewer
