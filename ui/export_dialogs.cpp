#include "ui/export_dialogs.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>

#include <memory>
#include <vector>

#include "app/settings/app_settings.h"
#include "app/station/reprocess.h"
#include "app/report/report.h"

namespace nf::ui {
namespace {

// tr() for these free functions, under one context for the translators.
class ExportText {
    Q_DECLARE_TR_FUNCTIONS(nf::ui::ExportDialogs)
};

// The operator's settings store (the one op::AppSettings uses).
std::unique_ptr<QSettings> operatorSettings() {
    return std::make_unique<QSettings>(QString::fromLatin1(op::AppSettings::kOrganization),
                                       QString::fromLatin1(op::AppSettings::kApplication));
}

bool oneSessionOnly(ExportKind kind) {
    return kind == ExportKind::Json || kind == ExportKind::SamplesCsv || kind == ExportKind::Recording;
}

QString suffixOf(ExportKind kind) {
    switch (kind) {
    case ExportKind::Pdf: return QStringLiteral("pdf");
    case ExportKind::SessionsCsv:
    case ExportKind::SamplesCsv: return QStringLiteral("csv");
    case ExportKind::Json: return QStringLiteral("json");
    case ExportKind::Recording: break;
    }
    return QStringLiteral("nfr");
}

QString filterOf(ExportKind kind) {
    switch (kind) {
    case ExportKind::Pdf: return ExportText::tr("PDF report (*.pdf)");
    case ExportKind::SessionsCsv: return ExportText::tr("Sessions as CSV (*.csv)");
    case ExportKind::Json: return ExportText::tr("Session as JSON (*.json)");
    case ExportKind::SamplesCsv: return ExportText::tr("Raw samples as CSV (*.csv)");
    case ExportKind::Recording: break;
    }
    return ExportText::tr("Raw recording (*.nfr)");
}

QString titleOf(ExportKind kind) {
    switch (kind) {
    case ExportKind::Pdf: return ExportText::tr("Export PDF report");
    case ExportKind::SessionsCsv: return ExportText::tr("Export sessions as CSV");
    case ExportKind::Json: return ExportText::tr("Export session as JSON");
    case ExportKind::SamplesCsv: return ExportText::tr("Export raw samples as CSV");
    case ExportKind::Recording: break;
    }
    return ExportText::tr("Export raw recording");
}

QString askPath(QWidget* parent, ExportKind kind, const QList<qint64>& ids) {
    QFileDialog dialog(parent, titleOf(kind), lastExportFolder(), filterOf(kind));
    dialog.setObjectName(QStringLiteral("exportFileDialog"));
    dialog.setAcceptMode(QFileDialog::AcceptSave);
    dialog.setFileMode(QFileDialog::AnyFile);
    dialog.setDefaultSuffix(suffixOf(kind));  // "report" becomes "report.pdf"
    dialog.selectFile(suggestedExportName(kind, ids));
    if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return {};
    return dialog.selectedFiles().first();
}

}  // namespace

QString lastExportFolder() {
    const QString folder = operatorSettings()->value(QLatin1String(kLastExportFolderKey)).toString();
    if (!folder.isEmpty() && QFileInfo(folder).isDir()) return folder;
    return QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
}

void rememberExportFolder(const QString& filePath) {
    operatorSettings()->setValue(QLatin1String(kLastExportFolderKey), QFileInfo(filePath).absolutePath());
}

QString suggestedExportName(ExportKind kind, const QList<qint64>& ids) {
    QString stem;
    if (kind == ExportKind::SamplesCsv && ids.size() == 1) stem = QStringLiteral("session-%1-samples").arg(ids.first());
    else if (ids.size() == 1) stem = QStringLiteral("session-%1").arg(ids.first());
    else stem = QStringLiteral("sessions-%1").arg(ids.size());
    return stem + QLatin1Char('.') + suffixOf(kind);
}

QString exportProblem(ExportKind kind, const QList<qint64>& ids) {
    if (ids.isEmpty()) return ExportText::tr("Select the sessions to export first.");
    if (oneSessionOnly(kind) && ids.size() != 1)
        return ExportText::tr("This export takes one session, but %n are selected.", nullptr,
                              static_cast<int>(ids.size()));
    return {};
}

QString writeExport(archive::Archive& archive, const QList<qint64>& ids, ExportKind kind, const QString& path) {
    if (QString e = exportProblem(kind, ids); !e.isEmpty()) return e;
    if (path.isEmpty()) return ExportText::tr("No file name given.");
    if (kind == ExportKind::Recording) return archive.exportRecording(ids.first(), path);
    if (kind == ExportKind::SamplesCsv) {
        std::vector<Sample> samples;
        if (QString e = archive.readSamples(ids.first(), samples); !e.isEmpty()) return e;
        return report::writeFile(path, report::samplesCsv(samples));
    }
    QList<report::ReportSession> sessions;
    for (qint64 id : ids) {
        report::ReportSession rs;
        // Plots only for the PDF; a session whose plots cannot be made is reported without.
        if (QString e = op::loadReportSession(archive, id, kind == ExportKind::Pdf, rs); !e.isEmpty()) return e;
        sessions << rs;
    }
    switch (kind) {
    case ExportKind::Pdf: return report::writePdf(path, sessions);
    case ExportKind::SessionsCsv: return report::writeFile(path, report::sessionsCsv(sessions));
    case ExportKind::Json: return report::writeFile(path, report::sessionJson(sessions.first()));
    default: break;
    }
    return {};
}

QString exportSessions(QWidget* parent, archive::Archive& archive, const QList<qint64>& ids, ExportKind kind,
                       QString path) {
    if (QString e = exportProblem(kind, ids); !e.isEmpty()) {
        QMessageBox::information(parent, titleOf(kind), e);
        return {};
    }
    if (path.isEmpty()) path = askPath(parent, kind, ids);
    if (path.isEmpty()) return {};  // cancelled
    QString error;
    {
        // A PDF of many long sessions takes a moment: show that the program is busy.
        QGuiApplication::setOverrideCursor(Qt::WaitCursor);
        error = writeExport(archive, ids, kind, path);
        QGuiApplication::restoreOverrideCursor();
    }
    if (!error.isEmpty()) {
        QMessageBox::warning(parent, ExportText::tr("Export failed"), error);
        return {};
    }
    rememberExportFolder(path);
    return path;
}

}  // namespace nf::ui
