// The office archive's address: URIs read and written in one place, bad ones refused with a
// message naming the problem.
#include <gtest/gtest.h>

#include "app/archive/office_uri.h"

namespace nf::archive {
namespace {

OfficeConnection parsed(const QString& uri) {
    OfficeConnection c;
    const QString e = parseOfficeUri(uri, c);
    EXPECT_EQ(e.toStdString(), "") << uri.toStdString();
    return c;
}

std::string refusal(const QString& uri) {
    OfficeConnection c{QStringLiteral("untouched"), 1, QStringLiteral("untouched"), QStringLiteral("untouched")};
    const QString e = parseOfficeUri(uri, c);
    EXPECT_EQ(c.host, QStringLiteral("untouched")) << "a refused URI changed the fields: " << uri.toStdString();
    return e.toStdString();
}

TEST(OfficeUri, ReadsHostPortDatabaseAndUserOrASocketDirectory) {
    EXPECT_EQ(parsed(QStringLiteral("postgresql://surveyor@office.example.com:5433/northfinder")),
              (OfficeConnection{"office.example.com", 5433, "northfinder", "surveyor"}));
    EXPECT_EQ(parsed(QStringLiteral("postgres://db.local/nf")), (OfficeConnection{"db.local", 5432, "nf", ""}));
    EXPECT_EQ(parsed(QStringLiteral("postgresql://nf@/archive?host=/tmp/pg%20sock&port=6000")),
              (OfficeConnection{"/tmp/pg sock", 6000, "archive", "nf"}));
}

TEST(OfficeUri, WritesWhatItReads) {
    const OfficeConnection cases[] = {
        {QStringLiteral("office.example.com"), 5432, QStringLiteral("northfinder"), QStringLiteral("surveyor")},
        {QStringLiteral("10.0.0.7"), 6543, QStringLiteral("nf"), QString()},
        {QStringLiteral("/run/postgresql"), 5432, QStringLiteral("nf"), QStringLiteral("nf")},
        {QStringLiteral("/tmp/a b"), 7000, QStringLiteral("archive_2026"), QStringLiteral("büro")},
    };
    for (const OfficeConnection& c : cases) {
        const QString uri = formatOfficeUri(c);
        EXPECT_TRUE(isOfficeUri(uri)) << uri.toStdString();
        EXPECT_EQ(parsed(uri), c) << uri.toStdString();
    }
    EXPECT_EQ(formatOfficeUri(cases[0]), "postgresql://surveyor@office.example.com/northfinder");
}

TEST(OfficeUri, RefusesBadAddressesNamingTheProblem) {
    EXPECT_NE(refusal("postgresql://nf:secret@host/db").find("contains a password; put the password in ~/.pgpass"),
              std::string::npos);
    EXPECT_NE(refusal("postgresql://host/").find("no database given"), std::string::npos);
    EXPECT_EQ(refusal("postgresql://host:99999/db"),
              "not an office archive address: postgresql://host:99999/db: Invalid port or port number out of range");
    EXPECT_NE(refusal("postgresql://nf@/db").find("no host given"), std::string::npos);
    EXPECT_NE(refusal("postgresql://host/db?sslmode=require").find("unknown parameter \"sslmode\""), std::string::npos);
    EXPECT_NE(refusal("postgresql://host/db?port=abc").find("the port \"abc\" is not a number"), std::string::npos);
    EXPECT_NE(refusal("postgresql://host/a/b").find("contains '/'"), std::string::npos);
    EXPECT_NE(refusal("/home/me/archive.sqlite").find("does not start with postgresql://"), std::string::npos);
    EXPECT_FALSE(isOfficeUri(QStringLiteral("/home/me/archive.sqlite")));
    EXPECT_FALSE(isOfficeUri(QStringLiteral("postgresql.sqlite")));
}

TEST(OfficeUri, ValidatesTheSettingsFields) {
    EXPECT_EQ(validateOfficeConnection({QStringLiteral("h"), 5432, QStringLiteral("d"), {}}), "");
    EXPECT_EQ(validateOfficeConnection({{}, 5432, QStringLiteral("d"), {}}).toStdString(),
              "no host given (a host name, an address or a socket directory)");
    EXPECT_EQ(validateOfficeConnection({QStringLiteral("h"), 0, QStringLiteral("d"), {}}).toStdString(),
              "the port 0 is not in 1..65535");
}

}  // namespace
}  // namespace nf::archive
