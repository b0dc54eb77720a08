// The browser's day range against hand-worked UTC bounds: a fixed offset, a daylight-saving
// day of 23 hours, open ends, and a reversed range refused with the filter left as it was.
#include <gtest/gtest.h>

#include <QDateTime>
#include <QTimeZone>

#include "app/presentation/date_range.h"

namespace nf::test {
namespace {

using op::DayRange;
using op::setCreatedDays;

QDateTime utc(int y, int m, int d, int h) { return QDateTime(QDate(y, m, d), QTime(h, 0), QTimeZone::utc()); }

TEST(DateRange, DaysInAZoneEightHoursEastStartAtSixteenHoursUtcTheDayBefore) {
    // UTC+8: local midnight of 1 March is 16:00 UTC on 28 February; the range ends at the local
    // midnight after 2 March, 16:00 UTC on 2 March.
    archive::SessionFilter f;
    ASSERT_EQ(setCreatedDays({QDate(2026, 3, 1), QDate(2026, 3, 2)}, QTimeZone(8 * 3600), f), QString());
    EXPECT_EQ(f.fromUtc, utc(2026, 2, 28, 16));
    EXPECT_EQ(f.toUtc, utc(2026, 3, 2, 16));
    EXPECT_EQ(f.fromUtc.timeSpec(), Qt::UTC);
}

TEST(DateRange, OneDayIsOneWholeDayAndEitherEndMayBeOpen) {
    archive::SessionFilter f;
    ASSERT_EQ(setCreatedDays({QDate(2026, 3, 1), QDate(2026, 3, 1)}, QTimeZone::utc(), f), QString());
    EXPECT_EQ(f.fromUtc.secsTo(f.toUtc), 24 * 3600);
    ASSERT_EQ(setCreatedDays({QDate(2026, 3, 1), QDate()}, QTimeZone::utc(), f), QString());
    EXPECT_EQ(f.fromUtc, utc(2026, 3, 1, 0));
    EXPECT_FALSE(f.toUtc.isValid());
    ASSERT_EQ(setCreatedDays({QDate(), QDate(2026, 3, 1)}, QTimeZone::utc(), f), QString());
    EXPECT_FALSE(f.fromUtc.isValid());
    EXPECT_EQ(f.toUtc, utc(2026, 3, 2, 0));
    ASSERT_EQ(setCreatedDays({}, QTimeZone::utc(), f), QString());
    EXPECT_FALSE(f.fromUtc.isValid());
    EXPECT_FALSE(f.toUtc.isValid());
}

TEST(DateRange, TheDayTheClocksGoForwardHasTwentyThreeHours) {
    // Central Europe goes from UTC+1 to UTC+2 at 01:00 UTC on the last Sunday of March
    // (29 March 2026): that day runs from 23:00 UTC on the 28th to 22:00 UTC on the 29th.
    const QTimeZone berlin("Europe/Berlin");
    if (!berlin.isValid()) GTEST_SKIP() << "this system has no time zone data for Europe/Berlin (package tzdata)";
    archive::SessionFilter f;
    ASSERT_EQ(setCreatedDays({QDate(2026, 3, 29), QDate(2026, 3, 29)}, berlin, f), QString());
    EXPECT_EQ(f.fromUtc, utc(2026, 3, 28, 23));
    EXPECT_EQ(f.toUtc, utc(2026, 3, 29, 22));
}

TEST(DateRange, AFirstDayAfterTheLastIsRefusedAndTheFilterKept) {
    archive::SessionFilter f;
    f.fromUtc = utc(2025, 1, 1, 0);
    const QString e = setCreatedDays({QDate(2026, 3, 2), QDate(2026, 3, 1)}, QTimeZone::utc(), f);
    EXPECT_NE(e.indexOf(QStringLiteral("after the last day")), -1) << e.toStdString();
    EXPECT_EQ(f.fromUtc, utc(2025, 1, 1, 0));
    EXPECT_FALSE(f.toUtc.isValid());
}

}  // namespace
}  // namespace nf::test
