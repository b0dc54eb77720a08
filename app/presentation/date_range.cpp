#include "app/presentation/date_range.h"

#include <QCoreApplication>
#include <QLocale>

namespace nf::op {
namespace {

struct DateRangeText {
    Q_DECLARE_TR_FUNCTIONS(nf::op::DateRange)
};

}  // namespace

QString setCreatedDays(const DayRange& range, const QTimeZone& zone, archive::SessionFilter& filter) {
    if (range.first.isValid() && range.last.isValid() && range.first > range.last)
        return DateRangeText::tr("the first day (%1) is after the last day (%2)")
            .arg(QLocale().toString(range.first, QLocale::ShortFormat),
                 QLocale().toString(range.last, QLocale::ShortFormat));
    // startOfDay() also holds where a zone skips midnight (a daylight-saving change at 00:00).
    filter.fromUtc = range.first.isValid() ? range.first.startOfDay(zone).toUTC() : QDateTime();
    filter.toUtc = range.last.isValid() ? range.last.addDays(1).startOfDay(zone).toUTC() : QDateTime();
    return {};
}

}  // namespace nf::op
