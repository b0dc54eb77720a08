// Min/max decimation of a time series to a plot's width: per pixel column the first, the
// lowest, the highest and the last point (in x order), so a one-sample spike survives and
// the line looks as it would with every point drawn, from at most ~4 points per column.
#pragma once

#include <QList>
#include <QPointF>

#include <cstddef>
#include <vector>

namespace nf::ui {

/// Indices (ascending) of the points to draw of x[0..n) (x ascending) for the range
/// [xMin, xMax] on `pixels` columns: at most 4 per column, plus the nearest point outside
/// each end so the line runs to the plot's edges. Points with a non-finite y are left out.
/// All points of the range are kept when there are no more than 4 per column; pixels < 1
/// counts as 1, and xMax <= xMin as one column.
std::vector<std::size_t> decimateMinMaxIndices(const double* x, const double* y, std::size_t n, double xMin,
                                               double xMax, int pixels);

/// The same points as (x, y * yScale): yScale converts units on the way (SI to display).
QList<QPointF> decimateMinMax(const double* x, const double* y, std::size_t n, double xMin, double xMax, int pixels,
                              double yScale = 1.0);

}  // namespace nf::ui
