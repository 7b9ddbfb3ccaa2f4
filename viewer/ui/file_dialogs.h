#pragma once

#include <QString>

#include <functional>
#include <string>
#include <vector>

class QWidget;

namespace nb::viewer::ui {

/// How the window asks the user for a file and tells of a failed one: the File menu, drops
/// and the operator panels' file-path widgets all go through it. The defaults are Qt's file
/// dialogs and a message box that does not wait (the text is in the log as well); tests
/// put their own choosers in, since a modal dialog would wait for a user.
struct FileDialogs {
    /// Asks for a file; `filter` is a Qt name filter ("Meshes (*.obj *.off)"). Returns the
    /// path, or empty when the user cancelled.
    using Chooser = std::function<QString(QWidget* parent, const QString& caption,
                                          const QString& folder, const QString& filter)>;
    /// An existing file to read.
    Chooser open;
    /// A file to write (the default dialog asks before it replaces one).
    Chooser save;
    /// Shows `text` to the user without blocking the event loop.
    std::function<void(QWidget* parent, const QString& title, const QString& text)> error;
};

/// QFileDialog's open and save dialogs and a non-modal QMessageBox (object name
/// "fileErrorBox", deleted when closed).
FileDialogs defaultFileDialogs();

/// A Qt name filter for `extensions` (".obj", ".off" → "<title> (*.obj *.off);;All files
/// (*)"); any file for none.
QString nameFilter(const QString& title, const std::vector<std::string>& extensions);

}  // namespace nb::viewer::ui
