#pragma once

#include <QWidget>

#include <cstddef>

namespace nb::viewer {
class History;
}

namespace nb::viewer::ui {

/// The strip of the timeline: a tick per step of the history (checkpoints coloured by
/// their phase, taller; time steps grey), the position shown (an orange marker) and the
/// live end (green, "live"). Hovering a tick tells its step: number, phase, description
/// and client. A click or a drag with the left button chooses the position under the
/// cursor (positionChosen); dragging scrubs through the steps.
///
/// Reads the history on every paint; `history` must outlive the strip.
class TimelineStrip : public QWidget {
    Q_OBJECT

public:
    explicit TimelineStrip(const History& history, QWidget* parent = nullptr);

    /// The position a click at `x` chooses (the nearest step end).
    std::size_t positionAt(int x) const;
    /// Where `position` is drawn.
    int xOf(std::size_t position) const;
    /// What hovering `position` tells.
    QString describe(std::size_t position) const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    void positionChosen(std::size_t position);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;

private:
    const History& _history;
};

/// The colour of a phase's ticks (the same phase always gets the same colour).
QColor phaseColor(const std::string& phase);

}  // namespace nb::viewer::ui
