// What the archive checks before SQLite may touch a file, and how it opens files it must not
// change: the SQLite header read by hand, then the application id, meta table, schema version
// and SQLite's own structural check on a read-only, trace-free connection (Archive::inspect).
#pragma once

#include <QString>

namespace nf::archive {

/// The database name under which a read-only archive (list, show, export) is opened.
QString readerName(const QString& path);

}  // namespace nf::archive
