// A result's stable identity across archives (results.uuid, schema step 4). A result stored by
// this program gets a random UUID when it is written. A result that an archive held before step
// 4 gets a UUID derived from what it is (its session's uuid, created time, label, options, the
// bits of azimuth and sigma): a laptop and the office server it was pushed to before the step
// are migrated apart, and must agree on each result, or the next push would send every older
// result again. A reader of an older archive that it may not migrate (a read-only open) derives
// the same UUIDs. docs/archive.md section 2.
#pragma once

#include <QHash>
#include <QString>

namespace nf::archive {

/// A new result's UUID: random (version 4), without braces.
QString newResultUuid();

/// The UUIDs of one session's results stored before step 4, asked for in the order of their
/// ids: two results alike in every field that identifies them get different UUIDs by their
/// place among the alike ones (the first, the second...).
class DerivedResultUuids {
public:
    explicit DerivedResultUuids(const QString& sessionUuid) : sessionUuid_(sessionUuid) {}
    /// `createdUtc` as stored (the fixed-format UTC text).
    QString next(const QString& createdUtc, const QString& label, const QString& optionsJson, double azimuth_rad,
                 double sigma_rad);

private:
    QString sessionUuid_;
    QHash<QString, int> seen_;
};

}  // namespace nf::archive
