#include "viewer/net/recording_reader.h"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/wire_format_lite.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <string_view>

namespace nb::viewer::net {

namespace {

constexpr std::string_view kMagic = "NUBUCK-RECORDING 1";
// A record longer than any frame the protocol allows is corruption, not a message.
constexpr std::uint32_t kMaxRecordBytes = 256u << 20;
// Envelope.query (proto/nubuck/v1/envelope.proto).
constexpr std::uint32_t kQueryField = 70;

template <class T>
bool readLittleEndian(std::ifstream& in, T& value) {
    std::array<unsigned char, sizeof(T)> bytes{};
    if (!in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size())))
        return false;
    value = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i)
        value |= T(bytes[i]) << (8 * i);
    return true;
}

// Whether the envelope's body is a query, from its field tags alone (no parse of a large
// graph diff just to learn that it is none).
bool isQuery(const std::string& envelope) {
    namespace pb = google::protobuf;
    pb::io::CodedInputStream input(reinterpret_cast<const std::uint8_t*>(envelope.data()),
                                   int(envelope.size()));
    while (const std::uint32_t tag = input.ReadTag()) {
        if (pb::internal::WireFormatLite::GetTagFieldNumber(tag) == int(kQueryField))
            return true;
        if (!pb::internal::WireFormatLite::SkipField(&input, tag))
            return false;
    }
    return false;
}

}  // namespace

std::unique_ptr<RecordingReader> RecordingReader::open(const std::string& path,
                                                       std::string& error) {
    std::unique_ptr<RecordingReader> reader(new RecordingReader());
    reader->_path = path;
    reader->_file.open(path, std::ios::binary);
    if (!reader->_file) {
        error = path + ": cannot open: " + std::strerror(errno);
        return nullptr;
    }
    std::string magic;
    if (!std::getline(reader->_file, magic) || magic != kMagic) {
        error = path + ": not a Nubuck recording (it does not start with \"" + std::string(kMagic) +
                "\")";
        return nullptr;
    }
    if (!std::getline(reader->_file, reader->_clientName)) {
        error = path + ": the recording ends in its header";
        return nullptr;
    }
    return reader;
}

bool RecordingReader::fail(const std::string& what, std::string& error) const {
    error = _path + ": message " + std::to_string(_index + 1) + " " + what;
    return false;
}

RecordingReader::Next RecordingReader::next(RecordedFrame& frame, bool withBody,
                                            std::string& error) {
    std::uint64_t at = 0;
    if (!readLittleEndian(_file, at)) {
        if (_file.gcount() == 0 && _file.eof())
            return Next::End;
        fail("is cut off", error);
        return Next::Error;
    }
    // Times only grow, and stay far below what a clock duration can hold.
    if (at > (std::uint64_t(1) << 53) || std::int64_t(at) < _lastAtMicros) {
        fail("has a time out of order (corrupt file)", error);
        return Next::Error;
    }
    std::uint32_t length = 0;
    if (!readLittleEndian(_file, length)) {
        fail("is cut off", error);
        return Next::Error;
    }
    if (length > kMaxRecordBytes) {
        fail("is too long (corrupt file)", error);
        return Next::Error;
    }
    frame.atMicros = std::int64_t(at);
    frame.envelope.clear();
    frame.query = false;
    if (withBody) {
        frame.envelope.resize(length);
        _file.read(frame.envelope.data(), std::streamsize(length));
    } else {
        _file.seekg(std::streamoff(length), std::ios::cur);
        // Reading one byte short of the end tells a cut record from a complete one.
        if (length > 0) {
            _file.seekg(-1, std::ios::cur);
            char last = 0;
            _file.read(&last, 1);
        }
    }
    if (!_file) {
        fail("is cut off", error);
        return Next::Error;
    }
    if (withBody)
        frame.query = isQuery(frame.envelope);
    _lastAtMicros = frame.atMicros;
    ++_index;
    return Next::Message;
}

}  // namespace nb::viewer::net
