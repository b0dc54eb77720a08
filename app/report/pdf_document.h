// What every PDF of the program shares: the fonts of its text document (Latin first, then
// CJK for Chinese names and the zh_CN reports) and the printing to a file in one checked step.
#pragma once

#include <QPageLayout>
#include <QString>

class QTextDocument;

namespace nf::report {

/// The default font of `doc`: the installed families that cover Latin and Chinese.
void setReportFonts(QTextDocument& doc);

/// Print `doc` on A4 at 150 dpi to `path` (rendered in memory, then written atomically).
/// "" or an error naming the file.
[[nodiscard]] QString printPdf(QTextDocument& doc, const QString& title, const QString& path,
                               QPageLayout::Orientation orientation = QPageLayout::Portrait);

}  // namespace nf::report
