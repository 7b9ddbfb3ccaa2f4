#include "recording_file.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>

#include "nb/recording.h"

namespace nb::detail {
namespace {

constexpr std::string_view kMagic = "NUBUCK-RECORDING 1";
// A record longer than any frame the protocol allows is corruption, not a message.
constexpr std::uint32_t kMaxRecordBytes = 256u << 20;

template <class T>
void putLittle(std::ofstream& out, T value) {
    std::array<char, sizeof(T)> bytes;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
        bytes[i] = char((value >> (8 * i)) & 0xFF);
    }
    out.write(bytes.data(), bytes.size());
}

template <class T>
bool getLittle(std::ifstream& in, T& value) {
    std::array<unsigned char, sizeof(T)> bytes;
    if (!in.read(reinterpret_cast<char*>(bytes.data()), bytes.size())) {
        return false;
    }
    value = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
        value |= T(bytes[i]) << (8 * i);
    }
    return true;
}

Error fileError(const std::string& path, const std::string& what) {
    return Error{ErrorCode::InvalidArgument, path + ": " + what, {}};
}

}  // namespace

Result<std::unique_ptr<RecordingWriter>> RecordingWriter::create(const std::string& path,
                                                                 const std::string& clientName) {
    auto writer = std::unique_ptr<RecordingWriter>(new RecordingWriter());
    writer->_file.open(path, std::ios::binary | std::ios::trunc);
    if (!writer->_file) {
        return fileError(path, std::string("cannot record there: ") + std::strerror(errno));
    }
    std::string name = clientName;
    std::replace(name.begin(), name.end(), '\n', ' ');
    writer->_file << kMagic << '\n' << name << '\n';
    writer->_file.flush();
    writer->_start = std::chrono::steady_clock::now();
    return writer;
}

void RecordingWriter::write(std::string_view body) {
    const auto at = std::chrono::duration_cast<std::chrono::microseconds>(
        std::chrono::steady_clock::now() - _start);
    std::lock_guard lock(_mutex);
    putLittle<std::uint64_t>(_file, std::uint64_t(at.count()));
    putLittle<std::uint32_t>(_file, std::uint32_t(body.size()));
    _file.write(body.data(), std::streamsize(body.size()));
    // Flushed per message: a recording of a client that crashes keeps what it sent.
    _file.flush();
}

Result<RecordingReader> RecordingReader::open(const std::string& path) {
    RecordingReader reader;
    reader._path = path;
    reader._file.open(path, std::ios::binary);
    if (!reader._file) {
        return fileError(path, std::string("cannot open: ") + std::strerror(errno));
    }
    std::string magic;
    if (!std::getline(reader._file, magic) || magic != kMagic) {
        return fileError(path, "not a Nubuck recording (it does not start with \"" +
                                   std::string(kMagic) + "\")");
    }
    if (!std::getline(reader._file, reader._clientName)) {
        return fileError(path, "the recording ends in its header");
    }
    return reader;
}

Result<std::optional<RecordedMessage>> RecordingReader::next() {
    std::uint64_t at = 0;
    if (!getLittle(_file, at)) {
        if (_file.gcount() == 0 && _file.eof()) {
            return std::optional<RecordedMessage>();
        }
        return fileError(_path, "message " + std::to_string(_index + 1) + " is cut off");
    }
    // Times only grow, and stay far below what a clock duration can hold.
    if (at > (std::uint64_t(1) << 53) || std::int64_t(at) < _lastAt) {
        return fileError(_path, "message " + std::to_string(_index + 1) +
                                    " has a time out of order (corrupt file)");
    }
    _lastAt = std::int64_t(at);
    std::uint32_t length = 0;
    if (!getLittle(_file, length) || length > kMaxRecordBytes) {
        return fileError(
            _path, "message " + std::to_string(_index + 1) +
                       (length > kMaxRecordBytes ? " is too long (corrupt file)" : " is cut off"));
    }
    RecordedMessage message{std::chrono::microseconds(std::int64_t(at)), std::string(length, '\0')};
    if (!_file.read(message.body.data(), std::streamsize(length))) {
        return fileError(_path, "message " + std::to_string(_index + 1) + " is cut off");
    }
    ++_index;
    return std::optional<RecordedMessage>(std::move(message));
}

}  // namespace nb::detail

namespace nb {

Result<std::string> tryRecordingClientName(const std::string& path) {
    auto reader = detail::RecordingReader::open(path);
    if (!reader) {
        return reader.error();
    }
    return reader.value().clientName();
}

std::string recordingClientName(const std::string& path) {
    return tryRecordingClientName(path).value();
}

}  // namespace nb
