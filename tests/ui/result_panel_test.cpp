// The result panel: a session the quality gate refused is shown in red with its reason, and
// the ten quality lights all have a place (two columns).
#include "ui/result_panel.h"

#include <gtest/gtest.h>

#include <QLabel>

#include "app/presentation/quality.h"
#include "gui_app.h"

namespace nf::ui {
namespace {

TEST(ResultPanel, ARefusedResultIsRedWithItsReasonAndEveryLightIsShown) {
    test::guiApp();
    ResultPanel panel;
    session::SessionOutcome o;
    o.state = session::SessionState::Failed;
    o.reason = QStringLiteral("no azimuth: quality check failed: Earth-rate ratio 1.510 is outside 1 +/- 0.150");
    o.rejected = FindResult{};
    o.rejected->valid = true;
    o.rejected->earthRateRatio = 1.51;
    o.link.samples = 1000;
    const QList<op::QaCheck> checks = op::qualityChecks(o, 0.0, 0.5);
    panel.showOutcome(o, checks);
    auto* status = panel.findChild<QLabel*>(QStringLiteral("resultStatus"));
    ASSERT_NE(status, nullptr);
    EXPECT_TRUE(status->text().contains(QStringLiteral("quality check failed"))) << status->text().toStdString();
    EXPECT_TRUE(status->styleSheet().contains(QStringLiteral("#c62828"))) << status->styleSheet().toStdString();
    EXPECT_EQ(panel.azimuthText(), QStringLiteral("—"));  // no number to copy by mistake
    for (int i = 0; i < checks.size(); ++i)
        EXPECT_NE(panel.findChild<QLabel*>(QStringLiteral("qaLight%1").arg(i)), nullptr) << i;
    EXPECT_EQ(checks.front().level, op::QaLevel::Bad);  // the refused figure is judged, red
    // A later good outcome is not red.
    session::SessionOutcome good;
    good.state = session::SessionState::Done;
    panel.showOutcome(good, {});
    EXPECT_FALSE(status->styleSheet().contains(QStringLiteral("#c62828")));
}

// Before any session has ended every light has its check's name (the encoder-noise check, added
// later than the others, once had a light without a name), in the order a result gives them.
TEST(ResultPanel, EveryLightIsNamedBeforeAnyResult) {
    test::guiApp();
    ResultPanel panel;
    session::SessionOutcome o;
    o.state = session::SessionState::Done;
    const QList<op::QaCheck> judged = op::qualityChecks(o, 0.0, 0.5);
    const QList<op::QaCheck> blank = op::blankQualityChecks();
    ASSERT_EQ(blank.size(), judged.size());
    for (int i = 0; i < judged.size(); ++i) {
        EXPECT_EQ(blank[i].key, judged[i].key) << i;
        auto* name = panel.findChild<QLabel*>(QStringLiteral("qaName%1").arg(i));
        ASSERT_NE(name, nullptr) << i;
        EXPECT_FALSE(name->text().isEmpty()) << i;
        EXPECT_EQ(name->text(), judged[i].title) << i;
    }
    EXPECT_EQ(panel.findChild<QLabel*>(QStringLiteral("qaName%1").arg(judged.size())), nullptr);
}

}  // namespace
}  // namespace nf::ui
