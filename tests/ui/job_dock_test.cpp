// The job dock shows a job's view: one row per run with its decision and flags in colour, the
// tolerance lights green or red, the grid azimuth in large type; a run's menu rejects it (a
// reason asked) or accepts it again, and hands the decision on without deciding itself.
#include "ui/job_dock.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QInputDialog>
#include <QLabel>
#include <QMenu>
#include <QTableWidget>

#include "gui_app.h"
#include "ui/job_sample.h"

namespace nf::ui {
namespace {

using survey::RunGroup;
using test::deg;
using test::sec;

op::JobView viewOf(const survey::Job& job) {
    survey::JobReduction r;
    EXPECT_EQ(survey::reduce(job, r), "");
    return op::jobView(job, r);
}

// The hand-worked job (P1-P2 at 129°53′50″ ± 11.2″, its mean error failing the 15″ class's
// 10″), plus a rejected run.
survey::Job dockJob() {
    survey::Job job = test::handWorkedJob();
    int id = 0;
    EXPECT_EQ(survey::addRun(job, test::sampleRun("P1-P2", RunGroup::Middle, deg(101.0), sec(3.0), deg(30.0)), &id),
              "");
    EXPECT_EQ(survey::decideRun(job, id, true, "sighted the wrong target"), "");
    return job;
}

TEST(JobDock, ShowsRunsLightsAndTheGridAzimuth) {
    test::guiApp();
    JobDock dock;
    dock.showJob(viewOf(dockJob()));
    QTableWidget* runs = dock.runsTable();
    ASSERT_EQ(runs->rowCount(), 9);
    EXPECT_EQ(runs->item(6, 6)->text(), QStringLiteral("129°53'40.00\""));  // α_t of the first middle run
    EXPECT_EQ(runs->item(8, 8)->text(), QStringLiteral("rejected: sighted the wrong target"));
    EXPECT_EQ(runs->item(8, 0)->foreground().color(), QColor(0x75, 0x75, 0x75));  // kept, greyed
    EXPECT_EQ(runs->item(6, 9)->text(), QStringLiteral("Mean error of the orientation"));
    EXPECT_EQ(runs->item(6, 0)->foreground().color(), QColor(0xb2, 0x6a, 0x00));  // flagged, amber
    EXPECT_TRUE(dock.nextStepText().contains(QStringLiteral("complete")));
    EXPECT_EQ(dock.finalText(), QStringLiteral("129°53'50.00\" ± 11.2\" back azimuth 309°53'50.00\""));

    int red = 0, green = 0;
    for (int i = 0; i < dock.view().checks.size(); ++i) {
        auto* light = dock.findChild<QLabel*>(QStringLiteral("jobCheckLight%1").arg(i));
        ASSERT_NE(light, nullptr) << i;
        if (light->styleSheet().contains(QStringLiteral("#c62828"))) ++red;
        if (light->styleSheet().contains(QStringLiteral("#2e7d32"))) ++green;
    }
    EXPECT_EQ(red, 1);
    EXPECT_EQ(green, dock.view().checks.size() - 1);
    auto* text = dock.findChild<QLabel*>(QStringLiteral("jobCheckText0"));
    ASSERT_NE(text, nullptr);
    EXPECT_TRUE(text->text().contains(QStringLiteral("limit 40.0\""))) << text->text().toStdString();
}

TEST(JobDock, ARunsMenuAsksAReasonToRejectAndAcceptsAgain) {
    test::guiApp();
    JobDock dock;
    const op::JobView view = viewOf(dockJob());
    dock.showJob(view);
    QList<std::tuple<int, bool, QString>> asked;
    QObject::connect(&dock, &JobDock::decisionRequested, [&](int id, bool rejected, const QString& reason) {
        asked.append({id, rejected, reason});
    });

    // An accepted run: reject is offered, accept is not.
    QMenu* menu = dock.runMenu(0);
    auto* reject = menu->findChild<QAction*>(QStringLiteral("rejectRun"));
    auto* accept = menu->findChild<QAction*>(QStringLiteral("acceptRun"));
    ASSERT_NE(reject, nullptr);
    ASSERT_NE(accept, nullptr);
    EXPECT_TRUE(reject->isEnabled());
    EXPECT_FALSE(accept->isEnabled());
    reject->trigger();
    auto* reason = dock.findChild<QInputDialog*>(QStringLiteral("rejectReasonDialog"));
    ASSERT_NE(reason, nullptr);
    reason->setTextValue(QStringLiteral("  table bumped  "));
    reason->accept();
    ASSERT_EQ(asked.size(), 1);
    EXPECT_EQ(asked[0], std::make_tuple(view.runs[0].id, true, QStringLiteral("table bumped")));

    // The rejected run: accept again is offered.
    menu = dock.runMenu(8);
    accept = menu->findChild<QAction*>(QStringLiteral("acceptRun"));
    EXPECT_FALSE(menu->findChild<QAction*>(QStringLiteral("rejectRun"))->isEnabled());
    ASSERT_TRUE(accept->isEnabled());
    accept->trigger();
    ASSERT_EQ(asked.size(), 2);
    EXPECT_EQ(asked[1], std::make_tuple(view.runs[8].id, false, QString()));
}

}  // namespace
}  // namespace nf::ui
