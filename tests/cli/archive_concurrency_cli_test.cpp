// Several programs on one archive at once (docs/archive.md "Concurrent use"): writers storing
// sessions while readers list and show, on a file of some size. The hostile test saw
// "database disk image is malformed" and "integrity check failed" refusals of a healthy
// archive; here every command must succeed and every session end complete.
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <memory>
#include <vector>

namespace {

QString cliPath() { return QString(NF_BIN_DIR) + "/northfinder-cli"; }

TEST(ArchiveConcurrency, WritersAndReadersTogetherGetNoFalseRefusals) {
    QTemporaryDir dir;
    const QString db = dir.filePath("busy.sqlite");
    {  // some bulk first: a 5-minute session (~10 MB of samples)
        QProcess seed;
        seed.start(cliPath(), {"find", "--simulate", "--duration", "300", "--archive", db});
        ASSERT_TRUE(seed.waitForFinished(120000));
        ASSERT_EQ(seed.exitCode(), 0) << seed.readAllStandardError().toStdString();
    }
    constexpr int kWriters = 3;
    std::vector<std::unique_ptr<QProcess>> writers;
    for (int i = 0; i < kWriters; ++i) {
        auto w = std::make_unique<QProcess>();
        w->start(cliPath(),
                 {"find", "--simulate", "--duration", "120", "--seed", QString::number(10 + i), "--archive", db});
        ASSERT_TRUE(w->waitForStarted(5000));
        writers.push_back(std::move(w));
    }
    // Readers: list and show, over and over, while the writers run (bounded: 30 s).
    int reads = 0;
    QStringList refusals;
    QElapsedTimer t;
    t.start();
    auto writing = [&] {
        for (auto& w : writers)
            if (w->state() != QProcess::NotRunning) return true;
        return false;
    };
    while (writing() && t.elapsed() < 30000) {
        for (const QStringList& args :
             {QStringList{"archive", "list", "--archive", db}, QStringList{"archive", "show", "1", "--archive", db}}) {
            QProcess r;
            r.start(cliPath(), args);
            if (!r.waitForFinished(30000) || r.exitCode() != 0)
                refusals << args[1] + ": " + QString::fromUtf8(r.readAllStandardError()).trimmed();
            ++reads;
        }
    }
    for (auto& w : writers) {
        ASSERT_TRUE(w->waitForFinished(60000));
        if (w->exitCode() != 0) refusals << "writer: " + QString::fromUtf8(w->readAllStandardError()).trimmed();
    }
    EXPECT_TRUE(refusals.isEmpty()) << refusals.join("\n").toStdString();
    EXPECT_GE(reads, 4);
    // Every session complete: Done, with all its samples.
    for (int id = 1; id <= 1 + kWriters; ++id) {
        QProcess show;
        show.start(cliPath(), {"archive", "show", QString::number(id), "--archive", db});
        ASSERT_TRUE(show.waitForFinished(30000));
        const QJsonObject s = QJsonDocument::fromJson(show.readAllStandardOutput()).object();
        EXPECT_EQ(s["state"].toString(), "Done") << id;
        EXPECT_EQ(s["samples"].toInt(), id == 1 ? 300001 : 120001) << id;
        EXPECT_EQ(s["results"].toArray().size(), 1) << id;
    }
}

}  // namespace
