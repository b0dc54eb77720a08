#include "app/archive/office_uri.h"

#include <QUrl>
#include <QUrlQuery>

namespace nf::archive {

bool isOfficeUri(const QString& pathOrUri) {
    return pathOrUri.startsWith(QLatin1String("postgresql://"), Qt::CaseInsensitive) ||
           pathOrUri.startsWith(QLatin1String("postgres://"), Qt::CaseInsensitive);
}

QString validateOfficeConnection(const OfficeConnection& c) {
    if (c.database.isEmpty()) return QStringLiteral("no database given");
    if (c.database.contains(QLatin1Char('/')))
        return QStringLiteral("the database name \"%1\" contains '/'").arg(c.database);
    if (c.port < 1 || c.port > 65535) return QStringLiteral("the port %1 is not in 1..65535").arg(c.port);
    if (c.host.isEmpty()) return QStringLiteral("no host given (a host name, an address or a socket directory)");
    return {};
}

QString parseOfficeUri(const QString& uri, OfficeConnection& out) {
    const auto refuse = [&](const QString& why) {
        return QStringLiteral("not an office archive address: %1: %2").arg(uri.left(200), why);
    };
    if (!isOfficeUri(uri)) return refuse(QStringLiteral("it does not start with postgresql://"));
    const QUrl url(uri, QUrl::StrictMode);
    // QUrl's message goes on with a dump of its parse ("; source was ..."): the first clause says it.
    if (!url.isValid()) return refuse(url.errorString().section(QLatin1Char(';'), 0, 0));
    if (!url.password().isEmpty())
        return refuse(
            QStringLiteral("it contains a password; put the password in ~/.pgpass (or the file PGPASSFILE "
                           "names) instead, where libpq finds it"));
    OfficeConnection c;
    c.user = url.userName();
    c.host = url.host();
    c.port = url.port(5432);
    QString path = url.path();
    if (path.startsWith(QLatin1Char('/'))) path.remove(0, 1);
    c.database = path;
    const QUrlQuery query(url);
    for (const auto& [key, value] : query.queryItems(QUrl::FullyDecoded)) {
        if (key == QLatin1String("host")) {
            if (!c.host.isEmpty()) return refuse(QStringLiteral("it names the host twice"));
            c.host = value;
        } else if (key == QLatin1String("port")) {
            bool ok = false;
            c.port = value.toInt(&ok);
            if (!ok) return refuse(QStringLiteral("the port \"%1\" is not a number").arg(value));
        } else {
            return refuse(QStringLiteral("unknown parameter \"%1\" (host and port are known)").arg(key));
        }
    }
    if (QString e = validateOfficeConnection(c); !e.isEmpty()) return refuse(e);
    out = c;
    return {};
}

QString formatOfficeUri(const OfficeConnection& c) {
    QUrl url;
    url.setScheme(QStringLiteral("postgresql"));
    if (!c.user.isEmpty()) url.setUserName(c.user);
    const bool socket = c.host.startsWith(QLatin1Char('/'));
    // QUrl wants a host whenever there is a user; an empty one gives "user@/db".
    url.setHost(socket ? QString() : c.host);
    if (!socket && c.port != 5432) url.setPort(c.port);
    url.setPath(QLatin1Char('/') + c.database);
    if (socket) {
        QUrlQuery q;
        q.addQueryItem(QStringLiteral("host"), c.host);
        if (c.port != 5432) q.addQueryItem(QStringLiteral("port"), QString::number(c.port));
        url.setQuery(q);
    }
    return url.toString(QUrl::FullyEncoded);
}

}  // namespace nf::archive
