// The office archive in the GUI (File > Office archive): "Push to office archive…" sends the
// local archive's new sessions on a worker thread (app/archive/office_sync_runner.h) with a
// progress dialog, then shows what was sent or why not; "Open office archive…" shows the
// archive browser over the office archive, opened read-only. The server comes from the
// settings (Settings > Archive: host, port, database, user; the password from ~/.pgpass).
#pragma once

#include <QObject>
#include <QPointer>
#include <QString>

#include <functional>
#include <memory>

#include "app/archive/archive_sync.h"

class QAction;
class QMenu;
class QProgressDialog;
class QWidget;

namespace nf::archive {
class Archive;
class OfficeSyncRunner;
}  // namespace nf::archive
namespace nf::op {
class AppSettings;
}

namespace nf::ui {

class ArchiveBrowser;

class OfficeMenu : public QObject {
    Q_OBJECT
public:
    OfficeMenu(op::AppSettings& settings, QWidget* window);
    ~OfficeMenu() override;

    QMenu* menu() const { return menu_; }
    QAction* pushAction() const { return push_; }
    QAction* openAction() const { return open_; }
    void retranslate();

    /// How the result is told (title, text, success); the default shows a QMessageBox. Tests replace it.
    using Notice = std::function<void(const QString& title, const QString& text, bool ok)>;
    void setNotice(Notice notice) { notice_ = std::move(notice); }
    bool pushRunning() const;
    /// The window of the last "Open office archive…" (nullptr when none is open).
    QWidget* officeWindow() const { return officeWindow_; }
    ArchiveBrowser* officeBrowser() const { return officeBrowser_; }

    void push();
    void openOffice();

private:
    /// The settings' office URI, or "" after telling why there is none.
    QString officeUri();
    QString summary(const archive::SyncCounts& c) const;

    op::AppSettings& settings_;
    QWidget* window_;
    QMenu* menu_ = nullptr;
    QAction *push_ = nullptr, *open_ = nullptr;
    Notice notice_;
    std::unique_ptr<archive::OfficeSyncRunner> runner_;
    QPointer<QProgressDialog> progress_;
    std::unique_ptr<archive::Archive> officeArchive_;  ///< what the office window shows
    QPointer<QWidget> officeWindow_;
    QPointer<ArchiveBrowser> officeBrowser_;
};

}  // namespace nf::ui
