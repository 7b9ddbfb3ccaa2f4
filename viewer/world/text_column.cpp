#include "viewer/world/text_column.h"

namespace nb::viewer {

std::string_view TextColumn::get(Slot slot) const {
    if (slot >= _refs.size() || _refs[slot].length == 0) {
        return {};
    }
    return std::string_view(_pool).substr(_refs[slot].offset, _refs[slot].length);
}

void TextColumn::set(Slot slot, std::string_view text) {
    if (text.empty() && slot >= _refs.size()) {
        return;
    }
    if (slot >= _refs.size()) {
        _refs.resize(std::size_t(slot) + 1);
    }
    Ref& ref = _refs[slot];
    if (ref.length != 0) {
        _garbage += ref.length;
        --_count;
        ref = Ref{};
    }
    if (!text.empty()) {
        ref.offset = std::uint32_t(_pool.size());
        ref.length = std::uint32_t(text.size());
        _pool.append(text);
        ++_count;
    }
    // Rewritten texts leave garbage behind; compacting when it dominates keeps the
    // pool within twice its live size at amortized constant cost per set().
    if (_garbage > 4096 && _garbage * 2 > _pool.size()) {
        compact();
    }
}

void TextColumn::clearAll() {
    _pool.clear();
    _pool.shrink_to_fit();
    _refs.clear();
    _refs.shrink_to_fit();
    _count = 0;
    _garbage = 0;
}

void TextColumn::compact() {
    std::string pool;
    pool.reserve(_pool.size() - _garbage);
    for (Ref& ref : _refs) {
        if (ref.length == 0) {
            continue;
        }
        const std::uint32_t offset = std::uint32_t(pool.size());
        pool.append(_pool, ref.offset, ref.length);
        ref.offset = offset;
    }
    _pool.swap(pool);
    _garbage = 0;
}

}  // namespace nb::viewer
