#pragma once
// The benchmark's results: named figures, each with its value, unit, the baseline it is
// compared with (measured in the same run), the ratio and the goal. Printed as a table and
// written as JSON; a figure that could not be measured says so and why, with no value.

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace nb::bench {

// How a figure is judged against its goal.
enum class GoalKind { None, AtMost, AtLeast };

struct Figure {
    std::string name = {};  // stable identifier, e.g. "full_graph.throughput_ratio"
    std::string description = {};
    std::optional<double> value = {};  // nothing = not measured
    std::string unit = {};
    std::string baselineName = {};  // what `value` is compared with (empty: an absolute goal)
    std::optional<double> baseline = {};
    std::string baselineUnit = {};
    GoalKind goalKind = GoalKind::None;
    double goal = 0.0;
    std::string note = {};  // how it was measured, or why it was not

    // The value judged against the goal: nothing when there is no goal or no value.
    std::optional<bool> goalMet() const;
};

class Report {
public:
    void add(Figure figure) { _figures.push_back(std::move(figure)); }
    // A figure that was not measured, with the reason.
    void notMeasured(std::string name, std::string description, std::string unit, GoalKind kind,
                     double goal, std::string reason);

    const std::vector<Figure>& figures() const { return _figures; }
    void setContext(std::string key, std::string value);

    void printTable(std::FILE* out) const;
    // Writes {"context": {...}, "figures": [...]}; returns false with a reason.
    bool writeJson(const std::string& path, std::string& error) const;

private:
    std::vector<Figure> _figures;
    std::vector<std::pair<std::string, std::string>> _context;
};

}  // namespace nb::bench
