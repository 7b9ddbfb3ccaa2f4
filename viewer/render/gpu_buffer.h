#pragma once

#include "viewer/render/gl_name.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace nb::viewer::render {

/// A GL buffer object with a logical size and a queue of pending byte writes.
///
/// Writes are recorded without a GL context and applied by flush() when one is current:
/// each queued range becomes one glBufferSubData of exactly those bytes, so changing one
/// vertex of a million uploads 12 bytes. There is no CPU mirror of the whole buffer — the
/// queued bytes are freed once uploaded — which keeps a big mesh's memory on the GPU side
/// (on llvmpipe, the GPU side is process memory too). Growing keeps the old contents by a
/// GPU-side copy; the GL name then changes and generation() counts up, so users rebind.
class GpuBuffer {
public:
    GpuBuffer() = default;
    ~GpuBuffer() = default;  // GL names are released explicitly (see releaseGl)
    GpuBuffer(const GpuBuffer&) = delete;
    GpuBuffer& operator=(const GpuBuffer&) = delete;

    /// Sets the logical size; bytes below the old size stay, new bytes are undefined until
    /// written.
    void resize(std::size_t bytes);

    /// Queues a write of `data` at `offset`. Expects offset + data.size() <= size().
    void write(std::size_t offset, std::span<const std::byte> data);

    std::size_t size() const { return _size; }
    std::size_t capacity() const { return _capacity; }
    /// Whether flush() has GL work to do (writes, growth, or freeing an emptied buffer).
    bool hasPendingWrites() const {
        return !_pending.empty() || _size > _capacity || (_size == 0 && _id != 0);
    }

    /// Makes the GL buffer match: allocates or grows it, then uploads the queued ranges.
    /// Expects a current GL context (the same one every time).
    void flush();

    /// Copies the bytes at `offset` as the queued writes leave them into `out`; false unless
    /// queued writes cover every byte (bytes already flushed are not kept on the CPU).
    /// Before the first flush this is the whole content, which lets a test read what a mesh
    /// holds without a GL context.
    bool readQueued(std::size_t offset, std::span<std::byte> out) const;

    /// The GL name (0 before the first flush). Changes when the buffer grows.
    GlName id() const { return _id; }
    std::uint64_t generation() const { return _generation; }

    /// Bytes sent from the CPU to GL so far (glBufferData + glBufferSubData payloads).
    std::uint64_t uploadedBytes() const { return _uploadedBytes; }
    /// Number of glBufferSubData calls so far.
    std::uint64_t subDataCalls() const { return _subDataCalls; }

    /// Hands the GL name to the caller for deletion (with a context current) and forgets
    /// it with all queued data; the buffer is then empty.
    GlName takeGlName();

private:
    struct PendingWrite {
        std::size_t offset;
        std::vector<std::byte> bytes;
    };

    GlName _id = 0;
    std::size_t _size = 0;
    std::size_t _capacity = 0;
    std::size_t _gpuValidBytes = 0;  // prefix of the GL buffer that holds real data
    std::vector<PendingWrite> _pending;
    std::uint64_t _generation = 0;
    std::uint64_t _uploadedBytes = 0;
    std::uint64_t _subDataCalls = 0;
};

}  // namespace nb::viewer::render
