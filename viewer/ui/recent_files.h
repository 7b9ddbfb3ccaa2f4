#pragma once

#include <QString>
#include <QStringList>

class QSettings;

namespace nb::viewer::ui {

/// The files opened or saved last, newest first, at most `capacity` of them, each once
/// (compared as absolute, cleaned paths). Kept in the settings under "files/recent"; the
/// folder of the newest is the file dialogs' starting folder ("files/lastFolder").
class RecentFiles {
public:
    explicit RecentFiles(int capacity = 10) : _capacity(capacity) {}

    /// Puts `path` first (moving it up when it is already listed), dropping the oldest
    /// beyond the capacity.
    void add(const QString& path);
    /// Removes `path`; returns whether it was listed.
    bool remove(const QString& path);
    const QStringList& paths() const { return _paths; }
    /// The folder of the newest file, or empty.
    QString lastFolder() const { return _lastFolder; }

    void read(const QSettings& settings);
    void write(QSettings& settings) const;

private:
    int _capacity;
    QStringList _paths;
    QString _lastFolder;
};

}  // namespace nb::viewer::ui
