// livepanel.h - what the caregiver watches while the robot works.
//
// Fed by the RobotClient's 20 Hz telemetry and its mirror of the robot's settings: the feeding
// cycle's state in words, the bowl and food of the current spoonful, presence, sensor health,
// unsaved settings and a store fault; the ZX distance as a scrolling plot with the presence
// threshold; the joint angles as numbers and gauges; the arm drawn from forward kinematics with
// the taught poses; and the spoon's x, y, z over time (the paper's Figure 6). Each sample only
// appends points and updates labels, so keeping up with telemetry stays cheap. Without a robot
// everything is greyed out under a "No robot connected" banner.
// The readings in words are their own widgets (CycleReadout, JointReadout, in livereadouts.h),
// speaking in this panel's translation context (LivePanel::tr); the panel keeps the banner,
// the plots, the arm drawing and the history control, and feeds them all. At the top, the state
// at a glance: its kind in colour (StateBadge: ready, moving, at the mouth, held, fault), the
// words that are true to where the arm is, and the cycle's phases as steps with the time to
// the mouth (robotstate.h). Beside the arm, the latest input events (a switch press, a filtered
// bounce, a swipe) and the simulated robot's switches and sensor to try them (inputeventsview.h).
// Beside the plots, the simulated robot's person and faults to rehearse with (rehearsebox.h).
#ifndef SPOONFUL_APP_LIVEPANEL_H
#define SPOONFUL_APP_LIVEPANEL_H

#include <QElapsedTimer>
#include <QWidget>

#include "protocol.h"

class QLabel;
class QSpinBox;
class QSplitter;
class QVBoxLayout;

namespace spoonful {

class Connection;

namespace ui {

class ArmView;
class CycleReadout;
class CycleSteps;
class InputEventsView;
class RehearseBox;
class StateBadge;
class JointReadout;
class TracePlot;

class LivePanel : public QWidget {
    Q_OBJECT
public:
    explicit LivePanel(spoonful::Connection *connection, QWidget *parent = nullptr);
    ~LivePanel() override;

    // One telemetry sample taken at `seconds` on the plots' clock (non-decreasing). The plots run
    // on the robot's time, counted in samples at the rate the client asks for (20 Hz): a
    // simulated robot run faster than real time still plots in its own seconds, and samples
    // that arrive in a burst after a hiccup of the link are not squeezed together. Tests and
    // benchmarks call this directly with their own times.
    void addSample(const spoonful::proto::Telemetry &sample, double seconds);

    // The plots' history, in seconds; a preference ("live/window").
    int windowSeconds() const;
    void setWindowSeconds(int seconds);

    ArmView *armView() const { return armView_; }
    TracePlot *distancePlot() const { return distancePlot_; }
    TracePlot *spoonPlot() const { return spoonPlot_; }
    StateBadge *stateBadge() const { return stateBadge_; }
    CycleSteps *cycleSteps() const { return steps_; }
    InputEventsView *inputEvents() const { return inputEvents_; }
    RehearseBox *rehearseBox() const { return rehearse_; }
    QString stateWords() const;

    // The cycle state in the caregiver's words.
    static QString stateText(spoonful::proto::State state);
    // The state is part of a spoonful (scooping to returning).
    static bool inCycle(spoonful::proto::State state);

protected:
    void changeEvent(QEvent *event) override;

private:
    // The groups, top to bottom, and the sizes kept (livepanel_layout.cpp).
    void buildBanner(QVBoxLayout *outer);
    void buildGlance(QVBoxLayout *content);
    QSplitter *buildArmRow();
    QSplitter *buildPlotRow();
    void buildHistory();
    void restoreLayout();
    void watchRobot();
    void onStatus();
    void onRobotState();
    void retranslate();
    void refreshBanner();
    void refreshReadings();

    Connection *connection_;
    double robotSeconds_ = 0.0; // the plots' clock
    QElapsedTimer offline_;     // since the robot went away
    bool ready_ = false;
    proto::Telemetry last_{};
    bool haveSample_ = false;
    bool plotInMillimetres_ = false; // the unit of the spoon plot's points
    bool cycleSeen_ = false; // a spoonful was seen since the robot connected

    QLabel *banner_ = nullptr;
    StateBadge *stateBadge_ = nullptr;
    QLabel *stateWords_ = nullptr;
    CycleSteps *steps_ = nullptr;
    QLabel *bannerDetail_ = nullptr;
    QWidget *content_ = nullptr;
    QSplitter *rows_ = nullptr;
    QSplitter *armSplit_ = nullptr;
    QSplitter *plotSplit_ = nullptr;

    CycleReadout *cycle_ = nullptr;
    JointReadout *joints_ = nullptr;
    InputEventsView *inputEvents_ = nullptr; // what the switches and the gesture sensor did
    RehearseBox *rehearse_ = nullptr;        // the simulated robot's person and faults

    ArmView *armView_ = nullptr;
    TracePlot *distancePlot_ = nullptr;
    QLabel *distance_ = nullptr;
    TracePlot *spoonPlot_ = nullptr;
    QLabel *spoonPosition_ = nullptr;
    QLabel *windowLabel_ = nullptr;
    QSpinBox *window_ = nullptr;
};

} // namespace ui
} // namespace spoonful

#endif
