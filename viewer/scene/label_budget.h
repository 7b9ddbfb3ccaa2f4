#pragma once

#include <cstddef>

namespace nb::viewer::scene {

/// The bytes of label images a render scene may hold, shared by the text entities and
/// the labels of vertices, edges and faces: a client could otherwise ask for a megabyte
/// of texture per 100-byte text. A label that does not fit is not drawn.
struct LabelBudget {
    std::size_t used = 0;
    std::size_t limit = 0;

    bool take(std::size_t bytes) {
        if (bytes > limit - used) {
            return false;
        }
        used += bytes;
        return true;
    }
    void give(std::size_t bytes) { used -= bytes; }
};

}  // namespace nb::viewer::scene
