// A throwaway PostgreSQL server for the office-archive tests: initdb and pg_ctl (Debian's
// postgresql package, /usr/lib/postgresql/*/bin) in a temporary directory, listening on a
// Unix socket in that directory and on a free loopback TCP port (where the password tests
// need a host). Run as root (here and in CI) it runs as the unprivileged user postgres (or
// nobody), the directory chowned to it. One server per test binary, started on first use and
// stopped and removed at exit. Trust over the socket and for the role nf on TCP; every other
// role on TCP must give its password (scram-sha-256).
#pragma once

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>

#include <cstdio>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <pwd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <memory>

namespace nf::test {

class PgServer {
public:
    /// The server of this test binary (started on the first call).
    static PgServer& shared() {
        static PgServer server;
        return server;
    }
    bool available() const { return skipReason_.isEmpty(); }
    /// Why the tests cannot run (names the missing package).
    const QString& skipReason() const { return skipReason_; }
    QString socketDir() const { return dir_ ? dir_->path() : QString(); }
    int port() const { return port_; }
    /// postgresql://USER@/DB?host=SOCKETDIR&port=PORT
    QString socketUri(const QString& db, const QString& user = QStringLiteral("nf")) const {
        return QStringLiteral("postgresql://%1@/%2?host=%3&port=%4").arg(user, db, socketDir()).arg(port_);
    }
    /// postgresql://USER@127.0.0.1:PORT/DB
    QString tcpUri(const QString& db, const QString& user) const {
        return QStringLiteral("postgresql://%1@127.0.0.1:%2/%3").arg(user).arg(port_).arg(db);
    }

    /// A new empty database of its own for one test; "" or why not.
    [[nodiscard]] QString createDatabase(QString& name) {
        static std::atomic<int> counter{0};
        name = QStringLiteral("nf_test_%1").arg(++counter);
        return psql(QStringLiteral("postgres"), QStringLiteral("CREATE DATABASE %1").arg(name));
    }

    /// Runs SQL as the superuser nf; "" or psql's message. `out`: the rows, unaligned.
    [[nodiscard]] QString psql(const QString& db, const QString& sql, QString* out = nullptr) const {
        QProcess p;
        p.start(bin_ + QStringLiteral("/psql"),
                {QStringLiteral("-h"), socketDir(), QStringLiteral("-p"), QString::number(port_), QStringLiteral("-U"),
                 QStringLiteral("nf"), QStringLiteral("-d"), db, QStringLiteral("-v"),
                 QStringLiteral("ON_ERROR_STOP=1"), QStringLiteral("-qAt"), QStringLiteral("-c"), sql});
        if (!p.waitForFinished(30000)) return QStringLiteral("psql did not finish");
        if (out) *out = QString::fromUtf8(p.readAllStandardOutput()).trimmed();
        if (p.exitCode() != 0) return QString::fromUtf8(p.readAllStandardError()).trimmed();
        return {};
    }
    /// The one value `sql` selects (empty on an error, which fails the test).
    QString value(const QString& db, const QString& sql) const {
        QString out;
        const QString e = psql(db, sql, &out);
        EXPECT_EQ(e.toStdString(), "") << sql.toStdString();
        return out;
    }

    PgServer(const PgServer&) = delete;
    PgServer& operator=(const PgServer&) = delete;
    ~PgServer() {
        if (!started_) return;
        (void)run(QStringLiteral("pg_ctl"),
                  {QStringLiteral("-D"), dataDir(), QStringLiteral("-m"), QStringLiteral("immediate"),
                   QStringLiteral("-w"), QStringLiteral("stop")});
    }

private:
    PgServer() { skipReason_ = start(); }

    QString dataDir() const { return socketDir() + QStringLiteral("/data"); }

    static QString findBinaries() {
        QStringList versions = QDir(QStringLiteral("/usr/lib/postgresql")).entryList(QDir::Dirs | QDir::NoDotAndDotDot);
        std::sort(versions.begin(), versions.end(),
                  [](const QString& a, const QString& b) { return a.toInt() > b.toInt(); });
        for (const QString& v : versions) {
            const QString bin = QStringLiteral("/usr/lib/postgresql/%1/bin").arg(v);
            if (QFile::exists(bin + QStringLiteral("/initdb")) && QFile::exists(bin + QStringLiteral("/pg_ctl")))
                return bin;
        }
        return {};
    }

    static int freeLoopbackPort() {
        const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
        if (fd < 0) return 0;
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        socklen_t len = sizeof a;
        int port = 0;
        if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
            ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0)
            port = ntohs(a.sin_port);
        ::close(fd);
        return port;
    }

    /// A server binary, as the unprivileged user when this process is root; "" or its output.
    QString run(const QString& tool, const QStringList& args) const {
        QProcess p;
        p.setProcessChannelMode(QProcess::MergedChannels);
        p.setWorkingDirectory(socketDir());
        if (!user_.isEmpty())
            p.start(
                QStringLiteral("runuser"),
                QStringList{QStringLiteral("-u"), user_, QStringLiteral("--"), bin_ + QLatin1Char('/') + tool} + args);
        else p.start(bin_ + QLatin1Char('/') + tool, args);
        if (!p.waitForFinished(120000)) {
            p.kill();
            p.waitForFinished(2000);
            return tool + QStringLiteral(" did not finish");
        }
        if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
            return tool + QStringLiteral(" failed: ") + QString::fromLocal8Bit(p.readAll()).trimmed();
        return {};
    }

    // initdb takes seconds and ctest runs every test case in a process of its own: one cluster
    // is made per server version and user, and each server starts on a copy of it.
    QString copyOfTemplateCluster() {
        const QString version = bin_.section(QLatin1Char('/'), -2, -2);  // /usr/lib/postgresql/15/bin
        const QString cluster = QStringLiteral("/tmp/nfpg-template-%1-%2").arg(::geteuid()).arg(version);
        if (!QFile::exists(cluster + QStringLiteral("/PG_VERSION"))) {
            const QString building = socketDir() + QStringLiteral("/template");
            if (QString e = run(QStringLiteral("initdb"),
                                {QStringLiteral("-D"), building, QStringLiteral("-U"), QStringLiteral("nf"),
                                 QStringLiteral("-A"), QStringLiteral("trust"), QStringLiteral("-E"),
                                 QStringLiteral("UTF8"), QStringLiteral("--locale=C"), QStringLiteral("--no-sync")});
                !e.isEmpty())
                return e;
            // Put in place whole; another test process may have been quicker (then use its copy).
            if (::rename(QFile::encodeName(building).constData(), QFile::encodeName(cluster).constData()) != 0)
                QDir(building).removeRecursively();
        }
        QProcess cp;
        cp.start(QStringLiteral("cp"), {QStringLiteral("-a"), cluster, dataDir()});
        if (!cp.waitForFinished(60000) || cp.exitCode() != 0)
            return QStringLiteral("cannot copy the template cluster %1: %2")
                .arg(cluster, QString::fromLocal8Bit(cp.readAllStandardError()));
        return {};
    }

    QString start() {
        bin_ = findBinaries();
        if (bin_.isEmpty())
            return QStringLiteral(
                "no PostgreSQL server binaries in /usr/lib/postgresql/*/bin: install the package "
                "postgresql (./northfinder.sh test does)");
        // A socket path must stay under 108 bytes: a short directory in /tmp.
        dir_ = std::make_unique<QTemporaryDir>(QStringLiteral("/tmp/nfpg-XXXXXX"));
        if (!dir_->isValid()) return QStringLiteral("cannot make a temporary directory");
        if (::geteuid() == 0) {
            const passwd* pw = ::getpwnam("postgres");
            if (!pw) pw = ::getpwnam("nobody");
            if (!pw)
                return QStringLiteral("running as root, but there is no user postgres or nobody to run the server");
            user_ = QString::fromLocal8Bit(pw->pw_name);
            if (::chown(QFile::encodeName(socketDir()).constData(), pw->pw_uid, pw->pw_gid) != 0)
                return QStringLiteral("cannot give %1 to %2").arg(socketDir(), user_);
        }
        port_ = freeLoopbackPort();
        if (port_ == 0) return QStringLiteral("no free loopback port");
        if (QString e = copyOfTemplateCluster(); !e.isEmpty()) return e;
        QFile hba(dataDir() + QStringLiteral("/pg_hba.conf"));
        if (!hba.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
            hba.write("local all all trust\n"
                      "host all nf 127.0.0.1/32 trust\n"
                      "host all all 127.0.0.1/32 scram-sha-256\n") < 0)
            return QStringLiteral("cannot write pg_hba.conf");
        hba.close();
        // fsync off: a throwaway server; the tests kill clients, never the server.
        if (QString e = run(QStringLiteral("pg_ctl"),
                            {QStringLiteral("-D"), dataDir(), QStringLiteral("-w"), QStringLiteral("-l"),
                             socketDir() + QStringLiteral("/server.log"), QStringLiteral("-o"),
                             QStringLiteral("-k %1 -p %2 -c listen_addresses=127.0.0.1 -F -c max_connections=40")
                                 .arg(socketDir())
                                 .arg(port_),
                             QStringLiteral("start")});
            !e.isEmpty())
            return e;
        started_ = true;
        return {};
    }

    QString bin_, user_, skipReason_;
    std::unique_ptr<QTemporaryDir> dir_;
    int port_ = 0;
    bool started_ = false;
};

/// Skips the test when there is no server (the reason names the package to install).
#define NF_REQUIRE_PG_SERVER()                                                         \
    do {                                                                               \
        if (!::nf::test::PgServer::shared().available())                               \
            GTEST_SKIP() << ::nf::test::PgServer::shared().skipReason().toStdString(); \
    } while (0)

}  // namespace nf::test
