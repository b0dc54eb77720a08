// The office archive in the GUI, offscreen, against the throwaway PostgreSQL server: the
// server's fields in the settings dialog (remembered, never a password), "Push to office
// archive…" on its worker thread with the result told, and "Open office archive…" showing the
// archive browser over the office archive read-only.
#include <gtest/gtest.h>

#include <QFile>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTableView>
#include <QTemporaryDir>
#include <QWidget>

#include "app/archive/archive.h"
#include "app/settings/app_settings.h"
#include "archive/archive_fixtures.h"
#include "gui_app.h"
#include "pg_server.h"
#include "ui/archive_browser.h"
#include "ui/office_fields.h"
#include "ui/office_menu.h"
#include "ui/settings_dialog.h"

namespace nf::ui {
namespace {

using nf::test::PgServer;

class OfficeMenuTest : public ::testing::Test {
protected:
    void SetUp() override {
        nf::test::guiApp();
        ASSERT_TRUE(dir_.isValid());
        ini_ = dir_.filePath(QStringLiteral("settings.ini"));
        local_ = dir_.filePath(QStringLiteral("archive.sqlite"));
    }
    template <class T>
    static T* child(QWidget& w, const char* name) {
        T* c = w.findChild<T*>(QString::fromLatin1(name));
        EXPECT_NE(c, nullptr) << name;
        return c;
    }
    QTemporaryDir dir_;
    QString ini_, local_;
};

TEST_F(OfficeMenuTest, TheSettingsDialogRemembersTheServerButNoPassword) {
    nf::op::AppSettings settings(ini_);
    {
        SettingsDialog d(settings);
        child<QLineEdit>(d, "officeHost")->setText(QStringLiteral("office.example.com"));
        child<QSpinBox>(d, "officePort")->setValue(6543);
        child<QLineEdit>(d, "officeUser")->setText(QStringLiteral("field"));
        // A host without a database is refused before OK.
        EXPECT_FALSE(d.okButton()->isEnabled());
        EXPECT_EQ(child<OfficeFields>(d, "officeFields")->problem(), "Office archive: enter the database.");
        child<QLineEdit>(d, "officeDatabase")->setText(QStringLiteral("northfinder"));
        EXPECT_TRUE(d.okButton()->isEnabled());
        d.accept();
    }
    settings.sync();
    nf::op::AppSettings reread(ini_);
    EXPECT_EQ(reread.officeConnection(),
              (archive::OfficeConnection{"office.example.com", 6543, "northfinder", "field"}));
    QFile f(ini_);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_FALSE(f.readAll().toLower().contains("password"));
    SettingsDialog again(reread);
    EXPECT_EQ(child<QLineEdit>(again, "officeHost")->text(), "office.example.com");
    EXPECT_EQ(child<QSpinBox>(again, "officePort")->value(), 6543);
    // Emptied: no office archive any more.
    for (const char* name : {"officeHost", "officeDatabase", "officeUser"}) child<QLineEdit>(again, name)->clear();
    again.accept();
    EXPECT_EQ(reread.officeConnection().host, "");
}

TEST_F(OfficeMenuTest, WithoutAServerTheActionsSaySo) {
    nf::op::AppSettings settings(ini_);
    QWidget window;
    OfficeMenu menu(settings, &window);
    QString told;
    menu.setNotice([&](const QString&, const QString& text, bool ok) {
        EXPECT_FALSE(ok);
        told = text;
    });
    menu.pushAction()->trigger();
    EXPECT_TRUE(told.startsWith("No office archive is set up (no database given)")) << told.toStdString();
    told.clear();
    menu.openAction()->trigger();
    EXPECT_TRUE(told.startsWith("No office archive is set up")) << told.toStdString();
    EXPECT_EQ(menu.officeWindow(), nullptr);
}

TEST_F(OfficeMenuTest, PushRunsOnAWorkerAndOpenShowsTheOfficeArchiveReadOnly) {
    NF_REQUIRE_PG_SERVER();
    PgServer& server = PgServer::shared();
    QString db;
    ASSERT_EQ(server.createDatabase(db), "");
    {
        archive::Archive a;
        ASSERT_EQ(a.open(local_), "");
        const qint64 id = a.createSession(archive::test::fullSession());
        ASSERT_EQ(a.appendSamples(id, archive::test::randomSamples(20000, 4)), "");
        ASSERT_EQ(a.finishSession(id, archive::SessionState::Done), "");
    }
    nf::op::AppSettings settings(ini_);
    ASSERT_EQ(settings.setArchivePath(local_), "");
    ASSERT_EQ(settings.setOfficeConnection({server.socketDir(), server.port(), db, QStringLiteral("nf")}), "");
    QWidget window;
    OfficeMenu menu(settings, &window);
    QString told;
    bool ok = false;
    menu.setNotice([&](const QString&, const QString& text, bool success) {
        told = text;
        ok = success;
    });
    menu.pushAction()->trigger();
    EXPECT_TRUE(menu.pushRunning() || !told.isEmpty());
    EXPECT_FALSE(menu.pushAction()->isEnabled() && menu.pushRunning());
    ASSERT_TRUE(nf::test::waitFor([&] { return !told.isEmpty(); }, 60000));
    EXPECT_TRUE(ok) << told.toStdString();
    EXPECT_TRUE(told.startsWith("1 sessions (20000 samples), 0 results and 0 jobs sent")) << told.toStdString();
    EXPECT_EQ(server.value(db, QStringLiteral("SELECT count(*) FROM sessions")), "1");
    EXPECT_TRUE(menu.pushAction()->isEnabled());

    menu.openAction()->trigger();
    ASSERT_NE(menu.officeWindow(), nullptr);
    EXPECT_TRUE(menu.officeWindow()->windowTitle().contains("(read-only)"));
    auto* table = menu.officeBrowser()->findChild<QTableView*>();
    ASSERT_NE(table, nullptr);
    ASSERT_TRUE(nf::test::waitFor([&] { return table->model()->rowCount() == 1; }, 10000));
    EXPECT_TRUE(menu.officeBrowser()->isReadOnly());
    // The filter runs on the server (ILIKE there): letter case ignored, a miss lists nothing.
    auto* filter = menu.officeBrowser()->findChild<QLineEdit*>(QStringLiteral("archiveFilter"));
    ASSERT_NE(filter, nullptr);
    filter->setText(QStringLiteral("bm-0042"));
    ASSERT_TRUE(nf::test::waitFor([&] { return table->model()->rowCount() == 1; }, 10000));
    filter->setText(QStringLiteral("no such station"));
    ASSERT_TRUE(nf::test::waitFor([&] { return table->model()->rowCount() == 0; }, 10000));
    filter->setText(QStringLiteral("北京"));
    ASSERT_TRUE(nf::test::waitFor([&] { return table->model()->rowCount() == 1; }, 10000));

    // Pushed again: nothing twice.
    told.clear();
    menu.pushAction()->trigger();
    ASSERT_TRUE(nf::test::waitFor([&] { return !told.isEmpty(); }, 60000));
    EXPECT_TRUE(told.startsWith("0 sessions (0 samples)")) << told.toStdString();
    EXPECT_TRUE(told.contains("1 sessions were there already")) << told.toStdString();
}

}  // namespace
}  // namespace nf::ui
