#pragma once
// The golden diffs: one file per case (`*.diff`), the one specification of the order in
// which a GraphDiff is applied (proto/PROTOCOL.md, "Graphs"). Both implementations of
// that order, libnbclient's mirror (tests/client/golden_diff_test.cpp) and the viewer's
// validation and application (tests/viewer/golden_diff_test.cpp), apply every case and
// compare with its expected graph, so the two cannot drift apart.
//
// A case file holds sections started by a line "--- <name>":
//   --- before   a GraphDiff (protobuf text format) that builds the starting graph
//   --- diff     the GraphDiff under test
//   --- expect   the graph after it, one element a line, ordered by kind then id:
//                  v <id> <x> <y> <z> [exact <x> <y> <z>]
//                  e <id> <tail> <head>
//                  f <id> <vertex ids of the cycle...>
//                  label v|e|f <id> <text>
//                or "rejected <field>": the diff is refused (field relative to the
//                GraphDiff, as the viewer names it; libnbclient's mirror may name a
//                prefix of it) and the graph stays as "before" left it.
// Lines starting with '#' outside the text-format sections are comments.

#include <google/protobuf/text_format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "nubuck/v1/graph.pb.h"

namespace nb::golden {

struct GoldenDiffCase {
    std::string name;  // the file's stem
    nubuck::v1::GraphDiff before;
    nubuck::v1::GraphDiff diff;
    std::string expect;  // the lines of the expect section, each ending in '\n'
};

inline GoldenDiffCase readGoldenDiffCase(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) {
        throw std::runtime_error("cannot read " + path.string());
    }
    GoldenDiffCase c;
    c.name = path.stem().string();
    std::string section, line;
    std::string text[2];
    while (std::getline(in, line)) {
        if (line.rfind("--- ", 0) == 0) {
            section = line.substr(4);
            if (section != "before" && section != "diff" && section != "expect") {
                throw std::runtime_error(path.string() + ": unknown section '" + section + "'");
            }
            continue;
        }
        if (section == "before") {
            text[0] += line + "\n";
        } else if (section == "diff") {
            text[1] += line + "\n";
        } else if (section == "expect" && !line.empty() && line[0] != '#') {
            c.expect += line + "\n";
        }
    }
    nubuck::v1::GraphDiff* targets[2] = {&c.before, &c.diff};
    for (int i = 0; i < 2; ++i) {
        if (!google::protobuf::TextFormat::ParseFromString(text[i], targets[i])) {
            throw std::runtime_error(path.string() + ": a section is not a GraphDiff");
        }
    }
    return c;
}

// Every case of `dir`, by file name.
inline std::vector<GoldenDiffCase> readGoldenDiffCases(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> paths;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() == ".diff") {
            paths.push_back(entry.path());
        }
    }
    std::sort(paths.begin(), paths.end());
    std::vector<GoldenDiffCase> cases;
    for (const auto& p : paths) {
        cases.push_back(readGoldenDiffCase(p));
    }
    return cases;
}

// The expected form of a coordinate: shortest text that reads back the same double.
inline std::string goldenNumber(double value) {
    char buffer[32];
    for (int precision = 1; precision <= 17; ++precision) {
        std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
        if (std::stod(buffer) == value) {
            break;
        }
    }
    return buffer;
}

}  // namespace nb::golden
