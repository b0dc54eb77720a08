#include "ui/plot/decimate.h"

#include <algorithm>
#include <cmath>

namespace nf::ui {

namespace {

// Calls keep(i) for each kept index, ascending. One pass over the range, no allocation.
template <class Keep>
void visit(const double* x, const double* y, std::size_t n, double xMin, double xMax, int pixels, Keep&& keep) {
    if (n == 0 || x == nullptr || y == nullptr) return;
    const auto lo = static_cast<std::size_t>(std::lower_bound(x, x + n, xMin) - x);
    const auto hi = std::max(lo, static_cast<std::size_t>(std::upper_bound(x, x + n, xMax) - x));
    const auto keepFinite = [&](std::size_t i) {
        if (std::isfinite(y[i])) keep(i);
    };
    if (lo > 0) keepFinite(lo - 1);
    const int columns = std::max(pixels, 1);
    if (hi > lo && hi - lo <= 4 * static_cast<std::size_t>(columns)) {
        for (std::size_t i = lo; i < hi; ++i) keepFinite(i);
    } else if (hi > lo) {
        const double scale = xMax > xMin ? columns / (xMax - xMin) : 0.0;
        long column = -1;
        std::size_t first = 0, low = 0, high = 0, last = 0;
        bool open = false;
        const auto flush = [&] {
            if (!open) return;
            // The four in x order, each once.
            std::size_t k[4] = {first, low, high, last};
            std::sort(k, k + 4);
            for (int j = 0; j < 4; ++j)
                if (j == 0 || k[j] != k[j - 1]) keep(k[j]);
            open = false;
        };
        for (std::size_t i = lo; i < hi; ++i) {
            if (!std::isfinite(y[i])) continue;
            const long c = std::min<long>(columns - 1, static_cast<long>((x[i] - xMin) * scale));
            if (c != column || !open) {
                flush();
                column = c;
                first = low = high = last = i;
                open = true;
                continue;
            }
            if (y[i] < y[low]) low = i;
            if (y[i] > y[high]) high = i;
            last = i;
        }
        flush();
    }
    if (hi < n) keepFinite(hi);
}

}  // namespace

std::vector<std::size_t> decimateMinMaxIndices(const double* x, const double* y, std::size_t n, double xMin,
                                               double xMax, int pixels) {
    std::vector<std::size_t> out;
    visit(x, y, n, xMin, xMax, pixels, [&](std::size_t i) { out.push_back(i); });
    return out;
}

QList<QPointF> decimateMinMax(const double* x, const double* y, std::size_t n, double xMin, double xMax, int pixels,
                              double yScale) {
    QList<QPointF> out;
    out.reserve(
        static_cast<qsizetype>(std::min<std::size_t>(n, 4 * static_cast<std::size_t>(std::max(pixels, 1)) + 2)));
    visit(x, y, n, xMin, xMax, pixels, [&](std::size_t i) { out.append(QPointF(x[i], y[i] * yScale)); });
    return out;
}

}  // namespace nf::ui
