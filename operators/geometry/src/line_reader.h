#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "nb/ops/mesh_io.h"

namespace nb::ops::io {

// Reads a text file line by line, splitting into whitespace-separated tokens and
// counting lines, so every parse error can name where it happened.
class LineReader {
public:
    LineReader(std::istream& in, std::string source) : _in(in), _source(std::move(source)) {}

    // The next line's tokens (comment lines starting with `comment` skipped when non-zero,
    // blank lines skipped); false at end of file.
    bool next(std::vector<std::string_view>& tokens, char comment = '#') {
        while (std::getline(_in, _line)) {
            ++_lineNumber;
            if (!_line.empty() && _line.back() == '\r') {
                _line.pop_back();
            }
            tokens.clear();
            std::string_view rest(_line);
            while (!rest.empty()) {
                const auto start = rest.find_first_not_of(" \t");
                if (start == std::string_view::npos) {
                    break;
                }
                rest.remove_prefix(start);
                const auto end = rest.find_first_of(" \t");
                tokens.push_back(rest.substr(0, end));
                rest = end == std::string_view::npos ? std::string_view() : rest.substr(end);
            }
            if (tokens.empty() || (comment != 0 && tokens.front().front() == comment)) {
                continue;
            }
            return true;
        }
        if (_in.bad()) {
            fail("read error");
        }
        return false;
    }

    std::size_t line() const { return _lineNumber; }
    const std::string& source() const { return _source; }
    std::istream& stream() { return _in; }

    [[noreturn]] void fail(const std::string& message) const {
        throw MeshFileError(_source, _lineNumber, message);
    }

    double number(std::string_view token, const char* what) const {
        double value = 0.0;
        const auto* end = token.data() + token.size();
        const auto [ptr, ec] = std::from_chars(token.data(), end, value);
        if (ec != std::errc() || ptr != end) {
            fail(std::string("expected a number for ") + what + ", found '" + std::string(token) +
                 "'");
        }
        if (!std::isfinite(value)) {
            fail(std::string(what) + " is not finite");
        }
        return value;
    }

    std::int64_t integer(std::string_view token, const char* what) const {
        std::int64_t value = 0;
        const auto* end = token.data() + token.size();
        const auto [ptr, ec] = std::from_chars(token.data(), end, value);
        if (ec != std::errc() || ptr != end) {
            fail(std::string("expected an integer for ") + what + ", found '" + std::string(token) +
                 "'");
        }
        return value;
    }

    std::size_t count(std::string_view token, const char* what, std::size_t limit) const {
        const auto value = integer(token, what);
        if (value < 0) {
            fail(std::string(what) + " is negative");
        }
        if (static_cast<std::uint64_t>(value) > limit) {
            fail(std::string(what) + " " + std::to_string(value) + " exceeds the limit of " +
                 std::to_string(limit));
        }
        return static_cast<std::size_t>(value);
    }

private:
    std::istream& _in;
    std::string _source;
    std::string _line;
    std::size_t _lineNumber = 0;
};

// Checks a face read from a file and fails with a line-numbered message.
inline void checkFace(const LineReader& reader, const std::vector<std::uint32_t>& face,
                      std::size_t vertexCount) {
    if (face.size() < 3) {
        reader.fail("a face needs at least 3 vertices, found " + std::to_string(face.size()));
    }
    for (std::size_t k = 0; k < face.size(); ++k) {
        if (face[k] >= vertexCount) {
            reader.fail("face refers to vertex " + std::to_string(face[k]) + " but only " +
                        std::to_string(vertexCount) + " exist");
        }
        if (face[k] == face[(k + 1) % face.size()]) {
            reader.fail("face repeats vertex " + std::to_string(face[k]) + " consecutively");
        }
    }
}

// PLY reader (ply_reader.cpp).
PolyMesh readPly(std::istream& in, const std::string& source);

}  // namespace nb::ops::io
