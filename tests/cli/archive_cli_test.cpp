// The archive from the command line: find --archive stores, list/show/reprocess/export read.
#include <gtest/gtest.h>

#include <QByteArray>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include "cli_process.h"

namespace {

using nf::test::CliRun;

CliRun cli(const QStringList& args) { return nf::test::runCli(args); }

TEST(ArchiveCli, StoreListShowReprocessExport) {
    QTemporaryDir dir;
    const QString db = dir.filePath("a.sqlite");
    CliRun r = cli({"find", "--simulate", "--duration", "60", "--arw", "0.003", "--site", "Hill 7", "--operator", "Li",
                    "--archive", db});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("stored as session 1"));
    r = cli({"find", "--simulate", "--duration", "60", "--arw", "0.003", "--site", "Hill 7", "--seed", "2", "--archive",
             db});
    ASSERT_EQ(r.code, 0);

    r = cli({"archive", "list", "--archive", db});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QList<QByteArray> lines = r.out.trimmed().split('\n');
    ASSERT_EQ(lines.size(), 2);
    EXPECT_TRUE(lines[0].startsWith("2 "));  // newest first, each line starts with its id
    EXPECT_TRUE(lines[1].startsWith("1 "));
    EXPECT_TRUE(lines[1].contains("Hill 7"));
    EXPECT_TRUE(lines[1].contains("Done"));

    r = cli({"archive", "show", "1", "--archive", db});
    ASSERT_EQ(r.code, 0);
    QJsonObject s = QJsonDocument::fromJson(r.out).object();
    EXPECT_EQ(s["operator"].toString(), "Li");
    EXPECT_EQ(s["samples"].toInt(), 60001);
    ASSERT_EQ(s["results"].toArray().size(), 1);
    const double live = s["results"].toArray()[0].toObject()["azimuth_deg"].toDouble();

    // Reprocessing adds a result; the first stays as it was.
    r = cli({"archive", "reprocess", "1", "--whole-turns", "--archive", db});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    s = QJsonDocument::fromJson(cli({"archive", "show", "1", "--archive", db}).out).object();
    ASSERT_EQ(s["results"].toArray().size(), 2);
    EXPECT_EQ(s["results"].toArray()[0].toObject()["azimuth_deg"].toDouble(), live);
    EXPECT_EQ(s["results"].toArray()[1].toObject()["label"].toString(), "reprocess");
    const double latest = s["results"].toArray()[1].toObject()["azimuth_deg"].toDouble();

    const QString pdf = dir.filePath("r.pdf"), csv = dir.filePath("s.csv"), json = dir.filePath("s.json"),
                  raw = dir.filePath("raw.csv"), nfr = dir.filePath("s.nfr");
    r = cli({"archive", "export", "1", "2", "--pdf", pdf, "--csv", csv, "--archive", db});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    QProcess text;
    text.start("pdftotext", {pdf, "-"});
    ASSERT_TRUE(text.waitForFinished(10000));
    const QByteArray body = text.readAllStandardOutput();
    EXPECT_TRUE(body.contains("Repeatability"));
    // The report shows each session's latest result.
    EXPECT_TRUE(body.contains(QByteArray::number(latest, 'f', 5))) << body.left(1500).toStdString();
    QFile c(csv);
    ASSERT_TRUE(c.open(QIODevice::ReadOnly));
    EXPECT_EQ(c.readAll().count('\n'), 3);
    r = cli({"archive", "export", "1", "--json", json, "--samples-csv", raw, "--nfr", nfr, "--archive", db});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    // The exported raw recording gives the stored azimuth back.
    r = cli({"find", nfr, "--json"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_NEAR(QJsonDocument::fromJson(r.out).object()["azimuth_deg"].toDouble(), live, 1e-9);
}

TEST(ArchiveCli, ACorruptOrForeignFileIsRefusedUntouched) {
    QTemporaryDir dir;
    const QString bad = dir.filePath("notes.sqlite");
    QFile f(bad);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("this is not a database\n");
    f.close();
    QFile g(bad);
    ASSERT_TRUE(g.open(QIODevice::ReadOnly));
    const QByteArray content = g.readAll();
    g.close();
    CliRun r = cli({"archive", "list", "--archive", bad});
    EXPECT_NE(r.code, 0);
    EXPECT_TRUE(r.err.contains("not an archive") || r.err.contains("SQLite")) << r.err.toStdString();
    r = cli({"find", "--simulate", "--duration", "30", "--archive", bad});
    EXPECT_NE(r.code, 0);
    QFile h(bad);
    ASSERT_TRUE(h.open(QIODevice::ReadOnly));
    EXPECT_EQ(h.readAll(), content);
    r = cli({"archive", "show", "x", "--archive", dir.filePath("new.sqlite")});
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(r.err.contains("not a session id"));
}

}  // namespace
