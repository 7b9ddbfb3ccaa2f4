#pragma once
// Optional text per element slot (exact coordinates, labels), stored in one pool string
// with an (offset, length) pair per slot. Nothing is allocated until the first text is
// set, so meshes without exact coordinates or labels pay nothing.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "viewer/world/world_types.h"

namespace nb::viewer {

class TextColumn {
public:
    bool empty() const { return _count == 0; }
    std::size_t count() const { return _count; }  // slots with text

    // The text of `slot`, or an empty view when it has none.
    std::string_view get(Slot slot) const;
    bool has(Slot slot) const { return slot < _refs.size() && _refs[slot].length != 0; }

    // Sets (non-empty) or removes (empty `text`) the text of `slot`.
    void set(Slot slot, std::string_view text);
    void clear(Slot slot) { set(slot, {}); }
    void clearAll();

    std::size_t memoryBytes() const { return _pool.capacity() + _refs.capacity() * sizeof(Ref); }

private:
    struct Ref {
        std::uint32_t offset = 0;
        std::uint32_t length = 0;
    };
    void compact();

    std::string _pool;
    std::vector<Ref> _refs;
    std::size_t _count = 0;
    std::size_t _garbage = 0;  // pool bytes no slot refers to any more
};

}  // namespace nb::viewer
