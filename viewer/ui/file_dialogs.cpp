#include "viewer/ui/file_dialogs.h"

#include <QFileDialog>
#include <QMessageBox>
#include <QStringList>

namespace nb::viewer::ui {

FileDialogs defaultFileDialogs() {
    FileDialogs dialogs;
    dialogs.open = [](QWidget* parent, const QString& caption, const QString& folder,
                      const QString& filter) {
        return QFileDialog::getOpenFileName(parent, caption, folder, filter);
    };
    dialogs.save = [](QWidget* parent, const QString& caption, const QString& folder,
                      const QString& filter) {
        return QFileDialog::getSaveFileName(parent, caption, folder, filter);
    };
    dialogs.error = [](QWidget* parent, const QString& title, const QString& text) {
        // Non-modal: the viewer keeps serving its clients while the box shows.
        auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, parent);
        box->setObjectName(QStringLiteral("fileErrorBox"));
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->setModal(false);
        box->show();
    };
    return dialogs;
}

QString nameFilter(const QString& title, const std::vector<std::string>& extensions) {
    const QString any = QObject::tr("All files (*)");
    if (extensions.empty()) {
        return any;
    }
    QStringList patterns;
    for (const std::string& extension : extensions) {
        patterns << QStringLiteral("*") + QString::fromStdString(extension);
    }
    return QStringLiteral("%1 (%2);;%3").arg(title, patterns.join(u' '), any);
}

}  // namespace nb::viewer::ui
