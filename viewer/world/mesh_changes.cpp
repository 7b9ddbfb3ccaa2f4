#include "viewer/world/mesh_changes.h"

#include <algorithm>

namespace nb::viewer {

void ChangeJournal::record(std::uint64_t revision, Target target, std::uint32_t begin,
                           std::uint32_t end, std::uint8_t bits) {
    if (revision <= _fullRevision) {
        return;  // already covered by a full change
    }
    // Consecutive slots of one change (a block of new vertices, a run of moves) extend an
    // entry instead of adding one, so a million added vertices are one entry. Looking back
    // a few entries of the same revision catches interleaved targets (faces adding edges
    // and triangles alternately).
    const std::size_t lookBack = std::min<std::size_t>(_entries.size(), 4);
    for (std::size_t k = 1; k <= lookBack; ++k) {
        Entry& e = _entries[_entries.size() - k];
        if (e.revision != revision) {
            break;
        }
        if (e.target == target && e.bits == bits && begin <= e.end && end >= e.begin) {
            e.begin = std::min(e.begin, begin);
            e.end = std::max(e.end, end);
            return;
        }
    }
    if (_entries.size() >= kMaxEntries) {
        recordFull(revision);
        return;
    }
    _entries.push_back(Entry{revision, begin, end, target, bits});
}

void ChangeJournal::recordFull(std::uint64_t revision) {
    _entries.clear();
    _entries.shrink_to_fit();
    _fullRevision = revision;
    _topologyRevision = revision;
}

void ChangeJournal::collect(std::uint64_t since, MeshChanges& out) const {
    out.full = since < _fullRevision;
    out.topology = out.full || since < _topologyRevision;
    out.vertices.clear();
    out.edges.clear();
    out.triangles.clear();
    out.vertexBits = out.edgeBits = out.triangleBits = 0;
    if (out.full) {
        out.vertexBits = out.edgeBits = out.triangleBits = 0xFF;
        return;
    }
    // Entries are in revision order: find the first one after `since`.
    auto first = std::upper_bound(_entries.begin(), _entries.end(), since,
                                  [](std::uint64_t r, const Entry& e) { return r < e.revision; });
    for (auto it = first; it != _entries.end(); ++it) {
        const SlotRange range{it->begin, it->end};
        switch (it->target) {
            case Target::Vertex:
                out.vertices.push_back(range);
                out.vertexBits |= it->bits;
                break;
            case Target::Edge:
                out.edges.push_back(range);
                out.edgeBits |= it->bits;
                break;
            case Target::Triangle:
                out.triangles.push_back(range);
                out.triangleBits |= it->bits;
                break;
        }
    }
    auto coalesce = [](std::vector<SlotRange>& ranges) {
        std::sort(ranges.begin(), ranges.end(),
                  [](const SlotRange& a, const SlotRange& b) { return a.begin < b.begin; });
        std::size_t n = 0;
        for (const SlotRange& r : ranges) {
            if (n > 0 && r.begin <= ranges[n - 1].end) {
                ranges[n - 1].end = std::max(ranges[n - 1].end, r.end);
            } else {
                ranges[n++] = r;
            }
        }
        ranges.resize(n);
    };
    coalesce(out.vertices);
    coalesce(out.edges);
    coalesce(out.triangles);
}

}  // namespace nb::viewer
