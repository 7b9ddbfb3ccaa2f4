#include "viewer/ui/timeline_strip.h"

#include "viewer/core/history.h"

#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>

#include <algorithm>
#include <functional>

namespace nb::viewer::ui {

namespace {

constexpr int kMargin = 12;

}  // namespace

QColor phaseColor(const std::string& phase) {
    // Golden-angle hues: neighbouring phases differ clearly.
    const std::size_t h = std::hash<std::string>{}(phase);
    return QColor::fromHsv(int((h % 97) * 137.508) % 360, 170, 210);
}

TimelineStrip::TimelineStrip(const History& history, QWidget* parent)
    : QWidget(parent), _history(history) {
    setMouseTracking(true);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setToolTip(tr("The steps so far: click or drag to show one"));
}

QSize TimelineStrip::sizeHint() const {
    return {480, 34};
}

QSize TimelineStrip::minimumSizeHint() const {
    return {120, 34};
}

int TimelineStrip::xOf(std::size_t position) const {
    const std::size_t first = _history.firstPosition();
    const std::size_t span = std::max<std::size_t>(_history.lastPosition() - first, 1);
    const int w = std::max(width() - 2 * kMargin, 1);
    return kMargin + int(double(position - first) / double(span) * w + 0.5);
}

std::size_t TimelineStrip::positionAt(int x) const {
    const std::size_t first = _history.firstPosition();
    const std::size_t span = _history.lastPosition() - first;
    const int w = std::max(width() - 2 * kMargin, 1);
    const double t = std::clamp(double(x - kMargin) / double(w), 0.0, 1.0);
    return first + std::size_t(t * double(span) + 0.5);
}

QString TimelineStrip::describe(std::size_t position) const {
    if (position <= _history.firstPosition()) {
        return position == 0 ? tr("the start") : tr("step %1, the oldest kept").arg(position);
    }
    const HistoryStep& step = _history.step(position);
    QString text = tr("step %1").arg(position);
    if (step.kind == HistoryStep::Kind::Time) {
        return text + tr(": %n change(s)", nullptr, int(step.changes));
    }
    if (!step.phase.empty()) {
        text += QStringLiteral(" \u2014 ") + QString::fromStdString(step.phase);
    }
    if (!step.description.empty()) {
        text += QStringLiteral(": ") + QString::fromStdString(step.description);
    }
    if (!step.client.empty()) {
        text += tr(" (%1)").arg(QString::fromStdString(step.client));
    }
    return text;
}

void TimelineStrip::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    const int mid = height() / 2;
    p.setPen(palette().mid().color());
    p.drawLine(kMargin, mid, width() - kMargin, mid);
    const std::size_t first = _history.firstPosition();
    const std::size_t last = _history.lastPosition();
    for (std::size_t position = first + 1; position <= last; ++position) {
        const HistoryStep& step = _history.step(position);
        const int x = xOf(position);
        if (step.kind == HistoryStep::Kind::Checkpoint) {
            p.setPen(QPen(phaseColor(step.phase), 2));
            p.drawLine(x, mid - 9, x, mid + 9);
        } else {
            p.setPen(palette().mid().color());
            p.drawLine(x, mid - 4, x, mid + 4);
        }
    }
    // The live end.
    const int liveX = width() - kMargin;
    p.setPen(QPen(QColor(40, 170, 80), 3));
    p.drawLine(liveX, 3, liveX, height() - 3);
    // The position shown.
    if (const std::optional<std::size_t> shown = _history.shownPosition()) {
        const int x = xOf(*shown);
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(255, 140, 20));
        const QPoint marker[] = {{x - 6, 1}, {x + 6, 1}, {x, 11}};
        p.drawPolygon(marker, 3);
        p.setPen(QPen(QColor(255, 140, 20), 2));
        p.drawLine(x, 8, x, height() - 2);
    }
}

void TimelineStrip::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        emit positionChosen(positionAt(int(event->position().x())));
    }
}

void TimelineStrip::mouseMoveEvent(QMouseEvent* event) {
    const int x = int(event->position().x());
    if (event->buttons() & Qt::LeftButton) {
        emit positionChosen(positionAt(x));  // scrubbing
    }
    QToolTip::showText(event->globalPosition().toPoint(), describe(positionAt(x)), this);
}

}  // namespace nb::viewer::ui
