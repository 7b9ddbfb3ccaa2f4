#pragma once
// Configuration variables: named, typed settings of the viewer that the console reads and
// sets at run time (`r_lightingModel 2`), as in the 2015 tool. Each has a type, a range, a
// default and a description; setting one checks the text, stores it in canonical form and
// tells the part of the viewer that owns it. No Qt: the console widget and the tests use
// the same registry.

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace nb::viewer {

enum class ConfigType { Bool, Int, Double, Color, Text };

struct ConfigVariable {
    std::string name;
    ConfigType type = ConfigType::Int;
    std::string defaultValue;  // canonical text
    std::string description;
    double minimum = 0.0;  // Int and Double
    double maximum = 0.0;
    std::string value = {};  // canonical text, the current value
};

class ConfigVariables {
public:
    using Listener = std::function<void(const ConfigVariable&)>;

    /// Registers a variable at its default (which must be valid) and calls `onChange` with
    /// every later change of its value.
    void add(ConfigVariable variable, Listener onChange = {});

    /// Sets a variable from text: "1", "true", "on" for booleans; "#rrggbb" or three numbers
    /// in [0, 1] for colours. Returns the error ("" on success); an invalid value changes
    /// nothing. The listener is told only when the value changed.
    std::string set(std::string_view name, std::string_view text);
    std::string reset(std::string_view name);

    const ConfigVariable* find(std::string_view name) const;
    /// Variables whose names start with `prefix`, by name.
    std::vector<const ConfigVariable*> matching(std::string_view prefix) const;

    /// Typed values of registered variables (of the right type; 0 / false / black if not).
    bool boolean(std::string_view name) const;
    long long integer(std::string_view name) const;
    double number(std::string_view name) const;
    glm::vec3 color(std::string_view name) const;
    std::string text(std::string_view name) const;

    static const char* typeName(ConfigType type);

private:
    struct Entry {
        ConfigVariable variable;
        Listener onChange;
    };
    // Canonical text of `text` for `variable`, or the error.
    static bool canonical(const ConfigVariable& variable, std::string_view text, std::string& out,
                          std::string& error);

    std::map<std::string, Entry, std::less<>> _variables;
};

/// The console's command language over a registry: `help`, `list [prefix]`, `NAME` (shows
/// it), `NAME VALUE` (sets it), `reset NAME`. Returns what the console prints.
std::string runConsoleCommand(ConfigVariables& variables, std::string_view line);

/// Completes the variable or command name `prefix` as far as it is unambiguous.
std::string completeConsoleWord(const ConfigVariables& variables, std::string_view prefix);

}  // namespace nb::viewer
