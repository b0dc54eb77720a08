// Outputs and inputs a hostile user meets: a full disk (a file-size limit, RLIMIT_FSIZE),
// a device as the export target, a mistyped archive, E/W on a latitude. Each writer either
// writes its file completely or reports the cause and leaves nothing under the name.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>

#include "cli_process.h"

namespace {

using nf::test::CliRun;

// fileSizeLimit > 0: the child may not write beyond it (as on a full disk, without root).
CliRun cli(const QStringList& args, rlim_t fileSizeLimit = 0) {
    if (fileSizeLimit == 0) return nf::test::runCli(args);
    return nf::test::runCli(args, 60000, [fileSizeLimit] {
        const rlimit r{fileSizeLimit, fileSizeLimit};
        setrlimit(RLIMIT_FSIZE, &r);
    });
}

// The directory's files, without SQLite's own -wal/-shm beside an archive that was read.
QStringList entries(const QString& dir) {
    QStringList out;
    for (const QString& e : QDir(dir).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::System))
        if (!e.endsWith("-wal") && !e.endsWith("-shm")) out << e;
    return out;
}

class HostileOutput : public ::testing::Test {
protected:
    void SetUp() override {
        db_ = dir_.filePath("a.sqlite");
        const CliRun r = cli({"find", "--simulate", "--duration", "30", "--archive", db_});
        ASSERT_EQ(r.code, 0) << r.err.toStdString();
    }
    QTemporaryDir dir_;
    QString db_;
};

TEST_F(HostileOutput, ExportsOnAFullDiskReportTheCauseAndLeaveNoFile) {
    // 64 KiB: room for SQLite's 32 KiB -shm, not for a PDF report (~140 KB) or the samples.
    // (The small --json and --csv exports meet a full device in the next test.)
    const QStringList before = entries(dir_.path());
    for (const char* option : {"--pdf", "--samples-csv"}) {
        const QString target = dir_.filePath(QStringLiteral("out") + option);
        const CliRun r = cli({"archive", "export", "1", option, target, "--archive", db_}, 64 * 1024);
        EXPECT_NE(r.code, 0) << option;
        EXPECT_TRUE(r.err.contains("File too large")) << option << ": " << r.err.toStdString();
        EXPECT_FALSE(QFileInfo::exists(target)) << option;
    }
    EXPECT_EQ(entries(dir_.path()), before);  // no temporary left either
    // With room, the same exports are written.
    const CliRun ok = cli({"archive", "export", "1", "--json", dir_.filePath("s.json"), "--archive", db_});
    EXPECT_EQ(ok.code, 0) << ok.err.toStdString();
    EXPECT_GT(QFileInfo(dir_.filePath("s.json")).size(), 100);
}

TEST_F(HostileOutput, SimulateOnAFullDiskReportsTheCauseAndLeavesNoFile) {
    for (const char* name : {"r.nfr", "r.csv"}) {
        const QString target = dir_.filePath(name);
        const CliRun r = cli({"simulate", "--duration", "30", "--out", target}, 64 * 1024);
        EXPECT_NE(r.code, 0) << name;
        EXPECT_TRUE(r.err.contains("File too large")) << name << ": " << r.err.toStdString();
        EXPECT_FALSE(QFileInfo::exists(target)) << name;
    }
    for (const QString& e : entries(dir_.path())) EXPECT_FALSE(e.contains(".part")) << e.toStdString();
}

// A full disk during `find --simulate --archive`: the azimuth is still printed and the command
// fails naming the storage failure (it used to print nothing). SQLite reports a file-size limit
// as "disk I/O error" and a full disk as "database or disk is full"; the session's own reason
// can only be written where room remains, so it is not checked here.
TEST(HostileArchive, AFullDiskDuringFindStillPrintsTheAzimuthAndNamesTheCause) {
    QTemporaryDir dir;
    const QString db = dir.filePath("a.sqlite");
    ASSERT_EQ(cli({"find", "--simulate", "--duration", "10", "--archive", db}).code, 0);
    const qint64 size = QFileInfo(db).size();
    const CliRun r = cli({"find", "--simulate", "--duration", "120", "--json", "--archive", db},
                         static_cast<rlim_t>(size + 256 * 1024));
    EXPECT_NE(r.code, 0);
    EXPECT_TRUE(r.out.contains("azimuth_deg")) << r.out.toStdString();
    EXPECT_TRUE(r.err.contains("could not store the session") && r.err.contains("cannot store chunk"))
        << r.err.toStdString();
}

// As root, `export --json /dev/full` used to rename a regular file over the device. Tested on
// a device node of our own (the same major/minor as /dev/full), never on the system's.
TEST_F(HostileOutput, ADeviceTargetIsWrittenInPlaceNeverReplaced) {
    const QString node = dir_.filePath("full");
    if (mknod(node.toLocal8Bit().constData(), S_IFCHR | 0666, makedev(1, 7)) != 0) GTEST_SKIP() << "mknod needs root";
    for (const char* option : {"--json", "--csv", "--nfr", "--samples-csv"}) {
        const CliRun r = cli({"archive", "export", "1", option, node, "--archive", db_});
        EXPECT_NE(r.code, 0) << option;
        EXPECT_TRUE(r.err.contains("No space left on device")) << option << ": " << r.err.toStdString();
        struct stat st {};
        ASSERT_EQ(stat(node.toLocal8Bit().constData(), &st), 0);
        EXPECT_TRUE(S_ISCHR(st.st_mode)) << option << ": the device was replaced";
    }
    // /dev/null-like: a device that takes the bytes is simply written.
    const QString sink = dir_.filePath("null");
    ASSERT_EQ(mknod(sink.toLocal8Bit().constData(), S_IFCHR | 0666, makedev(1, 3)), 0);
    EXPECT_EQ(cli({"archive", "export", "1", "--json", sink, "--archive", db_}).code, 0);
}

TEST(HostileArchive, AMistypedArchiveIsNotCreatedByCommandsThatOnlyRead) {
    QTemporaryDir dir;
    const QString typo = dir.filePath("no/such/dir/archive.sqlite");
    for (const QStringList& args : {QStringList{"archive", "list"}, QStringList{"archive", "show", "1"},
                                    QStringList{"archive", "export", "1", "--json", dir.filePath("x.json")}}) {
        const CliRun r = cli(args + QStringList{"--archive", typo});
        EXPECT_NE(r.code, 0) << args.join(' ').toStdString();
        EXPECT_TRUE(r.err.contains("does not exist")) << r.err.toStdString();
    }
    EXPECT_FALSE(QFileInfo::exists(dir.filePath("no")));  // not even the directory
}

TEST(HostileInput, EastOrWestOnALatitudeIsRefused) {
    for (const char* lat : {"30W", "30E"}) {
        const CliRun r = cli({"find", "--simulate", "--duration", "10", "--latitude", lat});
        EXPECT_EQ(r.code, 2) << lat;
        EXPECT_TRUE(r.err.contains("--latitude:") && r.err.contains("not a latitude hemisphere"))
            << r.err.toStdString();
    }
    EXPECT_EQ(cli({"find", "--simulate", "--duration", "10", "--latitude", "30S"}).code, 0);
}

// A truncated run used to be refused as turning "in the no direction".
TEST(HostileInput, CalibrateOnATruncatedRecordingSaysWhatIsMissing) {
    QTemporaryDir dir;
    const QString cw = dir.filePath("cw.nfr"), ccw = dir.filePath("ccw.nfr");
    ASSERT_EQ(cli({"simulate", "--duration", "40", "--out", cw}).code, 0);
    ASSERT_EQ(cli({"simulate", "--duration", "40", "--rate", "-10", "--out", ccw}).code, 0);
    ASSERT_EQ(truncate(cw.toLocal8Bit().constData(), 2000), 0);  // the header and a cut first block
    const CliRun r = cli({"calibrate", "--cw", cw, "--ccw", ccw, "--out", dir.filePath("cal.json")});
    EXPECT_NE(r.code, 0);
    EXPECT_FALSE(r.err.contains("no direction")) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("holds no table motion") && r.err.contains("truncated")) << r.err.toStdString();
    EXPECT_FALSE(QFileInfo::exists(dir.filePath("cal.json")));
}

// A FIFO with no writer given as a recording (or a calibration) used to block for ever.
TEST(HostileInput, AFifoIsRefusedNotWaitedFor) {
    QTemporaryDir dir;
    for (const char* name : {"f.nfr", "f.csv", "cal.json"}) {
        const QString fifo = dir.filePath(name);
        ASSERT_EQ(mkfifo(fifo.toLocal8Bit().constData(), 0600), 0);
        const QStringList args = QString(name) == "cal.json"
                                     ? QStringList{"find", "--simulate", "--duration", "10", "--calibration", fifo}
                                     : QStringList{"find", fifo, "--latitude", "30"};
        QProcess p;
        p.start(QString(NF_BIN_DIR) + "/northfinder-cli", args);
        ASSERT_TRUE(p.waitForFinished(10000)) << name << ": still waiting on the FIFO";
        EXPECT_NE(p.exitCode(), 0) << name;
        EXPECT_TRUE(p.readAllStandardError().contains("not a regular file")) << name;
    }
}

}  // namespace
