// Reprocessing with a stored gyro characterisation: its ARW is the estimator's fallback, the
// result records it in its options, and the result's set-up (what its plots are recomputed
// with) reads it back; without one the session's own ARW stays. Checked against core's
// estimator run directly on the same samples with that fallback.
#include <gtest/gtest.h>

#include <QJsonDocument>
#include <QJsonObject>

#include "app/station/reprocess.h"
#include "archive_sessions.h"
#include "core/units.h"
#include "qt_wait.h"

namespace nf::test {
namespace {

TEST(ReprocessFallback, TheCharacterisedArwIsTheFallbackAndIsRecorded) {
    TempArchive t;
    SimulatedSession s;
    s.durationS = 30.0;
    std::vector<Sample> samples;
    const qint64 id = storeSimulated(t.archive, s, &samples);
    ASSERT_GT(id, 0);
    const SimulationConfig c = configOf(s);
    // Twice the session's quiet 0.0003 deg/sqrt(h): 30 s cannot resolve N, so sigma rests on
    // the fallback (and stays inside the quality gate's 3x of the planned sigma).
    const double characterised = units::degPerSqrtHourToRadPerSqrtSec(0.0006);
    ASSERT_NE(characterised, c.instrument.arw_rad_sqrt_s);

    op::ReprocessOptions o;
    o.fallbackArw_rad_sqrt_s = characterised;
    op::ReprocessOutcome out;
    ASSERT_EQ(op::reprocess(t.archive, id, o, &out), QString());
    const QJsonObject opts = QJsonDocument::fromJson(out.record.optionsJson.toUtf8()).object();
    EXPECT_NEAR(opts.value(QStringLiteral("fallback_arw_deg_sqrt_h")).toDouble(), 0.0006, 1e-12);

    EstimatorOptions direct;
    direct.fallbackArw_rad_sqrt_s = characterised;
    EpochBuilder builder(c.instrument.counts_per_turn);
    const FindResult expected = estimate(builder.convert(samples), c.site, c.instrument, direct);
    EXPECT_DOUBLE_EQ(out.result.azimuth_rad, expected.azimuth_rad);
    EXPECT_DOUBLE_EQ(out.result.sigma_rad, expected.sigma_rad);

    const auto session = t.archive.session(id);
    ASSERT_TRUE(session);
    op::ResultSetup setup;
    ASSERT_EQ(op::setupOf(*session, out.record, setup), QString());
    EXPECT_NEAR(setup.options.fallbackArw_rad_sqrt_s, characterised, 1e-15);

    // Without a characterisation: the session's own figure, and no key in the options.
    op::ReprocessOutcome plain;
    ASSERT_EQ(op::reprocess(t.archive, id, {}, &plain), QString());
    EXPECT_FALSE(QJsonDocument::fromJson(plain.record.optionsJson.toUtf8())
                     .object()
                     .contains(QStringLiteral("fallback_arw_deg_sqrt_h")));
    ASSERT_EQ(op::setupOf(*session, plain.record, setup), QString());
    EXPECT_DOUBLE_EQ(setup.options.fallbackArw_rad_sqrt_s, c.instrument.arw_rad_sqrt_s);

    op::ReprocessOptions bad;
    bad.fallbackArw_rad_sqrt_s = -1.0;
    EXPECT_FALSE(op::reprocess(t.archive, id, bad).isEmpty());
    EXPECT_EQ(t.archive.results(id).size(), 3);  // the live result and the two reprocessed ones
}

}  // namespace
}  // namespace nf::test
