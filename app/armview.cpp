// armview.cpp - see armview.h. The drawing itself is ArmDrawing's (armdrawing.cpp).
#include "armview.h"

#include <QEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace spoonful {
namespace ui {

ArmView::ArmView(QWidget *parent) : QWidget(parent)
{
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    setFocusPolicy(Qt::TabFocus);
    repaint_.setSingleShot(true);
    repaint_.setInterval(kFrameMs);
    connect(&repaint_, &QTimer::timeout, this, qOverload<>(&QWidget::update));
    retranslate();
}

void ArmView::retranslate()
{
    setAccessibleName(tr("Arm drawing"));
    setAccessibleDescription(tr("The arm seen from the side and from above, with the spoon and "
                                "the taught poses"));
    setToolTip(tr("Side view: the arm's own plane (reach against height). Top view: seen from "
                  "above. Faint dots are the taught poses."));
}

void ArmView::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    if (event->type() == QEvent::LanguageChange || event->type() == QEvent::PaletteChange ||
        event->type() == QEvent::EnabledChange)
        update();
    QWidget::changeEvent(event);
}

void ArmView::setCalibration(const Calibration &calibration)
{
    const Calibration c = calibration.valid() ? calibration : Calibration::defaults();
    if (c == calibration_)
        return;
    calibration_ = c;
    if (hasPose_)
        frames_ = forwardKinematics(pose_, calibration_);
    setMarkers(markerPoses_);
}

void ArmView::setPose(const ServoPose &pose)
{
    if (hasPose_ && pose == pose_)
        return; // the arm holds still: nothing to redo
    pose_ = pose;
    frames_ = forwardKinematics(pose_, calibration_);
    hasPose_ = true;
    // One frame per kFrameMs at most: the simulated robot can send 400 poses a second.
    if (!repaint_.isActive())
        repaint_.start();
}

void ArmView::clearPose()
{
    hasPose_ = false;
    update();
}

void ArmView::setTable(double inches)
{
    table_ = std::isfinite(inches) ? inches : qQNaN();
    update();
}

void ArmView::setMarkers(const QVector<Marker> &markers)
{
    markerPoses_ = markers;
    markers_.clear();
    for (const Marker &m : markers)
        if (m.slot < proto::kSlots)
            markers_.push_back({m.slot, forwardKinematics(m.pose, calibration_)});
    update();
}

Eigen::Vector3d ArmView::markerTip(int index) const
{
    if (index < 0 || index >= markers_.size())
        return Eigen::Vector3d::Constant(qQNaN());
    return markers_[index].frames.tip;
}

QString ArmView::markerLabel(int index) const
{
    if (index < 0 || index >= markers_.size())
        return QString();
    return slotLabel(markers_[index].slot);
}

QString ArmView::slotLabel(uint8_t slot)
{
    if (slot == proto::kSlotRest)
        return tr("rest");
    if (slot == proto::kSlotMouth)
        return tr("mouth");
    const int bowl = (slot - 2) / proto::kPhases + 1;
    switch ((slot - 2) % proto::kPhases) {
    case proto::Approach: return tr("bowl %1 approach").arg(bowl);
    case proto::Dip: return tr("bowl %1 dip").arg(bowl);
    case proto::Scoop: return tr("bowl %1 scoop").arg(bowl);
    default: return tr("bowl %1 lift").arg(bowl);
    }
}

// Rest, mouth and the dip and lift of each bowl carry labels; approach and scoop are dots only,
// so the drawing does not drown in text.
bool ArmView::labelled(uint8_t slot)
{
    if (slot < 2)
        return true;
    const int phase = (slot - 2) % proto::kPhases;
    return phase == proto::Dip || phase == proto::Lift;
}

QSize ArmView::sizeHint() const
{
    const QFontMetrics fm = fontMetrics();
    return QSize(fm.averageCharWidth() * 70, fm.height() * 16);
}

// Room for the two views' pose names side by side; the arm row fits 1280 x 800 with 125 % text
// in French (36 characters did not).
QSize ArmView::minimumSizeHint() const
{
    const QFontMetrics fm = fontMetrics();
    return QSize(fm.averageCharWidth() * 33, fm.height() * 10);
}

void ArmView::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QPalette pal = palette();
    p.fillRect(rect(), pal.color(QPalette::Base));
    p.setPen(pal.color(QPalette::Mid));
    p.drawRect(QRectF(rect()).adjusted(0.5, 0.5, -0.5, -0.5));

    const QFontMetrics fm = fontMetrics();
    const double gap = fm.averageCharWidth() * 2;
    const QRectF all = QRectF(rect()).adjusted(gap / 2, gap / 4, -gap / 2, -gap / 4);
    QRectF side, top;
    if (all.width() >= all.height() * 1.3) {
        const double w = (all.width() - gap) * 0.58;
        side = QRectF(all.left(), all.top(), w, all.height());
        top = QRectF(side.right() + gap, all.top(), all.width() - w - gap, all.height());
    } else {
        const double h = (all.height() - gap) * 0.55;
        side = QRectF(all.left(), all.top(), all.width(), h);
        top = QRectF(all.left(), side.bottom() + gap, all.width(), all.height() - h - gap);
    }
    p.setPen(pal.color(QPalette::Midlight));
    p.drawLine(QPointF(top.left() - gap / 2, top.top()), QPointF(top.left() - gap / 2, top.bottom()));
    const ArmDrawing drawing{pal, fontMetrics(), frames_, hasPose_, table_, markers_};
    drawing.paintSide(p, side);
    drawing.paintTop(p, top);
    if (hasFocus()) {
        p.setPen(QPen(pal.color(QPalette::Highlight), 2, Qt::DotLine));
        p.setBrush(Qt::NoBrush);
        p.drawRect(QRectF(rect()).adjusted(1, 1, -1, -1));
    }
}

void ArmView::focusInEvent(QFocusEvent *event)
{
    update();
    QWidget::focusInEvent(event);
}

void ArmView::focusOutEvent(QFocusEvent *event)
{
    update();
    QWidget::focusOutEvent(event);
}

} // namespace ui
} // namespace spoonful
