// The archive browser's background loader: the details it delivers from its own read-only
// connection equal the synchronous load's on the GUI thread's connection, only the newest
// request is delivered, a missing archive or session gives a message, and destroying the
// loader while it works is safe.
#include <gtest/gtest.h>

#include <memory>

#include "app/station/reprocess.h"
#include "app/station/session_detail_loader.h"
#include "archive_sessions.h"

namespace nf::test {
namespace {

using op::SessionDetail;
using op::SessionDetailLoader;

struct Collected {
    std::vector<SessionDetail> details;
    void connectTo(SessionDetailLoader& loader) {
        QObject::connect(&loader, &SessionDetailLoader::loaded,
                         [this](const SessionDetail& d) { details.push_back(d); });
    }
};

TEST(SessionDetailLoader, DeliversTheSameDetailsAsTheSynchronousLoad) {
    TempArchive t;
    SimulatedSession s;
    s.durationS = 120.0;
    s.encoderError = true;
    const qint64 id = storeSimulated(t.archive, s);
    ASSERT_GT(id, 0);

    report::ReportSession want;
    QString wantProblem = QStringLiteral("unset");
    ASSERT_EQ(op::loadReportSession(t.archive, id, true, want, &wantProblem), QString());

    SessionDetailLoader loader;
    Collected got;
    got.connectTo(loader);
    loader.load(t.archive.path(), id);
    EXPECT_TRUE(loader.isLoading());
    ASSERT_TRUE(waitFor([&] { return !got.details.empty(); }, 30000));
    EXPECT_FALSE(loader.isLoading());
    ASSERT_EQ(got.details.size(), 1u);
    const SessionDetail& d = got.details.front();
    EXPECT_EQ(d.error, QString());
    EXPECT_EQ(d.sessionId, id);
    EXPECT_EQ(d.plotProblem, wantProblem);
    EXPECT_EQ(d.session.session.id, id);
    EXPECT_EQ(d.session.session.siteName, want.session.siteName);
    EXPECT_EQ(d.session.session.sampleCount, want.session.sampleCount);
    ASSERT_EQ(d.session.results.size(), want.results.size());
    for (qsizetype i = 0; i < want.results.size(); ++i) {
        EXPECT_EQ(d.session.results[i].id, want.results[i].id);
        EXPECT_EQ(d.session.results[i].azimuth_rad, want.results[i].azimuth_rad);
        EXPECT_EQ(d.session.results[i].sigma_rad, want.results[i].sigma_rad);
    }
    // The plots are recomputed from the same samples by the same code: identical figures.
    ASSERT_GE(want.convergence.size(), 50u);
    EXPECT_EQ(d.session.convergence, want.convergence);
    ASSERT_GE(want.residuals.size(), 100u);
    EXPECT_EQ(d.session.residuals, want.residuals);
    ASSERT_EQ(d.session.harmonics.has_value(), want.harmonics.has_value());
    if (want.harmonics) {
        EXPECT_EQ(d.session.harmonics->tested, want.harmonics->tested);
        EXPECT_EQ(d.session.harmonics->statistic, want.harmonics->statistic);
        EXPECT_EQ(d.session.harmonics->strongestOrder, want.harmonics->strongestOrder);
    }
    ASSERT_EQ(d.session.quality.size(), want.quality.size());
    for (qsizetype i = 0; i < want.quality.size(); ++i) {
        EXPECT_EQ(d.session.quality[i].title, want.quality[i].title);
        EXPECT_EQ(d.session.quality[i].value, want.quality[i].value);
    }
}

TEST(SessionDetailLoader, OnlyTheNewestRequestIsDelivered) {
    TempArchive t;
    SimulatedSession a, b;
    a.durationS = 120.0;  // long enough to be under way when the second request comes
    b.seed = 2;
    b.site = QStringLiteral("Quarry");
    const qint64 first = storeSimulated(t.archive, a);
    const qint64 second = storeSimulated(t.archive, b);
    ASSERT_GT(first, 0);
    ASSERT_GT(second, 0);

    SessionDetailLoader loader;
    Collected got;
    got.connectTo(loader);
    loader.load(t.archive.path(), first);
    loader.load(t.archive.path(), second);
    ASSERT_TRUE(waitFor([&] { return !got.details.empty(); }, 30000));
    // Give a late result for the first request time to arrive (it must not).
    waitFor([] { return false; }, 300);
    ASSERT_EQ(got.details.size(), 1u);
    EXPECT_EQ(got.details.front().sessionId, second);
    EXPECT_EQ(got.details.front().session.session.siteName, QStringLiteral("Quarry"));

    // A cancelled request delivers nothing.
    got.details.clear();
    loader.load(t.archive.path(), first);
    loader.cancel();
    EXPECT_FALSE(loader.isLoading());
    waitFor([] { return false; }, 500);
    EXPECT_TRUE(got.details.empty());
}

TEST(SessionDetailLoader, AVanishedArchiveOrSessionGivesAMessage) {
    TempArchive t;
    const qint64 id = storeSimulated(t.archive, SimulatedSession{});
    ASSERT_GT(id, 0);
    SessionDetailLoader loader;
    Collected got;
    got.connectTo(loader);

    loader.load(t.path(QStringLiteral("gone.sqlite")), id);
    ASSERT_TRUE(waitFor([&] { return !got.details.empty(); }, 30000));
    EXPECT_TRUE(got.details.back().error.contains(QStringLiteral("does not exist")))
        << got.details.back().error.toStdString();
    EXPECT_TRUE(got.details.back().session.convergence.empty());

    got.details.clear();
    loader.load(t.archive.path(), id + 100);
    ASSERT_TRUE(waitFor([&] { return !got.details.empty(); }, 30000));
    EXPECT_FALSE(got.details.back().error.isEmpty());
    EXPECT_EQ(got.details.back().sessionId, id + 100);
    // Loading never wrote to the file: the archive is still the same.
    EXPECT_TRUE(t.archive.session(id).has_value());
}

TEST(SessionDetailLoader, DestroyedWhileLoadingIsSafe) {
    TempArchive t;
    SimulatedSession s;
    s.durationS = 60.0;
    const qint64 id = storeSimulated(t.archive, s);
    ASSERT_GT(id, 0);
    bool delivered = false;
    {
        auto loader = std::make_unique<SessionDetailLoader>();
        QObject::connect(loader.get(), &SessionDetailLoader::loaded, [&] { delivered = true; });
        loader->load(t.archive.path(), id);
    }  // waits for the worker; its posted result dies with the loader
    waitFor([] { return false; }, 200);
    EXPECT_FALSE(delivered);
}

}  // namespace
}  // namespace nf::test
