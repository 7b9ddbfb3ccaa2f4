#pragma once

#include <QStringList>
#include <QWidget>

#include <functional>
#include <map>
#include <string>
#include <string_view>

class QLineEdit;
class QPlainTextEdit;

namespace nb::viewer {
class ConfigVariables;
}

namespace nb::viewer::ui {

/// The console: a line to type commands into (`r_lightingModel 2`, `list screenshot`, see
/// runConsoleCommand) and what they answered above it. Tab completes names, Up and Down
/// walk the history.
class ConsoleWidget : public QWidget {
    Q_OBJECT
public:
    ConsoleWidget(ConfigVariables& variables, QWidget* parent = nullptr);

    /// Runs a command as if typed, echoing it and its answer.
    void run(const QString& line);
    /// A command of the window's own besides the variables' language: `handler` gets the
    /// rest of the line (trimmed) and returns the answer.
    using Command = std::function<std::string(std::string_view arguments)>;
    void addCommand(const std::string& name, Command handler);
    QLineEdit* input() const { return _input; }
    QString transcript() const;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    ConfigVariables& _variables;
    QPlainTextEdit* _output = nullptr;
    QLineEdit* _input = nullptr;
    QStringList _history;
    std::map<std::string, Command, std::less<>> _commands;
    int _historyAt = 0;  // == _history.size(): the line being typed
};

}  // namespace nb::viewer::ui
