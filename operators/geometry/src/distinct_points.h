#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "nb/ops/poly_mesh.h"

namespace nb::ops {

// The distinct points of a list of doubles, found by hashing in one pass (no sort): for
// point sets without exact text, where equal doubles are equal points. `order()` holds the
// first index of each group of equal points, ascending; `find()` maps a point back to it.
class DistinctPoints {
public:
    explicit DistinctPoints(const std::vector<Vec3>& points) : _points(points) {
        std::size_t capacity = 16;
        while (capacity < 2 * points.size()) {
            capacity <<= 1;
        }
        _mask = capacity - 1;
        _table.assign(capacity, kEmpty);
        for (std::uint32_t i = 0; i < points.size(); ++i) {
            std::size_t slot = hash(points[i]) & _mask;
            while (_table[slot] != kEmpty && !(_points[_table[slot]] == points[i])) {
                slot = (slot + 1) & _mask;
            }
            if (_table[slot] == kEmpty) {
                _table[slot] = i;
                _order.push_back(i);
            }
        }
    }

    const std::vector<std::uint32_t>& order() const { return _order; }

    // The first index of the points equal to `p`; throws when there is none.
    std::uint32_t find(const Vec3& p) const {
        for (std::size_t slot = hash(p) & _mask; _table[slot] != kEmpty;
             slot = (slot + 1) & _mask) {
            if (_points[_table[slot]] == p) {
                return _table[slot];
            }
        }
        throw std::logic_error("hull vertex is not an input point");
    }

private:
    static constexpr std::uint32_t kEmpty = 0xffffffffu;

    static std::uint64_t bits(double d) {
        d += 0.0;  // -0.0 and 0.0 are the same coordinate
        std::uint64_t b;
        std::memcpy(&b, &d, sizeof b);
        return b;
    }

    static std::size_t hash(const Vec3& p) {
        std::uint64_t h = bits(p.x) * 0x9e3779b97f4a7c15ull;
        h = (h ^ (h >> 31) ^ bits(p.y)) * 0xbf58476d1ce4e5b9ull;
        h = (h ^ (h >> 29) ^ bits(p.z)) * 0x94d049bb133111ebull;
        return static_cast<std::size_t>(h ^ (h >> 32));
    }

    const std::vector<Vec3>& _points;
    std::vector<std::uint32_t> _table;
    std::vector<std::uint32_t> _order;
    std::size_t _mask = 0;
};

}  // namespace nb::ops
