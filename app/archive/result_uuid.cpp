#include "app/archive/result_uuid.h"

#include <QUuid>

#include <bit>
#include <cstdint>

namespace nf::archive {
namespace {

// The name space of the derived UUIDs (version 5): fixed for ever, or older results would
// change identity between two programs.
const QUuid kDerivedResultNamespace(QStringLiteral("{3f0c2a5e-8d1b-4c6e-9a47-52e1b7d90c14}"));

QString bitsOf(double x) { return QString::number(std::bit_cast<std::uint64_t>(x), 16); }

}  // namespace

QString newResultUuid() { return QUuid::createUuid().toString(QUuid::WithoutBraces); }

QString DerivedResultUuids::next(const QString& createdUtc, const QString& label, const QString& optionsJson,
                                 double azimuth_rad, double sigma_rad) {
    // Unit separators cannot occur in the fields' text, so no two keys run together.
    const QChar sep(0x1f);
    const QString key =
        createdUtc + sep + label + sep + optionsJson + sep + bitsOf(azimuth_rad) + sep + bitsOf(sigma_rad);
    const int occurrence = seen_[key]++;
    return QUuid::createUuidV5(kDerivedResultNamespace, sessionUuid_ + sep + key + sep + QString::number(occurrence))
        .toString(QUuid::WithoutBraces);
}

}  // namespace nf::archive
