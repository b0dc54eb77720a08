// The PDF report is written in the UI language: with the zh_CN catalogue installed
// (nf::op::applyLanguage) its headings and row labels come out in Chinese, and the text
// extracted from the PDF (pdftotext) shows them, i.e. the CJK font carries the glyphs; back in
// English the same report reads in English again.
#include <gtest/gtest.h>

#include <QDateTime>
#include <QGuiApplication>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <cmath>
#include <utility>

#include "app/settings/translation_loader.h"
#include "app/report/report.h"
#include "core/constants.h"
#include "ts_audit.h"

namespace {

using nf::report::ReportSession;

QGuiApplication& app() {
    static int argc = 1;
    static char name[] = "nf-report-translation-test";
    static char* argv[] = {name, nullptr};
    static QGuiApplication a(argc, argv);
    return a;
}

ReportSession session(qint64 id, double azimuthDeg) {
    ReportSession r;
    r.session.id = id;
    r.session.uuid = "u" + QString::number(id);
    r.session.createdUtc = QDateTime(QDate(2026, 12, 13), QTime(10, 0), Qt::UTC);
    r.session.state = nf::archive::SessionState::Done;
    r.session.siteName = QStringLiteral("测站七");
    r.session.latitude_rad = 30.5 * nf::kDegToRad;
    r.session.plan.duration_s = 600;
    r.session.plan.tableRate_rad_s = 10 * nf::kDegToRad;
    r.session.plan.reversal = true;
    nf::archive::ResultRecord res;
    res.id = id * 10;
    res.azimuth_rad = azimuthDeg * nf::kDegToRad;
    res.sigma_rad = 19.0 * nf::kArcsecToRad;
    res.earthRateRatio = 1.0002;
    res.compensated = true;
    r.results << res;
    for (int i = 1; i <= 30; ++i) r.convergence.push_back({i * 10.0, res.azimuth_rad + 0.01 / i, 0.02 / std::sqrt(i)});
    return r;
}

// The Noto CJK font draws some ideographs with the same glyph as a radical, and the PDF's
// text layer then names the radical: the Kangxi radical U+2F45 for 方 or the ligature U+FB01 for
// "fi" (NFKC undoes those), and radicals of the CJK Radicals Supplement such as U+2EC6 for 角,
// which have no decomposition (their equivalents, from Unicode's EquivalentUnifiedIdeograph.txt).
// The text as a reader sees it on the page.
QString asRead(QString s) {
    s = s.normalized(QString::NormalizationForm_KC);
    static const std::pair<char16_t, char16_t> equivalent[] = {
        {0x2EC4, 0x897F}, {0x2EC5, 0x89C1}, {0x2EC6, 0x89D2}, {0x2EC9, 0x8D1D}, {0x2ECB, 0x8F66},
        {0x2ED3, 0x957F}, {0x2ED4, 0x95E8}, {0x2EDA, 0x9875}, {0x2EDB, 0x98CE}, {0x2EDC, 0x98DE},
        {0x2EDD, 0x98DF}, {0x2EE2, 0x9A6C}, {0x2EE9, 0x9EC4}, {0x2EEC, 0x9F50}, {0x2EEE, 0x9F7F},
    };
    for (const auto& [radical, ideograph] : equivalent) s.replace(QChar(radical), QChar(ideograph));
    return s;
}

// The text of a PDF report of two sessions written in `language`.
QString reportText(const QString& language) {
    app();
    QString error;
    EXPECT_TRUE(nf::op::applyLanguage(language, &error)) << error.toStdString();
    QTemporaryDir dir;
    const QString pdf = dir.filePath("report.pdf");
    EXPECT_EQ(nf::report::writePdf(pdf, {session(1, 226.537), session(2, 226.5412)}), QString());
    QProcess text;
    text.start("pdftotext", {"-enc", "UTF-8", pdf, "-"});
    if (!text.waitForFinished(10000) || text.exitCode() != 0) {
        ADD_FAILURE() << "pdftotext failed (poppler-utils installed?): " << text.readAllStandardError().toStdString();
        return {};
    }
    return asRead(QString::fromUtf8(text.readAllStandardOutput()));
}

QString zh(const char* source) {
    return nf::test::tsTranslation(QStringLiteral(NF_TS_DIR "/northfinder_zh_CN.ts"), "nf::report::Pdf", source);
}

TEST(ReportTranslation, ZhCnReportHasChineseHeadingsAndLabels) {
    const QString body = reportText("zh_CN");
    // The catalogue's own words for the title and labels (read from the .ts, not written here);
    // 方位角 is the field's term for azimuth, which the catalogue must use.
    ASSERT_EQ(zh("Azimuth"), QStringLiteral("方位角"));
    for (const char* source : {"North-finding report", "Azimuth", "Repeatability", "Latitude", "Earth-rate ratio"}) {
        const QString t = zh(source);
        ASSERT_FALSE(t.isEmpty()) << source << " has no translation";
        // pdftotext may break a line inside a phrase; compare without white space.
        QString flat = body;
        flat.remove(QRegularExpression("\\s"));
        QString want = t;
        want.remove(QRegularExpression("\\s"));
        EXPECT_TRUE(flat.contains(want)) << source << " -> " << t.toStdString() << " missing in:\n"
                                         << body.left(1500).toStdString();
    }
    EXPECT_FALSE(body.contains("North-finding report"));
    EXPECT_FALSE(body.contains("Repeatability"));
    EXPECT_TRUE(body.contains("226.53700"));  // numbers are unchanged
    EXPECT_TRUE(body.contains(QStringLiteral("测站七")));
}

TEST(ReportTranslation, BackInEnglishTheReportIsEnglish) {
    reportText("zh_CN");
    const QString body = reportText("en");
    EXPECT_TRUE(body.contains("North-finding report")) << body.left(1500).toStdString();
    EXPECT_TRUE(body.contains("Azimuth"));
    EXPECT_FALSE(body.contains(QStringLiteral("方位角")));
}

}  // namespace
