// The orientation report PDF: it is produced, and its text (pdftotext) holds the figures of
// the job's reduction: Δ before/after, their difference and the mean applied, the oriented
// line's α_t ± σ and back azimuth, each check's figure and limit with its verdict, the runs'
// decisions. With the zh_CN catalogue installed its headings come out in Chinese.
#include <gtest/gtest.h>

#include <QGuiApplication>
#include <QProcess>
#include <QTemporaryDir>

#include "app/report/orientation_report.h"
#include "app/settings/translation_loader.h"
#include "survey/project_units.h"
#include "survey/reduction.h"
#include "survey_sample_job.h"

namespace nf::report {
namespace {

using test::deg;
using test::sec;

QGuiApplication& app() {
    static int argc = 1;
    static char name[] = "nf-orientation-report-test";
    static char* argv[] = {name, nullptr};
    static QGuiApplication a(argc, argv);
    return a;
}

// A 3-2-3 job with hand-made runs: Δ = (α₀ + γ₀) − T₀ − β₀ with α₀ = 60°, γ₀ = 0.4°, β₀ = 40.4°:
// T₀ = 20° − 30″ before (Δ = 30″) and 20° − 36″ after (Δ = 36″); one more run after, rejected.
survey::Job reportJob() {
    survey::Job job = test::sampleJob(60.0, 3.0, 0.4, 0.5);
    job.name = "Tunnel A";
    job.instrument = "NF-1 sn 7";
    const double t0 = 20.0 - 30.0 / 3600.0, t1 = 20.0 - 36.0 / 3600.0;
    for (int i = 0; i < 3; ++i)
        test::addOrFail(job, test::sampleRun("K1-K2", survey::RunGroup::Before, deg(t0), sec(4.0), deg(40.4)));
    for (int i = 0; i < 2; ++i)
        test::addOrFail(job, test::sampleRun("P1-P2", survey::RunGroup::Middle, deg(100.0), sec(4.0), deg(45.0)));
    for (int i = 0; i < 3; ++i)
        test::addOrFail(job, test::sampleRun("K1-K2", survey::RunGroup::After, deg(t1), sec(4.0), deg(40.4)));
    survey::Run odd = test::sampleRun("K1-K2", survey::RunGroup::After, deg(t1 + 0.1), sec(4.0), deg(40.4));
    odd.rejected = true;
    odd.reason = "bumped tripod";
    test::addOrFail(job, odd);
    return job;
}

QString pdfText(const QString& pdf) {
    QProcess text;
    text.start("pdftotext", {"-layout", pdf, "-"});
    EXPECT_TRUE(text.waitForFinished(30000));
    // NFKC: the font's ligatures ("ﬀ") come out of the text layer as one character.
    return QString::fromUtf8(text.readAllStandardOutput()).normalized(QString::NormalizationForm_KC);
}

TEST(OrientationReport, ThePdfHoldsTheFiguresOfTheReduction) {
    app();
    ASSERT_TRUE(op::applyLanguage("en"));
    const survey::Job job = reportJob();
    survey::JobReduction red;
    ASSERT_EQ(survey::reduce(job, red), "");
    // The hand-worked values: Δ before 30″, after 36″, drift +6″, mean 33″; α_t of P1-P2 =
    // T + Δ̄ + β − γ = 100° + 33″ + 45° − 0.5° = 144.5° + 33″ = 144°30'33.00".
    ASSERT_NEAR(red.constant.applied.value_rad, sec(33.0), sec(1e-6));
    QTemporaryDir dir;
    const QString pdf = dir.filePath("o.pdf");
    ASSERT_EQ(writeOrientationPdf(pdf, job, red), "");
    const QString text = pdfText(pdf);
    for (const char* expected : {"Gyro orientation results",
                                 "Tunnel A",
                                 "NF-1 sn 7",
                                 "3-2-3",
                                 "15″ class",
                                 "degrees, minutes, seconds",
                                 "Δ before",
                                 "+30.0″",
                                 "Δ after",
                                 "+36.0″",
                                 "Difference after − before",
                                 "+6.0″",
                                 "Mean Δ applied",
                                 "+33.0″",
                                 "144°30'33.00\"",
                                 "324°30'33.00\"",
                                 "Back azimuth",
                                 "Tolerance checks",
                                 "Constant drift before/after",
                                 "40.0″",
                                 "pass",
                                 "rejected: bumped tripod",
                                 "2026-12-17 10:00:00",
                                 "accepted",
                                 "60°00'00.00\"",
                                 "Known edge"})
        EXPECT_TRUE(text.contains(QString::fromUtf8(expected).normalized(QString::NormalizationForm_KC)))
            << "missing \"" << expected << "\" in:\n"
            << text.toStdString();
    // A path that cannot be written is named.
    EXPECT_TRUE(writeOrientationPdf(dir.filePath("no/such/dir/o.pdf"), job, red).contains("no/such/dir"));
}

TEST(OrientationReport, ChecksThatFailAreMarked) {
    app();
    ASSERT_TRUE(op::applyLanguage("en"));
    survey::Job job = reportJob();
    job.tolerancePreset = survey::TolerancePreset::Custom;
    job.customLimits = {sec(10.0), sec(10.0), sec(5.0), sec(20.0)};  // the 6″ drift breaks 5″
    survey::JobReduction red;
    ASSERT_EQ(survey::reduce(job, red), "");
    const QString html = orientationReportHtml(job, red);
    EXPECT_TRUE(html.contains("FAIL"));
    EXPECT_TRUE(html.contains("5.0″"));
    EXPECT_TRUE(html.contains("the project's own limits") || html.contains("the project&#39;s own limits"));
}

TEST(OrientationReport, InChineseTheHeadingsAreChinese) {
    app();
    ASSERT_TRUE(op::applyLanguage("zh_CN"));
    const survey::Job job = reportJob();
    survey::JobReduction red;
    ASSERT_EQ(survey::reduce(job, red), "");
    const QString html = orientationReportHtml(job, red);
    for (const char* heading : {"陀螺定向成果表", "已知边与仪器常数", "定向边", "限差检核", "采用的平均 Δ"})
        EXPECT_TRUE(html.contains(QString::fromUtf8(heading))) << heading;
    QTemporaryDir dir;
    const QString pdf = dir.filePath("zh.pdf");
    ASSERT_EQ(writeOrientationPdf(pdf, job, red), "");
    const QString text = pdfText(pdf);
    EXPECT_TRUE(text.contains(QString::fromUtf8("限差检核"))) << text.toStdString();
    EXPECT_TRUE(text.contains("144°30'33.00\""));  // figures stay as they are
    EXPECT_FALSE(text.contains("Tolerance checks"));
    ASSERT_TRUE(op::applyLanguage("en"));
}

}  // namespace
}  // namespace nf::report
