// The gyro characterisation in the settings: it round-trips with its intervals, date and
// checksum; an invalid one is refused with a message naming the field and stores nothing; a
// hand-edited impossible or incomplete record reads as none.
#include "app/settings/app_settings.h"

#include <gtest/gtest.h>

#include <QSettings>
#include <QTemporaryDir>

#include "core/units.h"

namespace nf::op {
namespace {

StoredCharacterisation sample() {
    StoredCharacterisation c;
    c.fit.arw = {units::degPerSqrtHourToRadPerSqrtSec(0.003), units::degPerSqrtHourToRadPerSqrtSec(0.0028),
                 units::degPerSqrtHourToRadPerSqrtSec(0.0032), true};
    c.fit.biasInstability = {0.0, 0.0, units::degPerHourToRadPerSec(0.01), false};
    c.fit.rateRandomWalk = {units::degPerHourToRadPerSec(2e-3), units::degPerHourToRadPerSec(1e-3),
                            units::degPerHourToRadPerSec(3e-3), true};
    c.duration_s = 3600.0;
    c.date = QDateTime(QDate(2026, 12, 17), QTime(11, 30), Qt::UTC);
    c.sha256 = QString(64, QLatin1Char('a'));
    return c;
}

class StoredCharacterisationTest : public ::testing::Test {
protected:
    QTemporaryDir dir_;
    QString ini() const { return dir_.filePath(QStringLiteral("s.ini")); }
};

TEST_F(StoredCharacterisationTest, RoundTripsThroughTheFile) {
    {
        AppSettings s(ini());
        EXPECT_FALSE(s.characterisation());
        ASSERT_EQ(s.setCharacterisation(sample()), QString());
    }
    AppSettings s(ini());
    const auto c = s.characterisation();
    ASSERT_TRUE(c);
    const StoredCharacterisation e = sample();
    EXPECT_NEAR(c->fit.arw.value, e.fit.arw.value, 1e-12 * e.fit.arw.value);
    EXPECT_NEAR(c->fit.arw.high, e.fit.arw.high, 1e-12 * e.fit.arw.high);
    EXPECT_TRUE(c->fit.arw.resolved);
    EXPECT_FALSE(c->fit.biasInstability.resolved);
    EXPECT_NEAR(c->fit.rateRandomWalk.low, e.fit.rateRandomWalk.low, 1e-12 * e.fit.rateRandomWalk.low);
    EXPECT_EQ(c->date, e.date);
    EXPECT_EQ(c->sha256, e.sha256);
    EXPECT_DOUBLE_EQ(c->duration_s, 3600.0);
    s.clearCharacterisation();
    EXPECT_FALSE(s.characterisation());
}

TEST_F(StoredCharacterisationTest, InvalidIsRefusedAndStoresNothing) {
    AppSettings s(ini());
    ASSERT_EQ(s.setCharacterisation(sample()), QString());
    StoredCharacterisation bad = sample();
    bad.sha256 = QStringLiteral("xyz");
    EXPECT_TRUE(s.setCharacterisation(bad).contains(QStringLiteral("sha256")));
    bad = sample();
    bad.fit.arw.low = bad.fit.arw.value * 2;
    EXPECT_TRUE(s.setCharacterisation(bad).contains(QStringLiteral("arw")));
    bad = sample();
    bad.date = QDateTime();
    EXPECT_TRUE(s.setCharacterisation(bad).contains(QStringLiteral("date")));
    bad = sample();
    bad.fit.arw = {};
    EXPECT_FALSE(s.setCharacterisation(bad).isEmpty());
    ASSERT_TRUE(s.characterisation());
    EXPECT_EQ(s.characterisation()->sha256, sample().sha256);  // the stored one is untouched
}

TEST_F(StoredCharacterisationTest, AnImpossibleOrIncompleteRecordReadsAsNone) {
    AppSettings s(ini());
    ASSERT_EQ(s.setCharacterisation(sample()), QString());
    s.store().setValue(QStringLiteral("characterisation/arw_deg_per_sqrt_h"), QStringLiteral("lots"));
    EXPECT_FALSE(s.characterisation());
    ASSERT_EQ(s.setCharacterisation(sample()), QString());
    s.store().setValue(QStringLiteral("characterisation/arw_deg_per_sqrt_h"), -1.0);
    EXPECT_FALSE(s.characterisation());
    ASSERT_EQ(s.setCharacterisation(sample()), QString());
    s.store().remove(QStringLiteral("characterisation/sha256"));
    EXPECT_FALSE(s.characterisation());
}

}  // namespace
}  // namespace nf::op
