// The quality checks of an archived result, as the PDF report marks them: the same thresholds
// as the live lights (op::qualityChecks), so a red Earth-rate ratio is a "fail" on paper too.
#include "app/presentation/quality_of_record.h"

#include <gtest/gtest.h>

#include "core/constants.h"
#include "qt_wait.h"

namespace nf::op {
namespace {

archive::SessionRecord sessionRecord() {
    archive::SessionRecord s;
    s.latitude_rad = 30.0 * kDegToRad;
    s.instrument.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    return s;
}

archive::ResultRecord result(double earthRateRatio) {
    archive::ResultRecord r;
    r.earthRateRatio = earthRateRatio;
    r.residualRms_rad = 0.224 * kArcsecToRad;
    r.samples = 600000;
    r.rateStability = 1e-5;
    return r;
}

report::QaMark::Level earthMark(double ratio) {
    const QList<report::QaMark> marks = qaMarks(qualityChecks(sessionRecord(), result(ratio)));
    EXPECT_EQ(marks.size(), 10);  // every live light has its mark (those a record cannot judge: "not judged")
    return marks.isEmpty() ? report::QaMark::Level::Unknown : marks.front().level;
}

TEST(QualityOfRecord, EarthRateRatioIsMarkedAsTheLiveLightJudgesIt) {
    test::qtApp();
    // The live thresholds: |ratio - 1| above 5 % warns, above 15 % fails.
    EXPECT_EQ(earthMark(1.001), report::QaMark::Level::Pass);
    EXPECT_EQ(earthMark(1.08), report::QaMark::Level::Warning);
    EXPECT_EQ(earthMark(1.280), report::QaMark::Level::Fail);
    const QList<QaCheck> checks = qualityChecks(sessionRecord(), result(1.28));
    EXPECT_EQ(checks.front().key, QStringLiteral("earth_rate"));
    EXPECT_EQ(checks.front().value, QStringLiteral("1.280"));
}

}  // namespace
}  // namespace nf::op
