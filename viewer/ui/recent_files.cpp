#include "viewer/ui/recent_files.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>

namespace nb::viewer::ui {

namespace {

QString normalized(const QString& path) {
    return QDir::cleanPath(QFileInfo(path).absoluteFilePath());
}

}  // namespace

void RecentFiles::add(const QString& path) {
    const QString file = normalized(path);
    _paths.removeAll(file);
    _paths.prepend(file);
    while (_paths.size() > _capacity) {
        _paths.removeLast();
    }
    _lastFolder = QFileInfo(file).absolutePath();
}

bool RecentFiles::remove(const QString& path) {
    return _paths.removeAll(normalized(path)) > 0;
}

void RecentFiles::read(const QSettings& settings) {
    _paths.clear();
    for (const QString& path : settings.value(QStringLiteral("files/recent")).toStringList()) {
        if (!path.isEmpty() && !_paths.contains(path) && _paths.size() < _capacity) {
            _paths.append(path);
        }
    }
    _lastFolder = settings.value(QStringLiteral("files/lastFolder")).toString();
}

void RecentFiles::write(QSettings& settings) const {
    settings.setValue(QStringLiteral("files/recent"), _paths);
    settings.setValue(QStringLiteral("files/lastFolder"), _lastFolder);
}

}  // namespace nb::viewer::ui
