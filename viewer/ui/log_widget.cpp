#include "viewer/ui/log_widget.h"

#include <QDateTime>
#include <QFontDatabase>

namespace nb::viewer::ui {

LogWidget::LogWidget(QWidget* parent) : QPlainTextEdit(parent) {
    setReadOnly(true);
    setMaximumBlockCount(10000);
    setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    setLineWrapMode(QPlainTextEdit::NoWrap);
}

void LogWidget::append(const LogEntry& entry) {
    if (entry.sequence != 0 && entry.sequence <= _lastSequence) {
        return;
    }
    _lastSequence = std::max(_lastSequence, entry.sequence);
    const auto millis =
        std::chrono::duration_cast<std::chrono::milliseconds>(entry.time.time_since_epoch())
            .count();
    const QString time =
        QDateTime::fromMSecsSinceEpoch(qint64(millis)).toString(QStringLiteral("HH:mm:ss.zzz"));
    // appendPlainText never interprets markup, so client text is shown as sent.
    appendPlainText(QStringLiteral("%1 %2 %3: %4")
                        .arg(time, QString::fromLatin1(logLevelName(entry.level)),
                             QString::fromStdString(entry.source),
                             QString::fromStdString(entry.text)));
}

void LogWidget::appendNew(const LogModel& model) {
    for (auto it = model.after(_lastSequence); it != model.entries().end(); ++it) {
        append(*it);
    }
}

}  // namespace nb::viewer::ui
