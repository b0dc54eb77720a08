// The office-archive tests' fixture: a QCoreApplication, a fresh directory (TempArchiveTest)
// and a fresh database of its own on the test binary's throwaway PostgreSQL server, skipped
// with the package named when the server binaries are missing.
#pragma once

#include "archive_fixtures.h"
#include "pg_server.h"

namespace nf::archive::test {

class OfficeTempArchiveTest : public TempArchiveTest {
protected:
    void SetUp() override {
        TempArchiveTest::SetUp();
        NF_REQUIRE_PG_SERVER();
        ASSERT_EQ(server().createDatabase(db_).toStdString(), "");
        uri_ = server().socketUri(db_);
    }
    static nf::test::PgServer& server() { return nf::test::PgServer::shared(); }
    /// The one value a query of the test's database gives.
    QString sql(const QString& query) { return server().value(db_, query); }

    QString db_, uri_;
};

}  // namespace nf::archive::test
