#pragma once

#include "viewer/world/log_model.h"

#include <QPlainTextEdit>

namespace nb::viewer::ui {

/// The log pane: every log entry (client messages, rejected frames, connections,
/// screenshots) as one line "time level source: text". Text is shown verbatim, never
/// interpreted as markup. Bounded like the log model.
class LogWidget : public QPlainTextEdit {
    Q_OBJECT

public:
    explicit LogWidget(QWidget* parent = nullptr);

    /// Appends `entry` unless it was shown already (entries carry sequence numbers).
    void append(const LogEntry& entry);
    /// Appends every entry of `model` not shown yet.
    void appendNew(const LogModel& model);

    std::uint64_t lastShownSequence() const { return _lastSequence; }

private:
    std::uint64_t _lastSequence = 0;
};

}  // namespace nb::viewer::ui
