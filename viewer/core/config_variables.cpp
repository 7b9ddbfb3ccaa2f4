#include "viewer/core/config_variables.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace nb::viewer {
namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) {
        s.remove_prefix(1);
    }
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) {
        s.remove_suffix(1);
    }
    return s;
}

std::string lower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return out;
}

bool parseDouble(std::string_view text, double& out) {
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, out);
    return ec == std::errc() && ptr == end && std::isfinite(out);
}

std::string shortest(double value) {
    char buffer[32];
    const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return ec == std::errc() ? std::string(buffer, ptr) : std::to_string(value);
}

std::string range(const ConfigVariable& v) {
    return v.type == ConfigType::Int ? std::to_string((long long)v.minimum) + " to " +
                                           std::to_string((long long)v.maximum)
                                     : shortest(v.minimum) + " to " + shortest(v.maximum);
}

// Splits at white space and commas.
std::vector<std::string_view> words(std::string_view text) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    auto separator = [](char c) { return std::isspace(static_cast<unsigned char>(c)) || c == ','; };
    while (i < text.size()) {
        while (i < text.size() && separator(text[i])) {
            ++i;
        }
        const std::size_t start = i;
        while (i < text.size() && !separator(text[i])) {
            ++i;
        }
        if (i > start) {
            out.push_back(text.substr(start, i - start));
        }
    }
    return out;
}

std::string describe(const ConfigVariable& v) {
    std::string out = v.name + " = " + v.value;
    if (v.value != v.defaultValue) {
        out += " (default " + v.defaultValue + ")";
    }
    out += "\n    " + v.description + " [" + ConfigVariables::typeName(v.type);
    if (v.type == ConfigType::Int || v.type == ConfigType::Double) {
        out += ", " + range(v);
    }
    return out + "]";
}

constexpr const char* kCommands[] = {"help", "list", "reset"};

}  // namespace

const char* ConfigVariables::typeName(ConfigType type) {
    switch (type) {
        case ConfigType::Bool:
            return "boolean: 0 or 1";
        case ConfigType::Int:
            return "integer";
        case ConfigType::Double:
            return "number";
        case ConfigType::Color:
            return "colour: #rrggbb or r g b in 0..1";
        case ConfigType::Text:
            return "text";
    }
    return "?";
}

bool ConfigVariables::canonical(const ConfigVariable& v, std::string_view raw, std::string& out,
                                std::string& error) {
    const std::string_view text = trim(raw);
    switch (v.type) {
        case ConfigType::Bool: {
            const std::string t = lower(text);
            if (t == "1" || t == "true" || t == "on" || t == "yes") {
                out = "1";
                return true;
            }
            if (t == "0" || t == "false" || t == "off" || t == "no") {
                out = "0";
                return true;
            }
            error = v.name + " is a boolean: 0 or 1, not \"" + std::string(text) + "\"";
            return false;
        }
        case ConfigType::Int: {
            long long value = 0;
            const char* end = text.data() + text.size();
            const auto [ptr, ec] = std::from_chars(text.data(), end, value);
            if (ec != std::errc() || ptr != end || text.empty()) {
                error = v.name + " is an integer, not \"" + std::string(text) + "\"";
                return false;
            }
            if (double(value) < v.minimum || double(value) > v.maximum) {
                error = v.name + " goes from " + range(v);
                return false;
            }
            out = std::to_string(value);
            return true;
        }
        case ConfigType::Double: {
            double value = 0.0;
            if (!parseDouble(text, value)) {
                error = v.name + " is a number, not \"" + std::string(text) + "\"";
                return false;
            }
            if (value < v.minimum || value > v.maximum) {
                error = v.name + " goes from " + range(v);
                return false;
            }
            out = shortest(value);
            return true;
        }
        case ConfigType::Color: {
            const std::string t = lower(text);
            if (t.size() == 7 && t[0] == '#' &&
                std::all_of(t.begin() + 1, t.end(),
                            [](unsigned char c) { return std::isxdigit(c) != 0; })) {
                out = t;
                return true;
            }
            const auto parts = words(text);
            double rgb[3];
            bool ok = parts.size() == 3;
            for (std::size_t i = 0; ok && i < 3; ++i) {
                ok = parseDouble(parts[i], rgb[i]) && rgb[i] >= 0.0 && rgb[i] <= 1.0;
            }
            if (!ok) {
                error = v.name + " is a colour: #rrggbb or three numbers in 0..1, not \"" +
                        std::string(text) + "\"";
                return false;
            }
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", int(std::lround(rgb[0] * 255)),
                          int(std::lround(rgb[1] * 255)), int(std::lround(rgb[2] * 255)));
            out = buffer;
            return true;
        }
        case ConfigType::Text:
            out = std::string(text);
            return true;
    }
    return false;
}

void ConfigVariables::add(ConfigVariable variable, Listener onChange) {
    std::string error;
    if (!canonical(variable, variable.defaultValue, variable.defaultValue, error)) {
        throw std::invalid_argument("bad default: " + error);
    }
    variable.value = variable.defaultValue;
    std::string name = variable.name;
    _variables[std::move(name)] = Entry{std::move(variable), std::move(onChange)};
}

std::string ConfigVariables::set(std::string_view name, std::string_view text) {
    auto found = _variables.find(name);
    if (found == _variables.end()) {
        return "no variable " + std::string(name);
    }
    Entry& entry = found->second;
    std::string value, error;
    if (!canonical(entry.variable, text, value, error)) {
        return error;
    }
    if (value == entry.variable.value) {
        return {};
    }
    entry.variable.value = std::move(value);
    if (entry.onChange) {
        entry.onChange(entry.variable);
    }
    return {};
}

std::string ConfigVariables::reset(std::string_view name) {
    const ConfigVariable* v = find(name);
    return v == nullptr ? "no variable " + std::string(name) : set(name, v->defaultValue);
}

const ConfigVariable* ConfigVariables::find(std::string_view name) const {
    auto found = _variables.find(name);
    return found == _variables.end() ? nullptr : &found->second.variable;
}

std::vector<const ConfigVariable*> ConfigVariables::matching(std::string_view prefix) const {
    std::vector<const ConfigVariable*> out;
    for (auto it = _variables.lower_bound(prefix);
         it != _variables.end() && std::string_view(it->first).substr(0, prefix.size()) == prefix;
         ++it) {
        out.push_back(&it->second.variable);
    }
    return out;
}

bool ConfigVariables::boolean(std::string_view name) const {
    const ConfigVariable* v = find(name);
    return v != nullptr && v->type == ConfigType::Bool && v->value == "1";
}

long long ConfigVariables::integer(std::string_view name) const {
    const ConfigVariable* v = find(name);
    return v != nullptr && v->type == ConfigType::Int ? std::stoll(v->value) : 0;
}

double ConfigVariables::number(std::string_view name) const {
    const ConfigVariable* v = find(name);
    double value = 0.0;
    return v != nullptr && v->type == ConfigType::Double && parseDouble(v->value, value) ? value
                                                                                         : 0.0;
}

glm::vec3 ConfigVariables::color(std::string_view name) const {
    const ConfigVariable* v = find(name);
    if (v == nullptr || v->type != ConfigType::Color) {
        return glm::vec3(0.0f);
    }
    const unsigned long rgb = std::stoul(v->value.substr(1), nullptr, 16);
    return glm::vec3(float((rgb >> 16) & 0xFF), float((rgb >> 8) & 0xFF), float(rgb & 0xFF)) /
           255.0f;
}

std::string ConfigVariables::text(std::string_view name) const {
    const ConfigVariable* v = find(name);
    return v != nullptr ? v->value : std::string();
}

std::string runConsoleCommand(ConfigVariables& variables, std::string_view line) {
    const std::string_view input = trim(line);
    if (input.empty()) {
        return {};
    }
    const std::size_t space = input.find_first_of(" \t");
    const std::string_view head = input.substr(0, space);
    const std::string_view rest =
        space == std::string_view::npos ? std::string_view() : trim(input.substr(space));
    if (head == "help") {
        return "help                 this text\n"
               "list [PREFIX]        the variables (starting with PREFIX) and their values\n"
               "NAME                 a variable's value, default, type and meaning\n"
               "NAME VALUE           sets a variable\n"
               "reset NAME           sets a variable back to its default\n"
               "Tab completes names; Up and Down go through the history.";
    }
    if (head == "list") {
        std::ostringstream out;
        const auto found = variables.matching(rest);
        for (const ConfigVariable* v : found) {
            out << (out.tellp() > 0 ? "\n" : "") << v->name << " = " << v->value;
        }
        return found.empty() ? "no variable starts with \"" + std::string(rest) + "\"" : out.str();
    }
    if (head == "reset") {
        if (const std::string error = variables.reset(rest); !error.empty()) {
            return error;
        }
        return variables.find(rest)->name + " = " + variables.find(rest)->value;
    }
    const ConfigVariable* v = variables.find(head);
    if (v == nullptr) {
        return "unknown command or variable \"" + std::string(head) +
               "\" (help shows the commands, list the variables)";
    }
    if (rest.empty()) {
        return describe(*v);
    }
    if (const std::string error = variables.set(head, rest); !error.empty()) {
        return error;
    }
    return v->name + " = " + v->value;
}

std::string completeConsoleWord(const ConfigVariables& variables, std::string_view prefix) {
    std::vector<std::string> names;
    for (const char* command : kCommands) {
        if (std::string_view(command).substr(0, prefix.size()) == prefix) {
            names.emplace_back(command);
        }
    }
    for (const ConfigVariable* v : variables.matching(prefix)) {
        names.push_back(v->name);
    }
    if (names.empty()) {
        return std::string(prefix);
    }
    std::string common = names.front();
    for (const std::string& name : names) {
        std::size_t n = 0;
        while (n < common.size() && n < name.size() && common[n] == name[n]) {
            ++n;
        }
        common.resize(n);
    }
    // A whole name gets a space, ready for the value.
    return names.size() == 1 ? common + " " : common;
}

}  // namespace nb::viewer
