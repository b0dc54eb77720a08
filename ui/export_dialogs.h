// Exports of archived sessions from the GUI: ask for a file (a save dialog that opens in the
// folder of the last export, remembered in QSettings "export/lastFolder"), write it through
// nf_report or the archive, and report an error in a message box. "Choose a path" and
// "write" are separate so that tests (and batch callers) can write without a dialog.
#pragma once

#include <QList>
#include <QString>

#include "app/archive/archive.h"

class QWidget;

namespace nf::ui {

enum class ExportKind {
    Pdf,          ///< PDF report: one session, or a selection with a repeatability table
    SessionsCsv,  ///< one row per session with its latest result
    Json,         ///< one session with all its results
    SamplesCsv,   ///< the raw samples of one session
    Recording,    ///< the raw recording of one session as .nfr
};

/// The QSettings key of the last export folder.
inline constexpr const char* kLastExportFolderKey = "export/lastFolder";

/// The folder the save dialog opens in: the last export's, else the user's documents.
QString lastExportFolder();
/// Remember the folder of `filePath` for the next export.
void rememberExportFolder(const QString& filePath);

/// The file name the dialog proposes (e.g. "session-12.pdf", "sessions-3.csv").
QString suggestedExportName(ExportKind kind, const QList<qint64>& ids);
/// "" or why `ids` cannot be exported as `kind` (none selected; several for a one-session kind).
[[nodiscard]] QString exportProblem(ExportKind kind, const QList<qint64>& ids);

/// Write the export to `path` without asking. "" or an error naming the file or session.
/// A PDF is made with its plots recomputed from the raw samples.
[[nodiscard]] QString writeExport(archive::Archive& archive, const QList<qint64>& ids, ExportKind kind,
                                  const QString& path);

/// Ask for the file (unless `path` is given), write it, show any error in a message box.
/// Returns the path written, or "" when cancelled or failed.
QString exportSessions(QWidget* parent, archive::Archive& archive, const QList<qint64>& ids, ExportKind kind,
                       QString path = {});

}  // namespace nf::ui
