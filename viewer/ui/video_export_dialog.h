#pragma once

#include "viewer/video/video_options.h"

#include <QDialog>
#include <QString>

#include <cstddef>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace nb::viewer {
class History;
}

namespace nb::viewer::ui {

/// What File > Export Video... renders: steps of the live timeline, or a whole recording.
struct VideoExportSettings {
    enum class Source { Timeline, Recording };
    Source source = Source::Timeline;
    QString recordingPath;  // Source::Recording
    video::VideoOptions video;
    std::size_t fromPosition = 0;  // Source::Timeline: the steps shown
    std::size_t toPosition = 0;
    double stepSecs = 1.0;  // each step's time on screen
    int samples = 4;        // multisampling of the frames (the window's r_msaa)
};

/// The dialog of File > Export Video...: the source (the timeline, whose range defaults to
/// the whole history, or a recording file), the output file (.mp4 or .webm), its size and
/// frame rate, and for the timeline the first and last step and each step's duration. OK
/// checks every argument (headless::checkHistoryVideo, video::VideoOptions::validate)
/// and says what is wrong in the dialog instead of closing it.
///
/// `history` must outlive the dialog; it is read when the dialog opens and on OK.
class VideoExportDialog : public QDialog {
    Q_OBJECT

public:
    explicit VideoExportDialog(const History& history, QWidget* parent = nullptr);

    /// The settings as the fields say (valid once the dialog was accepted).
    VideoExportSettings settings() const;

    QComboBox* sourceBox() const { return _source; }
    QLineEdit* recordingEdit() const { return _recording; }
    QLineEdit* pathEdit() const { return _path; }
    QSpinBox* widthBox() const { return _width; }
    QSpinBox* heightBox() const { return _height; }
    QSpinBox* fpsBox() const { return _fps; }
    QSpinBox* fromBox() const { return _from; }
    QSpinBox* toBox() const { return _to; }
    QDoubleSpinBox* stepSecsBox() const { return _stepSecs; }
    /// Why OK was refused; empty while nothing was refused.
    QLabel* errorLabel() const { return _error; }

    void accept() override;

private:
    void sourceChanged();

    const History& _history;
    QComboBox* _source = nullptr;
    QLineEdit* _recording = nullptr;
    QLineEdit* _path = nullptr;
    QSpinBox* _width = nullptr;
    QSpinBox* _height = nullptr;
    QSpinBox* _fps = nullptr;
    QSpinBox* _from = nullptr;
    QSpinBox* _to = nullptr;
    QDoubleSpinBox* _stepSecs = nullptr;
    QLabel* _error = nullptr;
};

}  // namespace nb::viewer::ui
