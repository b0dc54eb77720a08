// The office archive's address: a PostgreSQL server database, given as a URI
// (postgresql://user@host:port/database, or a Unix-socket directory as
// postgresql://user@/database?host=/run/postgresql) or as the settings' fields. One home for
// reading and writing that form. The password is never part of it: libpq reads it from
// ~/.pgpass (or the file PGPASSFILE names) by itself.
#pragma once

#include <QString>

namespace nf::archive {

struct OfficeConnection {
    QString host;  ///< a host name or address, or a Unix-socket directory (starts with '/')
    int port = 5432;
    QString database;
    QString user;  ///< empty: libpq's default (the login name)
    bool operator==(const OfficeConnection&) const = default;
};

/// The URI scheme of an office archive: postgresql:// (or libpq's short postgres://).
bool isOfficeUri(const QString& pathOrUri);

/// Reads `uri` into `out`: "" or why it is not an office archive address (nothing is set then).
[[nodiscard]] QString parseOfficeUri(const QString& uri, OfficeConnection& out);

/// The URI of `c` (a socket directory goes into ?host=); parseOfficeUri() reads it back.
QString formatOfficeUri(const OfficeConnection& c);

/// "" or what is missing or wrong in the fields (the settings dialog names it).
[[nodiscard]] QString validateOfficeConnection(const OfficeConnection& c);

}  // namespace nf::archive
