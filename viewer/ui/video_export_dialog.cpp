#include "viewer/ui/video_export_dialog.h"

#include "viewer/core/history.h"
#include "viewer/headless/history_video.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

#include <filesystem>
#include <functional>

namespace nb::viewer::ui {

namespace {

QSpinBox* spinBox(int minimum, int maximum, int value, const char* name, QWidget* parent) {
    auto* box = new QSpinBox(parent);
    box->setRange(minimum, maximum);
    box->setValue(value);
    box->setObjectName(QString::fromLatin1(name));
    return box;
}

// A line edit with a "Browse..." button that asks `ask` for a file name.
QWidget* fileRow(QLineEdit* edit, QWidget* parent, std::function<QString()> ask) {
    auto* row = new QWidget(parent);
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(edit, 1);
    auto* browse = new QPushButton(VideoExportDialog::tr("Browse..."), row);
    QObject::connect(browse, &QPushButton::clicked, row, [edit, ask = std::move(ask)] {
        if (const QString path = ask(); !path.isEmpty())
            edit->setText(path);
    });
    layout->addWidget(browse);
    return row;
}

}  // namespace

VideoExportDialog::VideoExportDialog(const History& history, QWidget* parent)
    : QDialog(parent), _history(history) {
    setWindowTitle(tr("Export Video"));
    setObjectName(QStringLiteral("videoExportDialog"));
    const video::VideoOptions defaults;
    const int first = int(history.firstPosition());
    const int last = int(history.lastPosition());

    _source = new QComboBox(this);
    _source->setObjectName(QStringLiteral("videoSource"));
    _source->addItem(tr("Timeline (steps of this viewer's history)"));
    _source->addItem(tr("Recording file (.nbrec)"));
    _recording = new QLineEdit(this);
    _recording->setObjectName(QStringLiteral("videoRecording"));
    _path = new QLineEdit(QStringLiteral("nubuck.mp4"), this);
    _path->setObjectName(QStringLiteral("videoPath"));
    _width = spinBox(2, video::VideoOptions::kMaxSidePx, defaults.widthPx, "videoWidth", this);
    _height = spinBox(2, video::VideoOptions::kMaxSidePx, defaults.heightPx, "videoHeight", this);
    _width->setSingleStep(2);
    _height->setSingleStep(2);
    _fps = spinBox(video::VideoOptions::kMinFps, video::VideoOptions::kMaxFps, defaults.fps,
                   "videoFps", this);
    _from = spinBox(first, last, first, "videoFrom", this);
    _to = spinBox(first, last, last, "videoTo", this);
    _stepSecs = new QDoubleSpinBox(this);
    _stepSecs->setObjectName(QStringLiteral("videoStepSecs"));
    _stepSecs->setRange(0.01, headless::HistoryVideoOptions::kMaxStepSecs);
    _stepSecs->setValue(1.0);
    _stepSecs->setSuffix(tr(" s"));
    _error = new QLabel(this);
    _error->setObjectName(QStringLiteral("videoError"));
    _error->setWordWrap(true);
    _error->setStyleSheet(QStringLiteral("color: #b00020"));

    auto* form = new QFormLayout;
    form->addRow(tr("Source"), _source);
    form->addRow(tr("Recording"), fileRow(_recording, this, [this] {
                     return QFileDialog::getOpenFileName(this, tr("Recording to export"), QString(),
                                                         tr("Recordings (*.nbrec);;All files (*)"));
                 }));
    form->addRow(tr("From step"), _from);
    form->addRow(tr("To step"), _to);
    form->addRow(tr("Each step"), _stepSecs);
    form->addRow(tr("Video file"), fileRow(_path, this, [this] {
                     return QFileDialog::getSaveFileName(this, tr("Video file"), _path->text(),
                                                         tr("Videos (*.mp4 *.webm)"));
                 }));
    form->addRow(tr("Width"), _width);
    form->addRow(tr("Height"), _height);
    form->addRow(tr("Frames per second"), _fps);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &VideoExportDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &VideoExportDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(_error);
    layout->addWidget(buttons);
    connect(_source, &QComboBox::currentIndexChanged, this, &VideoExportDialog::sourceChanged);
    sourceChanged();
}

VideoExportSettings VideoExportDialog::settings() const {
    VideoExportSettings s;
    s.source = _source->currentIndex() == 1 ? VideoExportSettings::Source::Recording
                                            : VideoExportSettings::Source::Timeline;
    s.recordingPath = _recording->text();
    s.video.path = _path->text().toStdString();
    s.video.widthPx = _width->value();
    s.video.heightPx = _height->value();
    s.video.fps = _fps->value();
    s.fromPosition = std::size_t(_from->value());
    s.toPosition = std::size_t(_to->value());
    s.stepSecs = _stepSecs->value();
    return s;
}

void VideoExportDialog::accept() {
    const VideoExportSettings s = settings();
    std::string error;
    bool ok = false;
    if (s.source == VideoExportSettings::Source::Timeline) {
        headless::HistoryVideoOptions options;
        options.video = s.video;
        options.fromPosition = s.fromPosition;
        options.toPosition = s.toPosition;
        options.stepSecs = s.stepSecs;
        ok = headless::checkHistoryVideo(options, _history, error);
    } else if (std::error_code e;
               !std::filesystem::is_regular_file(s.recordingPath.toStdString(), e)) {
        error = "no recording at '" + s.recordingPath.toStdString() + "'";
    } else {
        ok = s.video.validate(error);
    }
    if (!ok) {
        _error->setText(QString::fromStdString(error));
        return;
    }
    _error->clear();
    QDialog::accept();
}

void VideoExportDialog::sourceChanged() {
    const bool timeline = _source->currentIndex() == 0;
    _recording->setEnabled(!timeline);
    _from->setEnabled(timeline);
    _to->setEnabled(timeline);
    _stepSecs->setEnabled(timeline);
}

}  // namespace nb::viewer::ui
