// Reports: the exports parse back, CSV quoting follows RFC 4180 with C-locale numbers, and the
// PDF opens (pdftotext) and carries the azimuth text.
#include <gtest/gtest.h>

#include <QFile>
#include <QGuiApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <clocale>
#include <cmath>

#include "app/report/report.h"
#include "core/constants.h"
#include "core/units.h"

namespace nf::report {
namespace {

QGuiApplication& guiApp() {
    static int argc = 1;
    static char name[] = "nf-report-test";
    static char* argv[] = {name, nullptr};
    qputenv("QT_QPA_PLATFORM", "offscreen");
    static QGuiApplication app(argc, argv);
    return app;
}

ReportSession sample(qint64 id, double azimuthDeg, const QString& site = "Hill \"7\", north") {
    ReportSession r;
    r.session.id = id;
    r.session.uuid = "u" + QString::number(id);
    r.session.createdUtc = QDateTime(QDate(2026, 12, 13), QTime(10, 0), Qt::UTC);
    r.session.state = archive::SessionState::Done;
    r.session.siteName = site;
    r.session.latitude_rad = 30.5 * kDegToRad;
    r.session.operatorName = "张三";
    r.session.plan.duration_s = 600;
    r.session.plan.tableRate_rad_s = 10 * kDegToRad;
    archive::ResultRecord res;
    res.id = id * 10;
    res.azimuth_rad = azimuthDeg * kDegToRad;
    res.sigma_rad = 19.0 * kArcsecToRad;
    res.earthRateRatio = 1.0002;
    res.compensated = true;
    res.uncompensatedAzimuth_rad = (azimuthDeg + 0.5) * kDegToRad;
    res.uncompensatedSigma_rad = 19.0 * kArcsecToRad;
    r.results << res;
    for (int i = 1; i <= 60; ++i) {
        r.convergence.push_back({i * 10.0, res.azimuth_rad + 0.01 / i, 0.02 / std::sqrt(i)});
        r.residuals.push_back({i * 10.0, 1e-7 * std::sin(i)});
    }
    return r;
}

TEST(Report, JsonOfOneSessionParsesBack) {
    const QJsonObject o = QJsonDocument::fromJson(sessionJson(sample(3, 226.537))).object();
    EXPECT_EQ(o["format"].toString(), "northfinder-session");
    EXPECT_EQ(o["id"].toInt(), 3);
    EXPECT_EQ(o["operator"].toString(), "张三");
    const QJsonObject r = o["results"].toArray()[0].toObject();
    EXPECT_NEAR(r["azimuth_deg"].toDouble(), 226.537, 1e-9);
    EXPECT_NEAR(r["azimuth_mil6000"].toDouble(), 226.537 / 360.0 * 6000.0, 1e-9);  // the 6000-mil circle
    EXPECT_NEAR(r["sigma_arcsec"].toDouble(), 19.0, 1e-9);
    EXPECT_NEAR(r["uncompensated_azimuth_deg"].toDouble(), 227.037, 1e-9);
}

TEST(Report, SessionsCsvQuotesAndUsesCLocaleNumbers) {
    std::setlocale(LC_ALL, "de_DE.UTF-8");  // where installed, a comma decimal locale must not leak in
    const QByteArray csv = sessionsCsv({sample(1, 226.5), sample(2, 226.25, "plain")});
    const QList<QByteArray> lines = csv.split('\n');
    ASSERT_GE(lines.size(), 3);
    EXPECT_TRUE(lines[0].startsWith("id,created_utc,site,"));
    EXPECT_TRUE(lines[1].contains(",\"Hill \"\"7\"\", north\",")) << lines[1].toStdString();
    EXPECT_TRUE(lines[1].contains(",226.500000000,")) << lines[1].toStdString();
    EXPECT_TRUE(lines[2].contains(",plain,"));
    EXPECT_TRUE(lines[1].endsWith('\r'));  // CRLF line ends
    std::setlocale(LC_ALL, "C");
}

TEST(Report, SamplesCsvHasOneRowPerSample) {
    std::vector<Sample> s(3);
    s[1].sequence = 7;
    s[2].gyro_count = 0xFFFFFFFFu;
    const QList<QByteArray> lines = samplesCsv(s).trimmed().split('\n');
    ASSERT_EQ(lines.size(), 4);
    EXPECT_TRUE(lines[2].startsWith("7,"));
    EXPECT_TRUE(lines[3].contains(",4294967295,"));
}

TEST(Report, RepeatabilityIsCircular) {
    const Repeatability r = repeatability({sample(1, 359.999), sample(2, 0.001), sample(3, 0.003)});
    EXPECT_EQ(r.sessions, 3);
    EXPECT_NEAR(units::radToDeg(units::wrapPi(r.mean_rad)), 0.001, 1e-6);
    EXPECT_NEAR(units::radToDeg(r.spread_rad), 0.004, 1e-9);
    EXPECT_NEAR(units::radToDeg(r.std_rad), 0.002, 1e-9);
}

TEST(Report, PdfOpensAndContainsTheAzimuth) {
    guiApp();
    QTemporaryDir dir;
    const QString pdf = dir.filePath("report.pdf");
    ASSERT_EQ(writePdf(pdf, {sample(1, 226.537), sample(2, 226.5412)}), QString());
    QProcess info;
    info.start("pdfinfo", {pdf});
    ASSERT_TRUE(info.waitForFinished(10000));
    EXPECT_EQ(info.exitCode(), 0) << info.readAllStandardError().toStdString();
    QProcess text;
    text.start("pdftotext", {pdf, "-"});
    ASSERT_TRUE(text.waitForFinished(10000));
    const QString body = QString::fromUtf8(text.readAllStandardOutput());
    EXPECT_TRUE(body.contains("226.53700")) << body.left(2000).toStdString();
    EXPECT_TRUE(body.contains("Repeatability"));
    EXPECT_TRUE(body.contains("Hill"));
    // Chinese names print (the set-up installs fonts-noto-cjk) and can be extracted again.
    EXPECT_TRUE(body.contains(QStringLiteral("张三"))) << body.left(1500).toStdString();
    // NF_REPORT_PREVIEW=path keeps a copy to look at.
    if (const QByteArray keep = qgetenv("NF_REPORT_PREVIEW"); !keep.isEmpty())
        QFile::copy(pdf, QString::fromLocal8Bit(keep));
    EXPECT_EQ(writePdf(pdf, {}), QStringLiteral("no session to report"));
}

QString pdfText(const QString& pdf) {
    QProcess text;
    text.start("pdftotext", {pdf, "-"});
    EXPECT_TRUE(text.waitForFinished(10000));
    return QString::fromUtf8(text.readAllStandardOutput());
}

// The text layer holds what the page shows: a copy-paste or a search of the PDF finds the
// latitude, the DMS / mil / gon / mil6000 line and the instrument line with their digits.
TEST(Report, PdfTextLayerHoldsTheLatitudeTheUnitsLineAndTheInstrument) {
    guiApp();
    QTemporaryDir dir;
    const QString pdf = dir.filePath("report.pdf");
    ReportSession s = sample(1, 226.537);
    s.session.instrument.tilt_rad = 30.0 * kDegToRad;
    s.session.instrument.scale_factor_rad = 0.466 * kArcsecToRad;
    s.session.instrument.sample_rate_hz = 1000;
    s.session.instrument.counts_per_turn = 1 << 16;
    ASSERT_EQ(writePdf(pdf, {s}), QString());
    const QString body = pdfText(pdf);
    const QString latitude = QString::fromStdString(units::formatLatitude(s.session.latitude_rad, 1));
    const QString dms =
        QString::fromStdString(units::formatAngle(s.results.last().azimuth_rad, units::AngleUnit::Dms, 1));
    for (const QString& expected : {latitude, dms, QStringLiteral("4027.32 mil"), QStringLiteral("251.7078 gon"),
                                    QStringLiteral("3775.62 mil6000"), QStringLiteral("0.4660"),
                                    QStringLiteral("1000 Hz"), QStringLiteral("65536")})
        EXPECT_TRUE(body.contains(expected)) << "missing \"" << expected.toStdString() << "\" in:\n"
                                             << body.toStdString();
}

// An empty site name prints no dangling dash; a compensated reprocess shows its calibration.
TEST(Report, PdfNamesTheCalibrationOfAReprocessAndLeavesNoDashForAnEmptySite) {
    guiApp();
    QTemporaryDir dir;
    const QString pdf = dir.filePath("report.pdf");
    ReportSession s = sample(1, 226.537, QString());
    s.results.last().label = "reprocess";
    s.results.last().optionsJson = R"({"calibration": "table-2026.json", "calibration_file": {"harmonics": []}})";
    ReportSession aborted = sample(2, 226.537, QStringLiteral("Hill"));
    aborted.session.state = archive::SessionState::Aborted;
    aborted.session.plan.compensation = true;
    aborted.session.calibration.name = "lab.json";
    aborted.session.calibration.sha256 = QString(64, QLatin1Char('a'));
    aborted.results.clear();
    ASSERT_EQ(writePdf(pdf, {s, aborted}), QString());
    const QString body = pdfText(pdf);
    EXPECT_TRUE(body.contains("table-2026.json")) << body.toStdString();
    EXPECT_FALSE(body.contains(QStringLiteral("Session 1 —"))) << body.toStdString();
    EXPECT_TRUE(body.contains(QStringLiteral("Session 2 — Hill"))) << body.toStdString();
    EXPECT_TRUE(body.contains("lab.json")) << body.toStdString();
    EXPECT_FALSE(body.contains(QRegularExpression(QStringLiteral("Calibration\\s+none")))) << body.toStdString();
}

// The device profiles a session ran with are named with their SHA-256 in the PDF and the
// JSON; the built-in protocols are named as such, not left out.
TEST(Report, PdfAndJsonNameTheDeviceProfilesWithTheirHashes) {
    guiApp();
    QTemporaryDir dir;
    const QString pdf = dir.filePath("report.pdf");
    ReportSession profiled = sample(1, 226.537);
    profiled.session.gyroProfile = {QStringLiteral("lab board v2"), QString(64, QLatin1Char('b'))};
    profiled.session.turntableProfile = {QStringLiteral("servo drive X"), QString(64, QLatin1Char('c'))};
    ReportSession builtin = sample(2, 226.537);
    ASSERT_EQ(writePdf(pdf, {profiled, builtin}), QString());
    // pdftotext prints the table's keys, then its values, may break a long line and sets "fi"
    // as a ligature: compare without white space, ligature undone.
    const QString body =
        pdfText(pdf).remove(QRegularExpression(QStringLiteral("\\s"))).replace(QStringLiteral("\uFB01"), "fi");
    EXPECT_EQ(body.count("Boardframeprofile"), 2) << body.toStdString();
    EXPECT_EQ(body.count("Turntableprofile"), 2) << body.toStdString();
    const qsizetype board = body.indexOf("labboardv2(SHA-256" + QString(64, 'b') + ")");
    const qsizetype table = body.indexOf("servodriveX(SHA-256" + QString(64, 'c') + ")");
    EXPECT_GT(board, 0) << body.toStdString();
    EXPECT_GT(table, board) << body.toStdString();
    // The second session's lines, in the same order.
    const qsizetype builtinBoard = body.indexOf("built-inframe", table);
    EXPECT_GT(builtinBoard, table) << body.toStdString();
    EXPECT_GT(body.indexOf("built-inlineprotocol", builtinBoard), builtinBoard) << body.toStdString();

    const QJsonObject inst = QJsonDocument::fromJson(sessionJson(profiled)).object()["instrument"].toObject();
    EXPECT_EQ(inst["gyro_profile"].toObject(),
              (QJsonObject{{"name", "lab board v2"}, {"sha256", QString(64, QLatin1Char('b'))}}));
    EXPECT_EQ(inst["turntable_profile"].toObject(),
              (QJsonObject{{"name", "servo drive X"}, {"sha256", QString(64, QLatin1Char('c'))}}));
    const QJsonObject plain = QJsonDocument::fromJson(sessionJson(builtin)).object()["instrument"].toObject();
    EXPECT_EQ(plain["gyro_profile"].toObject(), (QJsonObject{{"builtin", true}}));
    EXPECT_EQ(plain["turntable_profile"].toObject(), (QJsonObject{{"builtin", true}}));
}

// The quality figures carry their pass / fail mark in the PDF (a red Earth-rate ratio was
// printed plainly).
TEST(Report, PdfMarksTheQualityChecks) {
    guiApp();
    QTemporaryDir dir;
    const QString pdf = dir.filePath("report.pdf");
    ReportSession s = sample(1, 226.537);
    s.quality = {{"Earth rate", "1.280", QaMark::Level::Fail},
                 {"Residuals", "0.224\"", QaMark::Level::Pass},
                 {"Level tilt", "30.0\"", QaMark::Level::Warning}};
    ASSERT_EQ(writePdf(pdf, {s}), QString());
    const QString body = pdfText(pdf);
    EXPECT_TRUE(body.contains(QRegularExpression(QStringLiteral("1\\.280\\s+✗ fail")))) << body.toStdString();
    EXPECT_TRUE(body.contains(QRegularExpression(QStringLiteral("0\\.224\"\\s+✓ pass")))) << body.toStdString();
    EXPECT_TRUE(body.contains(QStringLiteral("⚠ warning"))) << body.toStdString();
}

}  // namespace
}  // namespace nf::report
