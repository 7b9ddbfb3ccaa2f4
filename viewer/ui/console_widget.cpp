#include "viewer/ui/console_widget.h"

#include "viewer/core/config_variables.h"

#include <QFontDatabase>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QVBoxLayout>

namespace nb::viewer::ui {

ConsoleWidget::ConsoleWidget(ConfigVariables& variables, QWidget* parent)
    : QWidget(parent), _variables(variables) {
    const QFont fixed = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    _output = new QPlainTextEdit(this);
    _output->setObjectName(QStringLiteral("consoleOutput"));
    _output->setReadOnly(true);
    _output->setFont(fixed);
    _output->setMaximumBlockCount(2000);
    _output->setPlainText(tr("Type help for the commands, list for the variables."));
    _input = new QLineEdit(this);
    _input->setObjectName(QStringLiteral("consoleInput"));
    _input->setFont(fixed);
    _input->setPlaceholderText(tr("command or variable, e.g. r_lightingModel 1"));
    _input->installEventFilter(this);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(_output);
    layout->addWidget(_input);
    connect(_input, &QLineEdit::returnPressed, this, [this] {
        const QString line = _input->text();
        _input->clear();
        run(line);
    });
}

void ConsoleWidget::run(const QString& line) {
    if (!line.trimmed().isEmpty() && (_history.isEmpty() || _history.back() != line)) {
        _history.push_back(line);
    }
    _historyAt = int(_history.size());
    _output->appendPlainText(QStringLiteral("> ") + line);
    const std::string text = line.trimmed().toStdString();
    const std::string word = text.substr(0, text.find(' '));
    std::string answer;
    if (auto command = _commands.find(word); command != _commands.end()) {
        const std::size_t rest = text.find_first_not_of(' ', word.size());
        answer = command->second(rest == std::string::npos ? std::string_view{}
                                                           : std::string_view(text).substr(rest));
    } else {
        answer = runConsoleCommand(_variables, text);
    }
    if (!answer.empty()) {
        _output->appendPlainText(QString::fromStdString(answer));
    }
}

void ConsoleWidget::addCommand(const std::string& name, Command handler) {
    _commands[name] = std::move(handler);
}

QString ConsoleWidget::transcript() const {
    return _output->toPlainText();
}

bool ConsoleWidget::eventFilter(QObject* watched, QEvent* event) {
    if (watched != _input || event->type() != QEvent::KeyPress) {
        return QWidget::eventFilter(watched, event);
    }
    const auto* key = static_cast<QKeyEvent*>(event);
    switch (key->key()) {
        case Qt::Key_Tab: {
            // Only the first word is a name; values are not completed.
            const QString text = _input->text();
            if (!text.contains(QLatin1Char(' '))) {
                _input->setText(
                    QString::fromStdString(completeConsoleWord(_variables, text.toStdString())));
            }
            return true;  // Tab stays in the console
        }
        case Qt::Key_Up:
            if (_historyAt > 0) {
                _input->setText(_history[--_historyAt]);
            }
            return true;
        case Qt::Key_Down:
            if (_historyAt < int(_history.size())) {
                ++_historyAt;
                _input->setText(_historyAt < int(_history.size()) ? _history[_historyAt]
                                                                  : QString());
            }
            return true;
        default:
            return QWidget::eventFilter(watched, event);
    }
}

}  // namespace nb::viewer::ui
