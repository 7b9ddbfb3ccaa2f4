// readGeomFile: reads a closed polyhedron from a `.geom` file (operators/GEOM_FORMAT.md)
// into a ConvexPolyhedron, with the exact coordinates when the file has them (the drawing
// doubles otherwise, taken as exact binary fractions). Colours and free edges are
// skipped: the merge needs only points and faces.
#pragma once

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "convex_polyhedron.h"

namespace preparata_hong {

namespace detail {

// The next line that is neither blank nor a comment, split at blanks; false at the end.
inline bool nextTokens(std::istream& in, std::vector<std::string>& tokens) {
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        tokens.clear();
        for (std::string word; words >> word;) {
            tokens.push_back(word);
        }
        if (!tokens.empty() && tokens[0][0] != '#') {
            return true;
        }
    }
    return false;
}

// An exact rational "p" or "p/q" as a kernel number, digit by digit; false if malformed.
template <class FT>
bool parseRational(const std::string& text, FT& out) {
    auto digits = [](const std::string& s, FT& value) {
        value = 0;
        if (s.empty()) {
            return false;
        }
        for (char c : s) {
            if (!std::isdigit(static_cast<unsigned char>(c))) {
                return false;
            }
            value = value * 10 + (c - '0');
        }
        return true;
    };
    const bool negative = !text.empty() && text[0] == '-';
    const std::string body = negative ? text.substr(1) : text;
    const auto slash = body.find('/');
    FT numerator, denominator = 1;
    if (!digits(body.substr(0, slash), numerator) ||
        (slash != std::string::npos &&
         (!digits(body.substr(slash + 1), denominator) || denominator == 0))) {
        return false;
    }
    out = (negative ? -numerator : numerator) / denominator;
    return true;
}

}  // namespace detail

template <class Kernel>
nb::Result<ConvexPolyhedron<Kernel>> readGeomFile(const std::string& path) {
    using FT = typename Kernel::FT;
    std::ifstream in(path);
    if (!in) {
        return declined("cannot open " + path);
    }
    auto bad = [&](const std::string& what) { return declined(path + ": " + what); };
    std::vector<std::string> t;
    if (!detail::nextTokens(in, t) || t.size() != 2 || t[0] != "nubuck-geom" || t[1] != "1") {
        return bad("not a .geom file of version 1");
    }
    if (!detail::nextTokens(in, t) || t[0] != "vertices" || t.size() < 2) {
        return bad("expected 'vertices <n>'");
    }
    bool exact = false, colours = false;
    for (std::size_t k = 2; k < t.size(); ++k) {
        exact = exact || t[k] == "exact";
        colours = colours || t[k] == "colors";
    }
    ConvexPolyhedron<Kernel> poly;
    const long vertexCount = std::atol(t[1].c_str());
    for (long i = 0; i < vertexCount; ++i) {
        if (!detail::nextTokens(in, t) || t.size() != 3u + (exact ? 3 : 0) + (colours ? 1 : 0)) {
            return bad("vertex " + std::to_string(i) + " is missing or malformed");
        }
        FT c[3];
        for (int k = 0; k < 3; ++k) {
            if (exact ? !detail::parseRational(t[3 + k], c[k]) : false) {
                return bad("vertex " + std::to_string(i) + " has a malformed exact coordinate");
            }
            if (!exact) {
                c[k] = FT(std::strtod(t[k].c_str(), nullptr));
            }
        }
        poly.points.emplace_back(c[0], c[1], c[2]);
    }
    if (!detail::nextTokens(in, t) || t[0] != "edges" || t.size() != 2) {
        return bad("expected 'edges <m>'");
    }
    for (long i = std::atol(t[1].c_str()); i > 0; --i) {
        if (!detail::nextTokens(in, t)) {
            return bad("the file ends among the edges");
        }
    }
    if (!detail::nextTokens(in, t) || t[0] != "faces" || t.size() < 2) {
        return bad("expected 'faces <k>'");
    }
    const bool faceColours = t.size() > 2 && t[2] == "colors";
    for (long f = std::atol(t[1].c_str()); f > 0; --f) {
        if (!detail::nextTokens(in, t) ||
            t.size() != 1u + std::strtoul(t[0].c_str(), nullptr, 10) + (faceColours ? 1 : 0)) {
            return bad("a face is missing or malformed");
        }
        std::vector<std::uint32_t> face;
        for (std::size_t k = 1; k < t.size() - (faceColours ? 1 : 0); ++k) {
            face.push_back(static_cast<std::uint32_t>(std::strtoul(t[k].c_str(), nullptr, 10)));
        }
        poly.faces.push_back(std::move(face));
    }
    if (!detail::nextTokens(in, t) || t[0] != "end") {
        return bad("expected 'end' after the faces");
    }
    return poly;
}

}  // namespace preparata_hong
