#include "ui/office_menu.h"

#include <QAction>
#include <QMenu>
#include <QMessageBox>
#include <QProgressDialog>
#include <QVBoxLayout>
#include <QWidget>

#include "app/archive/archive.h"
#include "app/archive/office_sync_runner.h"
#include "app/archive/office_uri.h"
#include "app/settings/app_settings.h"
#include "ui/archive_browser.h"

namespace nf::ui {

OfficeMenu::OfficeMenu(op::AppSettings& settings, QWidget* window)
    : QObject(window), settings_(settings), window_(window), runner_(std::make_unique<archive::OfficeSyncRunner>()) {
    menu_ = new QMenu(window);
    menu_->setObjectName(QStringLiteral("officeMenu"));
    push_ = menu_->addAction(QString(), this, &OfficeMenu::push);
    push_->setObjectName(QStringLiteral("officePush"));
    open_ = menu_->addAction(QString(), this, &OfficeMenu::openOffice);
    open_->setObjectName(QStringLiteral("officeOpen"));
    notice_ = [this](const QString& title, const QString& text, bool ok) {
        if (ok) QMessageBox::information(window_, title, text);
        else QMessageBox::warning(window_, title, text);
    };
    connect(runner_.get(), &archive::OfficeSyncRunner::progress, this, [this](const QString& line) {
        if (progress_) progress_->setLabelText(line);
    });
    connect(runner_.get(), &archive::OfficeSyncRunner::finished, this,
            [this](const QString& error, const archive::SyncCounts& counts) {
                if (progress_) progress_->close();
                delete progress_;
                push_->setEnabled(true);
                if (error.isEmpty()) notice_(tr("Push to office archive"), summary(counts), true);
                else
                    notice_(tr("Push to office archive"),
                            tr("The push stopped: %1\n\nSent before that: %2").arg(error, summary(counts)), false);
            });
    retranslate();
}

OfficeMenu::~OfficeMenu() {
    delete officeWindow_;  // before the archive its browser shows
}

void OfficeMenu::retranslate() {
    menu_->setTitle(tr("&Office archive"));
    push_->setText(tr("&Push to office archive…"));
    push_->setToolTip(
        tr("Send the sessions, results and jobs the office archive lacks (the server of "
           "Settings > Archive; the password from ~/.pgpass)"));
    open_->setText(tr("&Open office archive…"));
    open_->setToolTip(tr("Browse the office archive, read-only"));
}

bool OfficeMenu::pushRunning() const { return runner_->isRunning(); }

QString OfficeMenu::officeUri() {
    const archive::OfficeConnection c = settings_.officeConnection();
    if (QString e = archive::validateOfficeConnection(c); !e.isEmpty()) {
        notice_(tr("Office archive"),
                tr("No office archive is set up (%1). Enter its server in Settings > Archive.").arg(e), false);
        return {};
    }
    return archive::formatOfficeUri(c);
}

QString OfficeMenu::summary(const archive::SyncCounts& c) const {
    return tr("%1 sessions (%2 samples), %3 results and %4 jobs sent; %5 sessions were there already; %6 still "
              "running, not sent.")
        .arg(c.sessions)
        .arg(c.samples)
        .arg(c.results)
        .arg(c.jobs)
        .arg(c.alreadyThere)
        .arg(c.stillRunning);
}

void OfficeMenu::push() {
    if (runner_->isRunning()) return;
    const QString uri = officeUri();
    if (uri.isEmpty()) return;
    progress_ = new QProgressDialog(tr("Connecting to %1…").arg(uri), QString(), 0, 0, window_);
    progress_->setObjectName(QStringLiteral("officePushProgress"));
    progress_->setWindowTitle(tr("Push to office archive"));
    progress_->setCancelButton(nullptr);  // each session is one transaction: nothing to undo mid-way
    progress_->setMinimumDuration(0);
    progress_->show();
    push_->setEnabled(false);
    runner_->startPush(settings_.archivePath(), uri);
}

void OfficeMenu::openOffice() {
    const QString uri = officeUri();
    if (uri.isEmpty()) return;
    auto office = std::make_unique<archive::Archive>();
    archive::OpenOptions readOnly;
    readOnly.readOnly = true;
    if (QString e = office->open(uri, readOnly); !e.isEmpty()) {
        notice_(tr("Office archive"), e, false);
        return;
    }
    delete officeWindow_;  // the browser before the archive it shows
    officeArchive_ = std::move(office);
    auto* window = new QWidget(window_, Qt::Window);
    window->setObjectName(QStringLiteral("officeWindow"));
    window->setAttribute(Qt::WA_DeleteOnClose);
    window->setWindowTitle(tr("Office archive — %1 (read-only)").arg(uri));
    auto* layout = new QVBoxLayout(window);
    officeBrowser_ = new ArchiveBrowser(officeArchive_.get(), window);
    officeBrowser_->setReadOnly(true);  // no reprocess, no delete on the office's records
    layout->addWidget(officeBrowser_);
    window->resize(1100, 650);
    window->show();
    officeWindow_ = window;
}

}  // namespace nf::ui
