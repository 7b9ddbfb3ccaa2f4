#pragma once
// OpenHashTable: the world's one open-addressing hash table (linear probing), for indexes
// that must stay small and fast on million-element meshes: the id and endpoint indexes of
// a mesh graph (slots whose keys live in the graph's dense arrays) and the per-diff sets
// and maps of the validation. The caller hashes (mixHash()) and says what an entry is;
// the table only probes, grows and rehashes, so one tested loop serves every index.
//
// `Traits` describes the entries:
//   static Entry empty();                  the value of a free position
//   static bool isEmpty(const Entry&);
//   static bool isTombstone(const Entry&); a removed entry (false when nothing is erased)
//   static Entry tombstone();              needed only by erase()
//   static constexpr std::size_t kMaxLoadPercent;  live entries + tombstones per capacity
// Lookups take a `match(const Entry&)` predicate; growth takes `hashOf(const Entry&)`,
// which gives back the hash an entry was stored under. Not thread-safe; entry pointers
// are valid until the next insert, reserve or shrink.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace nb::viewer {

// A 64-bit finalizer (splitmix64's): spreads ids and packed pairs over the whole range.
inline std::uint64_t mixHash(std::uint64_t x) {
    x ^= x >> 30;
    x *= 0xBF58476D1CE4E5B9ull;
    x ^= x >> 27;
    x *= 0x94D049BB133111EBull;
    x ^= x >> 31;
    return x;
}

template <class Entry, class Traits>
class OpenHashTable {
public:
    OpenHashTable() = default;
    // Uses `storage`'s memory for the table when it is large enough (a buffer kept
    // between uses, whose pages are mapped already); release() hands it back.
    explicit OpenHashTable(std::vector<Entry>&& storage) : _table(std::move(storage)) {
        _table.clear();
    }
    std::vector<Entry> release() {
        _size = 0;
        _used = 0;
        return std::move(_table);
    }

    // The live entry stored under `hash` for which `match` holds, or nullptr.
    template <class Match>
    const Entry* find(std::uint64_t hash, Match&& match) const {
        if (_table.empty()) {
            return nullptr;
        }
        for (std::size_t i = home(hash);; i = next(i)) {
            const Entry& e = _table[i];
            if (Traits::isEmpty(e)) {
                return nullptr;
            }
            if (!Traits::isTombstone(e) && match(e)) {
                return &e;
            }
        }
    }

    // Stores `entry` under `hash`. Expects no live entry to match it (the caller knows);
    // reuses the first tombstone on the way.
    template <class HashOf>
    void insert(std::uint64_t hash, const Entry& entry, HashOf&& hashOf) {
        growForOneMore(hashOf);
        std::size_t i = home(hash);
        while (!Traits::isEmpty(_table[i]) && !Traits::isTombstone(_table[i])) {
            i = next(i);
        }
        put(i, entry);
    }

    // Stores `entry` under `hash` unless a live entry matches it. Returns whether it did.
    template <class Match, class HashOf>
    bool insertUnique(std::uint64_t hash, const Entry& entry, Match&& match, HashOf&& hashOf) {
        growForOneMore(hashOf);
        std::size_t free = _table.size();  // the first tombstone on the way, if any
        for (std::size_t i = home(hash);; i = next(i)) {
            const Entry& e = _table[i];
            if (Traits::isEmpty(e)) {
                put(free < _table.size() ? free : i, entry);
                return true;
            }
            if (Traits::isTombstone(e)) {
                free = std::min(free, i);
            } else if (match(e)) {
                return false;
            }
        }
    }

    // Removes the live entry stored under `hash` for which `match` holds. Returns whether
    // there was one.
    template <class Match>
    bool erase(std::uint64_t hash, Match&& match) {
        if (_table.empty()) {
            return false;
        }
        for (std::size_t i = home(hash);; i = next(i)) {
            Entry& e = _table[i];
            if (Traits::isEmpty(e)) {
                return false;
            }
            if (!Traits::isTombstone(e) && match(e)) {
                e = Traits::tombstone();
                --_size;
                return true;
            }
        }
    }

    // Grows the table so that `count` entries fit without rehashing. Growth is geometric
    // (at least 2x), so an index filled in many chunks, each reserving for its own
    // additions, rehashes O(log n) times rather than once per chunk.
    template <class HashOf>
    void reserve(std::size_t count, HashOf&& hashOf) {
        if (overLoad(count + 1)) {
            rehash(std::max(count * 100 / Traits::kMaxLoadPercent + 16, 2 * _table.size()), hashOf);
        }
    }

    // Shrinks a table that grew well beyond its entries (after a bulk load).
    template <class HashOf>
    void shrinkToFit(HashOf&& hashOf) {
        const std::size_t exact = _size * 100 / Traits::kMaxLoadPercent + 16;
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
    std::size_t capacity() const { return _table.size(); }
    std::size_t memoryBytes() const { return _table.capacity() * sizeof(Entry); }

private:
    bool overLoad(std::size_t used) const {
        return used * 100 > _table.size() * Traits::kMaxLoadPercent;
    }

    // Past the load limit, grows to twice the live entries' share of it (at 75 %: to
    // twice the live entries), so inserts rehash O(log n) times.
    template <class HashOf>
    void growForOneMore(HashOf& hashOf) {
        if (overLoad(_used + 1)) {
            rehash(std::max<std::size_t>(16, (_size + 1) * 150 / Traits::kMaxLoadPercent), hashOf);
        }
    }

    void put(std::size_t i, const Entry& entry) {
        if (Traits::isEmpty(_table[i])) {
            ++_used;
        }
        _table[i] = entry;
        ++_size;
    }

    // Any capacity works (not only powers of two): the home position is the hash scaled
    // to the table size, so a reserved table is sized to exactly its load's share.
    std::size_t home(std::uint64_t hash) const {
        __extension__ using Wide = unsigned __int128;
        return std::size_t((Wide(hash) * _table.size()) >> 64);
    }
    std::size_t next(std::size_t i) const { return i + 1 == _table.size() ? 0 : i + 1; }

    template <class HashOf>
    void rehash(std::size_t minCapacity, HashOf& hashOf) {
        const std::size_t capacity = std::max<std::size_t>(16, minCapacity);
        if (_used == 0) {
            _table.assign(capacity, Traits::empty());  // in place when the storage suffices
            return;
        }
        std::vector<Entry> old;
        old.swap(_table);
        _table.assign(capacity, Traits::empty());
        _used = 0;
        for (const Entry& e : old) {
            if (Traits::isEmpty(e) || Traits::isTombstone(e)) {
                continue;
            }
            std::size_t i = home(hashOf(e));
            while (!Traits::isEmpty(_table[i])) {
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
