// traceplotdrawing.h - the drawing helpers of TracePlot: tick steps and their labels, and a
// series drawn as polylines between its gaps.
//
// A plot can hold far more points than it has pixel columns (a simulated robot at 20x sends
// 400 samples a second); drawing every point costs the raster engine dearly. A series is
// therefore thinned to at most four points per column (the first, lowest, highest and last),
// which draws the same line as all of them would.
#ifndef SPOONFUL_APP_TRACEPLOTDRAWING_H
#define SPOONFUL_APP_TRACEPLOTDRAWING_H

#include <QPointF>
#include <QRect>
#include <QString>

class QPainter;

namespace spoonful {
namespace ui {

// A tick step of 1, 2 or 5 times a power of ten that cuts span into about `count` pieces.
double niceStep(double span, int count);
// A tick's number with as many decimals as the step needs, in the locale's way.
QString tickText(double v, double step);

// Where a plot's seconds [t0, t0 + window] and values [lo, hi] fall on the screen.
struct PlotFrame {
    QRect plot;
    double t0, window, lo, hi;
    double x(double t) const { return plot.left() + (t - t0) / window * plot.width(); }
    double y(double v) const { return plot.top() + (hi - v) / (hi - lo) * plot.height(); }
};

// Draws points [begin, end) (x in seconds, y the value; a NaN y is a gap) with the painter's
// pen, each run between gaps one polyline.
void drawThinnedRuns(QPainter &p, const QPointF *begin, const QPointF *end, const PlotFrame &frame);

} // namespace ui
} // namespace spoonful

#endif
