// armview.h - the arm drawn from forward kinematics: a side view and a top view.
//
// The side view is the arm's own vertical plane (r, the horizontal distance along the way the
// base faces, against z above the table); the top view is the x-y plane of the base frame.
// Both show the links base - shoulder - elbow - wrist, the spoon (wrist to tip) drawn apart
// from the arm, the table plane, and the taught poses as faint labelled spoon tips. Every
// position comes from core forwardKinematics() under the robot's calibration; the view only
// projects and scales it to fit (ArmDrawing). Colours come from the palette.
#ifndef SPOONFUL_APP_ARMVIEW_H
#define SPOONFUL_APP_ARMVIEW_H

#include <QTimer>
#include <QVector>
#include <QWidget>

#include "armdrawing.h"
#include "armgeometry.h"

namespace spoonful {
namespace ui {

class ArmView : public QWidget {
    Q_OBJECT
public:
    // A taught pose shown as a ghost tip, labelled by its slot (rest, mouth, bowl phases).
    struct Marker {
        uint8_t slot = 0;
        ServoPose pose{};
    };

    explicit ArmView(QWidget *parent = nullptr);

    // Everything below recomputes what is drawn; an invalid calibration falls back to the
    // defaults (the robot checks its own, so this only happens before the first sync).
    void setCalibration(const Calibration &calibration);
    const Calibration &calibration() const { return calibration_; }
    void setPose(const ServoPose &pose);
    void clearPose();
    void setTable(double inches); // NaN: no table line
    void setMarkers(const QVector<Marker> &markers);

    // What is drawn now, for tests and for the panel's numbers.
    bool hasPose() const { return hasPose_; }
    const ServoPose &pose() const { return pose_; }
    const ArmFrames &frames() const { return frames_; }
    // NaN while no pose has been seen.
    Eigen::Vector3d tipPosition() const
    {
        return hasPose_ ? frames_.tip : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    }
    double table() const { return table_; }
    int markerCount() const { return markers_.size(); }
    Eigen::Vector3d markerTip(int index) const;
    QString markerLabel(int index) const;

    // A slot's name as the drawing labels it; which slots carry a label at all.
    static QString slotLabel(uint8_t slot);
    static bool labelled(uint8_t slot);

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent *event) override;
    void changeEvent(QEvent *event) override;
    void focusInEvent(QFocusEvent *event) override;
    void focusOutEvent(QFocusEvent *event) override;

private:
    void retranslate();

    static constexpr int kFrameMs = 33; // up to 30 frames a second: every real sample drawn
    QTimer repaint_;
    Calibration calibration_ = Calibration::defaults();
    ServoPose pose_{};
    ArmFrames frames_{};
    bool hasPose_ = false;
    double table_ = 0.0;
    QVector<Marker> markerPoses_;
    QVector<ArmGhost> markers_;
};

} // namespace ui
} // namespace spoonful

#endif
