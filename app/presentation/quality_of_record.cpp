#include "app/presentation/quality_of_record.h"

#include <algorithm>

namespace nf::op {

QList<QaCheck> qualityChecks(const archive::SessionRecord& session, const archive::ResultRecord& result) {
    session::SessionOutcome o;
    o.result.valid = true;
    o.result.azimuth_rad = result.azimuth_rad;
    o.result.sigma_rad = result.sigma_rad;
    o.result.earthRateRatio = result.earthRateRatio;
    o.result.residualRms_rad = result.residualRms_rad;
    o.result.noiseArw_rad_sqrt_s = session.instrument.arw_rad_sqrt_s;
    o.instrument = session.instrument;
    o.link.samples = static_cast<std::uint64_t>(std::max<qint64>(0, result.samples));
    o.link.dropped = static_cast<std::uint64_t>(std::max<qint64>(0, result.droppedSamples));
    o.rateStability = result.rateStability;
    return qualityChecks(o, result.tilt_rad, session.latitude_rad);
}

QList<report::QaMark> qaMarks(const QList<QaCheck>& checks) {
    QList<report::QaMark> out;
    for (const QaCheck& c : checks) {
        report::QaMark m{c.title, c.value, report::QaMark::Level::Unknown};
        switch (c.level) {
        case QaLevel::Good: m.level = report::QaMark::Level::Pass; break;
        case QaLevel::Warning: m.level = report::QaMark::Level::Warning; break;
        case QaLevel::Bad: m.level = report::QaMark::Level::Fail; break;
        case QaLevel::Unknown: break;
        }
        out << m;
    }
    return out;
}

}  // namespace nf::op
