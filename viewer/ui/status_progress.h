#pragma once

#include <QWidget>

class QLabel;
class QProgressBar;
class QToolButton;

namespace nb::viewer::ui {

/// Long work of the window (large tiled screenshots) in the status bar: what runs, a
/// progress bar and Cancel. The work calls step() as it goes; step() lets the event loop
/// run so that Cancel can be clicked, and answers whether to go on. Shown only once the
/// work has more than one step; one piece of work at a time.
class StatusProgress : public QWidget {
    Q_OBJECT
public:
    explicit StatusProgress(QWidget* parent = nullptr);

    /// Starts a piece of work called `what`; false when another one runs.
    bool begin(const QString& what);
    /// `done` of `total` steps are done. False when the user canceled (the work should
    /// stop and end()).
    bool step(int done, int total);
    /// The work ended (done, failed or canceled): hides the bar.
    void end();

    bool active() const { return _active; }
    /// Cancels the running work (the Cancel button).
    void cancel() { _canceled = true; }

signals:
    /// After each step, with the bar updated (for the tests).
    void stepped(int done, int total);

private:
    QLabel* _label = nullptr;
    QProgressBar* _bar = nullptr;
    QToolButton* _cancel = nullptr;
    QString _what;
    bool _active = false;
    bool _canceled = false;
};

}  // namespace nb::viewer::ui
