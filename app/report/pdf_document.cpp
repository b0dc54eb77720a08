#include "app/report/pdf_document.h"

#include <QBuffer>
#include <QFontDatabase>
#include <QPdfWriter>
#include <QTextDocument>

#include "app/report/report.h"

namespace nf::report {

void setReportFonts(QTextDocument& doc) {
    // A Latin font first, then one with CJK glyphs for Chinese names and the zh_CN report.
    // Latin text set in the CJK font alone lost its digits in the PDF's text layer (pdftotext
    // read "30°30'00.0"N" as "° ' . "N"): the page showed them, a search or a copy did not.
    const QStringList installed = QFontDatabase::families();
    QStringList families;
    for (const char* f : {"DejaVu Sans", "Liberation Sans", "Noto Sans", "Noto Sans CJK SC", "Noto Sans SC",
                          "WenQuanYi Micro Hei", "Droid Sans Fallback"})
        if (installed.contains(QString::fromLatin1(f))) families << QString::fromLatin1(f);
    if (!families.isEmpty()) {
        QFont font(families.front(), 10);
        font.setFamilies(families);
        doc.setDefaultFont(font);
    }
}

QString printPdf(QTextDocument& doc, const QString& title, const QString& path, QPageLayout::Orientation orientation) {
    // Rendered in memory and written in one checked step: QPdfWriter on the file itself would
    // leave a partial PDF on a full disk without saying so.
    QBuffer pdf;
    pdf.open(QIODevice::WriteOnly);
    {
        QPdfWriter writer(&pdf);
        writer.setPageSize(QPageSize(QPageSize::A4));
        writer.setPageOrientation(orientation);
        writer.setResolution(150);
        writer.setTitle(title);
        writer.setCreator(QStringLiteral("northfinder"));
        doc.print(&writer);  // paginates
    }
    if (pdf.data().isEmpty()) return QStringLiteral("cannot write %1: the PDF could not be rendered").arg(path);
    return writeFile(path, pdf.data());
}

}  // namespace nf::report
