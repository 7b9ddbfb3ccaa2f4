#include "bench_report.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace nb::bench {

std::optional<bool> Figure::goalMet() const {
    if (!value || goalKind == GoalKind::None)
        return std::nullopt;
    return goalKind == GoalKind::AtMost ? *value <= goal : *value >= goal;
}

void Report::notMeasured(std::string name, std::string description, std::string unit, GoalKind kind,
                         double goal, std::string reason) {
    Figure f;
    f.name = std::move(name);
    f.description = std::move(description);
    f.unit = std::move(unit);
    f.goalKind = kind;
    f.goal = goal;
    f.note = "not measured: " + std::move(reason);
    add(std::move(f));
}

void Report::setContext(std::string key, std::string value) {
    _context.emplace_back(std::move(key), std::move(value));
}

namespace {

std::string formatNumber(double v) {
    char buffer[64];
    const double a = std::fabs(v);
    if (a != 0.0 && (a < 1e-3 || a >= 1e7))
        std::snprintf(buffer, sizeof buffer, "%.3e", v);
    else if (a >= 1000.0)
        std::snprintf(buffer, sizeof buffer, "%.0f", v);
    else
        std::snprintf(buffer, sizeof buffer, "%.4g", v);
    return buffer;
}

std::string goalText(const Figure& f) {
    switch (f.goalKind) {
        case GoalKind::AtMost:
            return "<= " + formatNumber(f.goal);
        case GoalKind::AtLeast:
            return ">= " + formatNumber(f.goal);
        case GoalKind::None:
            break;
    }
    return "";
}

std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
        switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\t':
                out += "\\t";
                break;
            default:
                if (static_cast<unsigned char>(c) < 0x20) {
                    char buffer[8];
                    std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
                    out += buffer;
                } else {
                    out += c;
                }
        }
    }
    return out + "\"";
}

std::string jsonNumber(const std::optional<double>& v) {
    if (!v || !std::isfinite(*v))
        return "null";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.17g", *v);
    return buffer;
}

}  // namespace

void Report::printTable(std::FILE* out) const {
    std::fprintf(out, "%-34s %14s %-6s %14s %-6s %-9s %s\n", "figure", "value", "unit", "baseline",
                 "unit", "goal", "met");
    std::fprintf(out, "%s\n", std::string(100, '-').c_str());
    for (const Figure& f : _figures) {
        const std::optional<bool> met = f.goalMet();
        std::fprintf(out, "%-34s %14s %-6s %14s %-6s %-9s %s\n", f.name.c_str(),
                     f.value ? formatNumber(*f.value).c_str() : "-", f.unit.c_str(),
                     f.baseline ? formatNumber(*f.baseline).c_str() : "", f.baselineUnit.c_str(),
                     goalText(f).c_str(), met ? (*met ? "yes" : "NO") : (f.value ? "" : "n/m"));
        if (!f.note.empty())
            std::fprintf(out, "    %s\n", f.note.c_str());
    }
}

bool Report::writeJson(const std::string& path, std::string& error) const {
    std::ostringstream json;
    json << "{\n  \"context\": {";
    for (std::size_t i = 0; i < _context.size(); ++i) {
        json << (i ? ",\n    " : "\n    ") << jsonString(_context[i].first) << ": "
             << jsonString(_context[i].second);
    }
    json << "\n  },\n  \"figures\": [";
    for (std::size_t i = 0; i < _figures.size(); ++i) {
        const Figure& f = _figures[i];
        const std::optional<bool> met = f.goalMet();
        json << (i ? ",\n" : "\n") << "    {\"name\": " << jsonString(f.name)
             << ", \"description\": " << jsonString(f.description)
             << ", \"measured\": " << (f.value ? "true" : "false")
             << ", \"value\": " << jsonNumber(f.value) << ", \"unit\": " << jsonString(f.unit)
             << ", \"baseline_name\": " << jsonString(f.baselineName)
             << ", \"baseline\": " << jsonNumber(f.baseline)
             << ", \"baseline_unit\": " << jsonString(f.baselineUnit)
             << ", \"goal\": " << jsonString(goalText(f))
             << ", \"goal_met\": " << (met ? (*met ? "true" : "false") : "null")
             << ", \"note\": " << jsonString(f.note) << "}";
    }
    json << "\n  ]\n}\n";
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) {
        error = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    out << json.str();
    out.close();
    if (!out) {
        error = "writing " + path + " failed";
        return false;
    }
    return true;
}

}  // namespace nb::bench
