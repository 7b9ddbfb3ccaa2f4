#include "viewer/render/gpu_buffer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cassert>
#include <utility>

namespace nb::viewer::render {

void GpuBuffer::resize(std::size_t bytes) {
    _size = bytes;
    _gpuValidBytes = std::min(_gpuValidBytes, bytes);
    // Writes beyond the new end can never be read; drop or trim them.
    std::erase_if(_pending, [&](const PendingWrite& w) { return w.offset >= bytes; });
    for (PendingWrite& w : _pending) {
        if (w.offset + w.bytes.size() > bytes) {
            w.bytes.resize(bytes - w.offset);
        }
    }
}

void GpuBuffer::write(std::size_t offset, std::span<const std::byte> data) {
    assert(offset + data.size() <= _size);
    if (data.empty()) {
        return;
    }
    // A write that continues the previous one (a run of consecutive elements) extends it,
    // so a loop of single-element writes still becomes one glBufferSubData.
    if (!_pending.empty()) {
        PendingWrite& last = _pending.back();
        if (last.offset + last.bytes.size() == offset) {
            last.bytes.insert(last.bytes.end(), data.begin(), data.end());
            return;
        }
        if (last.offset == offset && last.bytes.size() == data.size()) {
            std::copy(data.begin(), data.end(), last.bytes.begin());
            return;
        }
    }
    _pending.push_back({offset, std::vector<std::byte>(data.begin(), data.end())});
}

bool GpuBuffer::readQueued(std::size_t offset, std::span<std::byte> out) const {
    if (offset + out.size() > _size) {
        return false;
    }
    // Later writes win; a byte is known once some write covered it.
    std::vector<bool> covered(out.size(), false);
    for (const PendingWrite& w : _pending) {
        const std::size_t begin = std::max(offset, w.offset);
        const std::size_t end = std::min(offset + out.size(), w.offset + w.bytes.size());
        for (std::size_t at = begin; at < end; ++at) {
            out[at - offset] = w.bytes[at - w.offset];
            covered[at - offset] = true;
        }
    }
    return std::find(covered.begin(), covered.end(), false) == covered.end();
}

void GpuBuffer::flush() {
    if (_size == 0) {
        // An emptied array gives its GPU memory back.
        _pending.clear();
        if (_id != 0) {
            glDeleteBuffers(1, &_id);
            _id = 0;
            _capacity = 0;
            _gpuValidBytes = 0;
            ++_generation;
        }
        return;
    }
    const bool fullFirstWrite =
        !_pending.empty() && _pending.front().offset == 0 && _pending.front().bytes.size() == _size;
    // A full rewrite into a buffer far too big reallocates, so memory follows the mesh down.
    if (_id == 0 || _size > _capacity || (fullFirstWrite && _size < _capacity / 2)) {
        GLuint fresh = 0;
        glGenBuffers(1, &fresh);
        glBindBuffer(GL_COPY_WRITE_BUFFER, fresh);
        std::size_t capacity = _size;
        if (fullFirstWrite) {
            // A full rewrite: allocate exactly and upload in the same call.
            glBufferData(GL_COPY_WRITE_BUFFER, static_cast<GLsizeiptr>(_size),
                         _pending.front().bytes.data(), GL_DYNAMIC_DRAW);
            _uploadedBytes += _size;
            _pending.erase(_pending.begin());
            _gpuValidBytes = _size;
        } else {
            // Growth by single elements would reallocate every time; leave some room.
            if (_capacity > 0) {
                capacity = std::max(_size, _capacity + _capacity / 4);
            }
            glBufferData(GL_COPY_WRITE_BUFFER, static_cast<GLsizeiptr>(capacity), nullptr,
                         GL_DYNAMIC_DRAW);
            if (_id != 0 && _gpuValidBytes > 0) {
                glBindBuffer(GL_COPY_READ_BUFFER, _id);
                glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, 0,
                                    static_cast<GLsizeiptr>(_gpuValidBytes));
                glBindBuffer(GL_COPY_READ_BUFFER, 0);
            }
        }
        if (_id != 0) {
            glDeleteBuffers(1, &_id);
        }
        _id = fresh;
        _capacity = capacity;
        ++_generation;
    } else {
        glBindBuffer(GL_COPY_WRITE_BUFFER, _id);
    }
    for (const PendingWrite& w : _pending) {
        glBufferSubData(GL_COPY_WRITE_BUFFER, static_cast<GLintptr>(w.offset),
                        static_cast<GLsizeiptr>(w.bytes.size()), w.bytes.data());
        _uploadedBytes += w.bytes.size();
        ++_subDataCalls;
    }
    _pending.clear();
    _gpuValidBytes = _size;
    glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
}

GLuint GpuBuffer::takeGlName() {
    _pending.clear();
    _size = 0;
    _capacity = 0;
    _gpuValidBytes = 0;
    ++_generation;
    return std::exchange(_id, 0);
}

}  // namespace nb::viewer::render
