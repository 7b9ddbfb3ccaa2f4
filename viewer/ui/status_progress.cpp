#include "viewer/ui/status_progress.h"

#include <QCoreApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QToolButton>

namespace nb::viewer::ui {

StatusProgress::StatusProgress(QWidget* parent) : QWidget(parent) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    _label = new QLabel(this);
    _bar = new QProgressBar(this);
    _bar->setObjectName(QStringLiteral("statusProgressBar"));
    _bar->setMaximumWidth(160);
    _cancel = new QToolButton(this);
    _cancel->setObjectName(QStringLiteral("statusProgressCancel"));
    _cancel->setText(tr("Cancel"));
    connect(_cancel, &QToolButton::clicked, this, &StatusProgress::cancel);
    layout->addWidget(_label);
    layout->addWidget(_bar);
    layout->addWidget(_cancel);
    hide();
}

bool StatusProgress::begin(const QString& what) {
    if (_active) {
        return false;
    }
    _active = true;
    _canceled = false;
    _what = what;
    return true;
}

bool StatusProgress::step(int done, int total) {
    if (!_active) {
        return true;
    }
    if (total > 1) {
        if (isHidden()) {
            _label->setText(_what);
            _bar->setRange(0, total);
            show();
        }
        _bar->setValue(done);
    }
    emit stepped(done, total);
    // Paint the bar and take a click on Cancel; the work goes on meanwhile.
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    return !_canceled;
}

void StatusProgress::end() {
    _active = false;
    _canceled = false;
    hide();
}

}  // namespace nb::viewer::ui
