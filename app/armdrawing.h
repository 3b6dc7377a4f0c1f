// armdrawing.h - how ArmView draws the arm: the side view, the top view and the scale bar.
//
// Kept apart from the widget so that what is drawn (the frames of one forward-kinematics
// solution, the table, the taught poses) and how it is projected and scaled to fit can be read
// on their own. Everything is in inches in the base frame; colours come from the palette.
#ifndef SPOONFUL_APP_ARMDRAWING_H
#define SPOONFUL_APP_ARMDRAWING_H

#include <QFontMetrics>
#include <QPalette>
#include <QVector>

#include "armgeometry.h"

class QPainter;
class QRectF;

namespace spoonful {
namespace ui {

// A taught pose as drawn: its slot and where forward kinematics puts the arm for it.
struct ArmGhost {
    uint8_t slot;
    ArmFrames frames;
};

struct ArmDrawing {
    const QPalette &palette;
    QFontMetrics fm;
    const ArmFrames &frames;
    bool hasPose;       // false: only the base, table and ghosts, and a waiting note
    double table;       // NaN: no table line
    const QVector<ArmGhost> &ghosts;

    void paintSide(QPainter &p, const QRectF &area) const; // the arm's own vertical plane
    void paintTop(QPainter &p, const QRectF &area) const;  // seen from above
    void paintScale(QPainter &p, const QRectF &area, double scale) const;
};

} // namespace ui
} // namespace spoonful

#endif
