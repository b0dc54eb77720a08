#include "app/presentation/quality.h"

#include <QCoreApplication>

#include <cmath>

#include "core/analysis.h"
#include "core/units.h"

namespace nf::op {
namespace {

// The checks' texts, in the translation context "nf::op::Quality". A class that only declares
// tr() (rather than a free tr() helper) so that lupdate files the strings under that context.
struct Quality {
    Q_DECLARE_TR_FUNCTIONS(nf::op::Quality)
};

// The checks in the order they are shown; one list, so that a panel can name them before any
// session has ended (it once showed a light without a name for a check added later).
enum class Check {
    EarthRate,
    Residual,
    EncoderNoise,
    Sigma,
    Implausible,
    Turntable,
    Harmonics,
    Dropped,
    RateStability,
    Tilt,
    Count
};

QaCheck blankCheck(Check which) {
    switch (which) {
    case Check::EarthRate: return {QStringLiteral("earth_rate"), Quality::tr("Earth rate"), {}, QaLevel::Unknown, {}};
    case Check::Residual: return {QStringLiteral("residual"), Quality::tr("Residuals"), {}, QaLevel::Unknown, {}};
    case Check::EncoderNoise:
        return {QStringLiteral("encoder_noise"), Quality::tr("Encoder noise"), {}, QaLevel::Unknown, {}};
    case Check::Sigma: return {QStringLiteral("sigma"), Quality::tr("Sigma"), {}, QaLevel::Unknown, {}};
    case Check::Implausible:
        return {QStringLiteral("implausible"), Quality::tr("Implausible data"), {}, QaLevel::Unknown, {}};
    case Check::Turntable:
        return {QStringLiteral("turntable"), Quality::tr("Turntable error"), {}, QaLevel::Unknown, {}};
    case Check::Harmonics:
        return {QStringLiteral("harmonics"), Quality::tr("Encoder harmonics"), {}, QaLevel::Unknown, {}};
    case Check::Dropped: return {QStringLiteral("dropped"), Quality::tr("Dropped samples"), {}, QaLevel::Unknown, {}};
    case Check::RateStability:
        return {QStringLiteral("rate_stability"), Quality::tr("Table rate"), {}, QaLevel::Unknown, {}};
    case Check::Tilt: return {QStringLiteral("tilt"), Quality::tr("Level tilt"), {}, QaLevel::Unknown, {}};
    case Check::Count: break;
    }
    return {};
}

QaLevel judge(double value, double warnAbove, double badAbove) {
    if (!std::isfinite(value)) return QaLevel::Unknown;
    return value > badAbove ? QaLevel::Bad : value > warnAbove ? QaLevel::Warning : QaLevel::Good;
}

}  // namespace

QList<QaCheck> blankQualityChecks() {
    QList<QaCheck> out;
    for (int i = 0; i < static_cast<int>(Check::Count); ++i) out.append(blankCheck(static_cast<Check>(i)));
    return out;
}

QList<QaCheck> qualityChecks(const session::SessionOutcome& o, double meanTilt_rad, double latitude_rad,
                             const QualityLimits& limits, const HarmonicSeries& calibration) {
    QList<QaCheck> out;
    const FindResult& r = o.rejected ? *o.rejected : o.result;
    Site site;
    site.latitude_rad = latitude_rad;

    // Earth rate: the fitted horizontal Earth-rate vector over w_ie cos L cos theta. Its
    // statistical scatter is about sigma_phi (well under 1 %), so a few percent off means the
    // model is wrong: latitude, tilt or scale factor of the profile, or a base that moved.
    QaCheck earth = blankCheck(Check::EarthRate);
    if (r.valid) {
        const double off = std::abs(r.earthRateRatio - 1.0);
        earth.value = QString::number(r.earthRateRatio, 'f', 3);
        earth.level = judge(off, limits.earthRateWarning, limits.earthRateTolerance);
        earth.advice =
            earth.level == QaLevel::Good
                ? Quality::tr("The measured horizontal Earth rate is %1 % of the expected value: the model fits.")
                      .arg(r.earthRateRatio * 100.0, 0, 'f', 1)
                : Quality::tr(
                      "The measured horizontal Earth rate is %1 % of the expected value. Check the site "
                      "latitude and the instrument profile (tilt, scale factor); make sure the base did "
                      "not move (vehicle, wind, people) during the session, then repeat it.")
                      .arg(r.earthRateRatio * 100.0, 0, 'f', 1);
    } else {
        earth.advice = Quality::tr("No result yet.");
    }
    out << earth;

    // Residual RMS per increment against the model's floor: pulse quantisation (the difference
    // of two readings, each uniform over one pulse: Q^2/6), the encoder's reading noise (the
    // difference of two readings seen through sin(theta): 2*(sin(theta)*sigma_e)^2) plus white
    // noise N^2*dt.
    QaCheck res = blankCheck(Check::Residual);
    if (r.valid && o.instrument.sample_rate_hz > 0) {
        const double expected = residualFloor(o.instrument, r.noiseArw_rad_sqrt_s, r.encoderNoise_rad);
        const double ratio = expected > 0 ? r.residualRms_rad / expected : NAN;
        res.value = QString::fromStdString(units::formatAngle(r.residualRms_rad, units::AngleUnit::Arcsec, 3));
        res.level = judge(ratio, limits.residualWarning, limits.residualFactor);
        res.advice =
            res.level == QaLevel::Good
                ? Quality::tr("Residual RMS %1 per sample, as expected from the pulse quantisation and the gyro noise.")
                      .arg(res.value)
                : Quality::tr(
                      "Residual RMS %1 per sample is %2 times what quantisation and gyro noise explain: "
                      "vibration, a table-rate ripple or a disturbed base. Look at the residual plot, "
                      "remove the disturbance and repeat the session.")
                      .arg(res.value)
                      .arg(ratio, 0, 'f', 1);
    } else {
        res.advice = Quality::tr("No result yet.");
    }
    out << res;

    // Encoder reading noise, measured from the angle record (the estimator's second
    // differences). The estimator and its sigma account for it; up to 5" per reading (a 2^16
    // encoder's resolution) it costs little against the gyro, beyond that it may dominate.
    QaCheck enc = blankCheck(Check::EncoderNoise);
    if (r.valid) {
        const double arcsec = units::radToArcsec(r.encoderNoise_rad);
        enc.value = QString::fromStdString(units::formatAngle(r.encoderNoise_rad, units::AngleUnit::Arcsec, 2));
        enc.level = judge(arcsec, 5.0, 20.0);
        enc.advice = enc.level == QaLevel::Good
                         ? Quality::tr("The table angle reads with %1 of noise per sample; the result allows for it.")
                               .arg(enc.value)
                         : Quality::tr(
                               "The table angle reads with %1 of noise per sample: a coarse or noisy encoder, "
                               "or electrical noise on its signal. The result and its sigma allow for it, but a "
                               "longer session or a better encoder reading would shrink it.")
                               .arg(enc.value);
    } else {
        enc.advice = Quality::tr("No result yet.");
    }
    out << enc;

    // Sigma against the plan: the Cramer-Rao sigma of the instrument's nominal ARW over the
    // data used. Far above it, the gyro is noisier than its profile says or the data are
    // disturbed, and the sigma itself is not to be trusted.
    QaCheck sig = blankCheck(Check::Sigma);
    const double planned = plannedSigma(r, site, o.instrument);
    if (r.valid && planned > 0) {
        const double ratio = r.sigma_rad / planned;
        sig.value = QStringLiteral("%1×").arg(ratio, 0, 'f', 2);
        sig.level = judge(ratio, limits.sigmaWarning, limits.sigmaFactor);
        sig.advice = sig.level == QaLevel::Good
                         ? Quality::tr("Sigma is %1 times the planned %2, as the instrument profile predicts.")
                               .arg(ratio, 0, 'f', 2)
                               .arg(QString::fromStdString(units::formatAngle(planned, units::AngleUnit::Arcsec, 1)))
                         : Quality::tr(
                               "Sigma is %1 times the planned %2 (red above %3 times): the gyro is noisier than "
                               "its profile says, or the session was disturbed. Check the instrument profile's "
                               "ARW and the base, then repeat the session.")
                               .arg(ratio, 0, 'f', 2)
                               .arg(QString::fromStdString(units::formatAngle(planned, units::AngleUnit::Arcsec, 1)))
                               .arg(limits.sigmaFactor, 0, 'f', 1);
    } else {
        sig.advice =
            r.valid ? Quality::tr("The instrument profile gives no ARW, so there is no planned sigma to compare with.")
                    : Quality::tr("No result yet.");
    }
    out << sig;

    // Implausible increments: gyro counts no instrument can produce (a corrupt value that
    // passed the link's checksum). Each is left out as a gap, so the result does not use them;
    // any at all means a link or a recording to look at.
    QaCheck spikes = blankCheck(Check::Implausible);
    if (o.link.samples > 0) {
        spikes.value = QString::number(o.link.implausible);
        spikes.level = o.link.implausible == 0 ? QaLevel::Good : QaLevel::Warning;
        spikes.advice = o.link.implausible == 0
                            ? Quality::tr("Every gyro increment was physically possible.")
                            : Quality::tr(
                                  "%1 gyro increments were physically impossible (a corrupt value) and were left "
                                  "out as gaps. Check the cable and the board; if it recurs, the board's "
                                  "counter or link is faulty.")
                                  .arg(o.link.implausible);
    } else {
        spikes.advice = Quality::tr("No samples yet.");
    }
    out << spikes;

    // The turntable's periodic error: its first harmonic biases a one-direction session by
    // up to A*tan(theta)*Omega/(w_ie cos L) (paper eq. 11), which sigma does not include.
    // Compensation removes it, a reversal cancels it; otherwise say so, with the bound the
    // loaded calibration predicts.
    QaCheck table = blankCheck(Check::Turntable);
    if (r.valid) {
        if (o.compensated) {
            table.level = QaLevel::Good;
            table.value = Quality::tr("compensated");
            table.advice = Quality::tr("The turntable's angle error was compensated with the loaded calibration.");
        } else if (r.reversal) {
            table.level = QaLevel::Good;
            table.value = Quality::tr("reversal");
            table.advice = Quality::tr("The reversal cancels the first harmonic of the turntable's angle error.");
        } else {
            table.level = QaLevel::Warning;
            const double omega = o.instrument.table_rate_rad_s;
            if (!calibration.empty() && omega > 0) {
                const double bound = predictedMaxBias(calibration, latitude_rad, o.instrument.tilt_rad, omega);
                table.value = Quality::tr("up to %1")
                                  .arg(QString::fromStdString(units::formatAngle(bound, units::AngleUnit::Arcsec, 0)));
                table.advice = Quality::tr(
                                   "Not compensated and no reversal: sigma does not include the turntable's "
                                   "periodic error, which the loaded calibration predicts biases this azimuth "
                                   "by up to %1. Tick Compensate, or run a reversal.")
                                   .arg(QString::fromStdString(units::formatAngle(bound, units::AngleUnit::Arcsec, 0)));
            } else {
                table.value = Quality::tr("not included");
                table.advice = Quality::tr(
                    "Not compensated and no reversal: sigma does not include the turntable's "
                    "periodic error, and without a calibration its bias is unknown. Load the "
                    "turntable's calibration and compensate, or run a reversal.");
            }
        }
    } else {
        table.advice = Quality::tr("No result yet.");
    }
    out << table;

    // Encoder harmonics k >= 2 in the residuals (core/turntable_harmonics.h): structure at k
    // times the table rate that the noise cannot explain, at a false-alarm rate of 1e-3. It
    // means the turntable's angle error is not (or wrongly) compensated. One direction without
    // compensation then carries its first harmonic too, up to about 1 degree: red.
    QaCheck harm = blankCheck(Check::Harmonics);
    const TurntableHarmonicsVerdict& h = o.harmonics;
    if (r.valid && h.tested) {
        if (!h.significant) {
            harm.level = QaLevel::Good;
            harm.value = Quality::tr("none");
            harm.advice = Quality::tr("No turntable angle-error harmonic stands out of the residual noise.");
        } else {
            const QString amp =
                QString::fromStdString(units::formatAngle(h.strongestAmplitude_rad, units::AngleUnit::Arcsec, 2));
            harm.level = !o.compensated && !r.reversal ? QaLevel::Bad : QaLevel::Warning;
            harm.value = Quality::tr("k = %1: %2").arg(h.strongestOrder).arg(amp);
            harm.advice = Quality::tr(
                              "The residuals carry the turntable's angle error at %1 times the table rate "
                              "(%2, far above the noise): the turntable is not calibrated, or the loaded "
                              "calibration is not its own. Sigma does not include this error. Calibrate "
                              "the turntable (Tools ▸ Calibrate) and compensate, or run a reversal.")
                              .arg(h.strongestOrder)
                              .arg(amp);
        }
    } else {
        harm.advice = r.valid ? Quality::tr("Too little data at a steady rate to test for turntable harmonics.")
                              : Quality::tr("No result yet.");
    }
    out << harm;

    // Dropped samples: the estimator bridges gaps exactly (the counters are cumulative), so a
    // few cost nothing; many mean a link that cannot keep up.
    QaCheck drop = blankCheck(Check::Dropped);
    const double total = static_cast<double>(o.link.samples + o.link.dropped);
    if (total > 0) {
        const double fraction = static_cast<double>(o.link.dropped) / total;
        drop.value = QStringLiteral("%1 (%2 %)").arg(o.link.dropped).arg(fraction * 100.0, 0, 'f', 3);
        drop.level = o.link.dropped == 0 ? QaLevel::Good : judge(fraction, 0.0, 0.01);
        drop.advice = o.link.dropped == 0
                          ? Quality::tr("No sample was lost on the link.")
                          : Quality::tr(
                                "%1 samples were lost in %2 gaps. The result accounts for them, but a link that "
                                "drops data is unreliable: use a shorter cable or a better USB adapter, set the "
                                "adapter's latency timer to 1 ms, and close other programs using the port.")
                                .arg(o.link.dropped)
                                .arg(o.link.gaps);
    } else {
        drop.advice = Quality::tr("No samples yet.");
    }
    out << drop;

    // Table-rate stability: rms relative deviation over 0.2 s windows. A ripple couples the
    // encoder error into the Earth signal; a few tenths of a percent is a healthy drive.
    QaCheck rate = blankCheck(Check::RateStability);
    if (o.rateStability > 0 || total > 0) {
        rate.value = QStringLiteral("%1 %").arg(o.rateStability * 100.0, 0, 'f', 3);
        rate.level = judge(o.rateStability, 0.002, 0.01);
        rate.advice = rate.level == QaLevel::Good
                          ? Quality::tr("The table turned at a steady rate.")
                          : Quality::tr(
                                "The table rate varied by %1 % rms. Check the turntable drive and its load, "
                                "and that nothing rubs against the rotating part.")
                                .arg(o.rateStability * 100.0, 0, 'f', 2);
    } else {
        rate.advice = Quality::tr("No samples yet.");
    }
    out << rate;

    // Level tilt of the rotation axis: its azimuth error grows with tan(L); 20" of tilt at
    // mid latitudes is already comparable to a good session's sigma.
    QaCheck tilt = blankCheck(Check::Tilt);
    if (std::isfinite(meanTilt_rad) && total > 0) {
        const double effect = meanTilt_rad * std::abs(std::tan(latitude_rad));
        tilt.value = QString::fromStdString(units::formatAngle(meanTilt_rad, units::AngleUnit::Arcsec, 1));
        tilt.level = judge(meanTilt_rad, units::arcsecToRad(20.0), units::arcsecToRad(120.0));
        tilt.advice =
            tilt.level == QaLevel::Good
                ? Quality::tr("The base is level (tilt %1).").arg(tilt.value)
                : Quality::tr(
                      "The rotation axis is tilted by %1, which can move the azimuth by about %2 at this "
                      "latitude. Level the base with its footscrews and repeat the session.")
                      .arg(tilt.value, QString::fromStdString(units::formatAngle(effect, units::AngleUnit::Arcsec, 0)));
    } else {
        tilt.advice = Quality::tr("No samples yet.");
    }
    out << tilt;
    return out;
}

QaLevel worstLevel(const QList<QaCheck>& checks) {
    QaLevel worst = QaLevel::Unknown;
    auto rank = [](QaLevel l) {
        return l == QaLevel::Unknown ? 0 : l == QaLevel::Good ? 1 : l == QaLevel::Warning ? 2 : 3;
    };
    for (const QaCheck& c : checks)
        if (rank(c.level) > rank(worst)) worst = c.level;
    return worst;
}

}  // namespace nf::op
