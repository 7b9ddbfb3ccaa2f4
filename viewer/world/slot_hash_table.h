#pragma once
// SlotHashTable: an index of slot numbers stored with 32 bits of their key's hash; the
// keys live in the caller's dense arrays (an id array, an endpoint array) and are
// compared through a callback. That makes an index cost about 11 bytes per element
// instead of the 40+ of a node-based map, which matters for million-element meshes, and
// the stored hash bits spare almost every probe the random access into the key arrays.
// The probing is OpenHashTable's.

#include <cstddef>
#include <cstdint>

#include "viewer/world/open_hash_table.h"
#include "viewer/world/world_types.h"

namespace nb::viewer {

class SlotHashTable {
public:
    // Expects `matches(slot)` to say whether `slot` holds the key hashed to `hash`.
    template <class Matches>
    Slot find(std::uint64_t hash, Matches&& matches) const {
        const std::uint32_t tag = tagOf(hash);
        const Entry* e = _table.find(
            hash, [&](const Entry& entry) { return entry.tag == tag && matches(entry.slot); });
        return e ? e->slot : kNoSlot;
    }

    // Inserts `slot` (whose key hashes to `hash`); `hashOf(slot)` rehashes stored slots
    // when the table grows. Expects the key not to be present.
    template <class HashOf>
    void insert(std::uint64_t hash, Slot slot, HashOf&& hashOf) {
        _table.insert(hash, Entry{slot, tagOf(hash)}, entryHash(hashOf));
    }

    // Removes the entry of `slot` (whose key hashes to `hash`). Returns whether found.
    bool erase(std::uint64_t hash, Slot slot) {
        return _table.erase(hash, [slot](const Entry& e) { return e.slot == slot; });
    }

    // Grows the table so that `count` entries fit without rehashing (geometrically, see
    // OpenHashTable::reserve()).
    template <class HashOf>
    void reserve(std::size_t count, HashOf&& hashOf) {
        _table.reserve(count, entryHash(hashOf));
    }

    // Shrinks a table that grew well beyond its entries (after a bulk load).
    template <class HashOf>
    void shrinkToFit(HashOf&& hashOf) {
        _table.shrinkToFit(entryHash(hashOf));
    }

    void clear() { _table.clear(); }
    std::size_t size() const { return _table.size(); }
    std::size_t memoryBytes() const { return _table.memoryBytes(); }

private:
    struct Entry {
        Slot slot;
        std::uint32_t tag;  // the low half of the key's hash (the home uses the high bits)
    };
    struct Traits {
        static constexpr std::size_t kMaxLoadPercent = 75;
        static constexpr Slot kEmpty = 0xFFFFFFFFu;
        static constexpr Slot kTombstone = 0xFFFFFFFEu;
        static Entry empty() { return {kEmpty, 0}; }
        static Entry tombstone() { return {kTombstone, 0}; }
        static bool isEmpty(const Entry& e) { return e.slot == kEmpty; }
        static bool isTombstone(const Entry& e) { return e.slot == kTombstone; }
    };
    static std::uint32_t tagOf(std::uint64_t hash) { return std::uint32_t(hash); }
    template <class HashOf>
    static auto entryHash(HashOf& hashOf) {
        return [&hashOf](const Entry& e) { return hashOf(e.slot); };
    }

    OpenHashTable<Entry, Traits> _table;
};

}  // namespace nb::viewer
