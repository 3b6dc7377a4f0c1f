// livepanel.cpp - see livepanel.h. The flow: samples, readings, banner, words; the widgets are
// built in livepanel_layout.cpp.
#include "livepanel.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QSettings>
#include <QSpinBox>
#include <QSplitter>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include "armgeometry.h"
#include "armview.h"
#include "connection.h"
#include "livepanel_p.h"
#include "livereadouts.h"
#include "profile.h"
#include "robotstate.h"
#include "traceplot.h"

namespace spoonful {
namespace ui {

namespace {

// The robot's own calibration; the defaults while the mirror holds none that is usable.
Calibration robotCalibration(const Settings &s)
{
    Calibration c = calibrationOf(s);
    return c.valid() ? c : Calibration::defaults();
}

} // namespace

LivePanel::LivePanel(Connection *connection, QWidget *parent) : QWidget(parent), connection_(connection)
{
    setObjectName(QStringLiteral("livePanel"));
    // The groups, top to bottom (livepanel_layout.cpp).
    auto *outer = new QVBoxLayout(this);
    buildBanner(outer);
    content_ = new QWidget(this);
    content_->setObjectName(QStringLiteral("liveContent"));
    outer->addWidget(content_, 1);
    auto *contentLayout = new QVBoxLayout(content_);
    contentLayout->setContentsMargins(0, 0, 0, 0);
    buildGlance(contentLayout);
    rows_ = new live::RowsSplitter(content_);
    rows_->setObjectName(QStringLiteral("liveRows"));
    rows_->setChildrenCollapsible(false);
    contentLayout->addWidget(rows_, 1);
    rows_->addWidget(buildArmRow());
    rows_->addWidget(buildPlotRow());
    rows_->setStretchFactor(0, 3);
    rows_->setStretchFactor(1, 2);
    buildHistory();
    restoreLayout();
    connect(window_, &QSpinBox::valueChanged, this, &LivePanel::setWindowSeconds);

    retranslate();
    watchRobot();
    onStatus();
}

void LivePanel::watchRobot()
{
    if (!connection_)
        return;
    RobotClient *client = connection_->client();
    connect(client, &RobotClient::statusChanged, this, &LivePanel::onStatus);
    connect(client, &RobotClient::stateChanged, this, &LivePanel::onRobotState);
    connect(client, &RobotClient::synced, this, &LivePanel::onRobotState);
    connect(client, &RobotClient::telemetryReceived, this, [this](const proto::Telemetry &t) {
        if (!ready_)
            return; // before the sync the calibration is not known yet
        robotSeconds_ += 1.0 / proto::kTelemetryDefaultHz;
        addSample(t, robotSeconds_);
    });
    connect(connection_, &Connection::problem, this, &LivePanel::refreshBanner);
}

int LivePanel::windowSeconds() const { return window_->value(); }

QString LivePanel::stateWords() const { return stateWords_->text(); }

void LivePanel::setWindowSeconds(int seconds)
{
    seconds = std::clamp(seconds, live::kMinWindow, live::kMaxWindow);
    if (window_->value() != seconds)
        window_->setValue(seconds); // comes back here through valueChanged
    distancePlot_->setWindow(seconds);
    spoonPlot_->setWindow(seconds);
    live::preferences().setValue(QStringLiteral("live/window"), seconds);
}

bool LivePanel::inCycle(proto::State s)
{
    switch (s) {
    case proto::State::Scooping:
    case proto::State::Carrying:
    case proto::State::Approaching:
    case proto::State::AtMouth:
    case proto::State::Eating:
    case proto::State::Returning:
        return true;
    default:
        return false;
    }
}

QString LivePanel::stateText(proto::State state)
{
    switch (state) {
    case proto::State::Starting: return tr("Starting");
    case proto::State::Idle: return tr("Idle");
    case proto::State::Jogging: return tr("Jogging");
    case proto::State::Moving: return tr("Moving");
    case proto::State::Scooping: return tr("Scooping");
    case proto::State::Carrying: return tr("Carrying");
    case proto::State::Approaching: return tr("Approaching");
    case proto::State::AtMouth: return tr("At the mouth (waiting)");
    case proto::State::Eating: return tr("Eating");
    case proto::State::Returning: return tr("Returning");
    case proto::State::Held: return tr("Held");
    }
    return tr("Unknown state");
}

void LivePanel::onStatus()
{
    const bool ready = connection_ && connection_->client()->status() == RobotClient::Status::Ready;
    if (ready_ && !ready) {
        // The link went away: the lines break here instead of bridging the silence.
        distancePlot_->breakAll(robotSeconds_);
        spoonPlot_->breakAll(robotSeconds_);
        offline_.start();
    }
    if (ready && !ready_) {
        cycleSeen_ = false; // a new session: the bowl bits say nothing about this one yet
        // The time without a robot shows as a gap of its length (at most a window's).
        if (offline_.isValid())
            robotSeconds_ += std::min(offline_.elapsed() / 1000.0, double(window_->value()));
        offline_.invalidate();
    }
    ready_ = ready;
    // The readings grey out without a robot; the plots' history, a preference in the cycle
    // readout's corner, stays settable.
    for (QWidget *w : {static_cast<QWidget *>(stateBadge_), static_cast<QWidget *>(stateWords_),
                       static_cast<QWidget *>(steps_), static_cast<QWidget *>(rows_)})
        w->setEnabled(ready);
    cycle_->setReadingsEnabled(ready);
    if (ready)
        onRobotState();
    refreshBanner();
    refreshReadings();
}

void LivePanel::onRobotState()
{
    if (!ready_)
        return; // before the first sync the mirror holds nothing of this robot
    const Settings &s = connection_->client()->state();
    armView_->setCalibration(robotCalibration(s));
    armView_->setTable(s.value(proto::Setting::Table) / 10.0);
    QVector<ArmView::Marker> markers;
    auto add = [&](uint8_t slot) {
        ArmView::Marker m;
        m.slot = slot;
        std::copy(s.pose(slot), s.pose(slot) + proto::kJoints, m.pose.begin());
        markers.push_back(m);
    };
    add(proto::kSlotRest);
    add(proto::kSlotMouth);
    const int bowls = std::clamp(int(s.value(proto::Setting::Bowls)), 1, int(proto::kMaxBowls));
    for (int b = 0; b < bowls; ++b)
        for (uint8_t phase = 0; phase < proto::kPhases; ++phase)
            add(proto::bowlSlot(uint8_t(b), phase));
    armView_->setMarkers(markers);
    distancePlot_->setReference(0, s.value(proto::Setting::Presence));
    distancePlot_->setReference(1, s.value(proto::Setting::MouthZ));
    refreshReadings();
}

void LivePanel::addSample(const proto::Telemetry &t, double seconds)
{
    last_ = t;
    haveSample_ = true;
    if (inCycle(t.state))
        cycleSeen_ = true;

    ServoPose pose;
    std::copy(t.joints, t.joints + proto::kJoints, pose.begin());
    armView_->setPose(pose); // the one forward-kinematics solution per sample
    const Eigen::Vector3d tip = armView_->tipPosition();

    const double z = t.z <= live::kZxFarthest ? double(t.z) : qQNaN(); // nothing in range: a gap
    distancePlot_->append(0, seconds, z);
    // In the console's unit of length; retranslate() starts the plot again when it changes.
    spoonPlot_->append(0, seconds, lengthFromInches(tip.x()));
    spoonPlot_->append(1, seconds, lengthFromInches(tip.y()));
    spoonPlot_->append(2, seconds, lengthFromInches(tip.z()));

    refreshReadings();
}

// Every text that follows the latest sample and the robot's state.
void LivePanel::refreshReadings()
{
    const QLocale loc = locale();
    QString food;
    if (haveSample_ && connection_ && ready_)
        food = QString::fromLatin1(connection_->client()->state().foods[(last_.flags >> proto::kFlagBowlShift) & 0x3]);
    cycle_->showSample(haveSample_ ? &last_ : nullptr, food, cycleSeen_);
    const Settings *robot = connection_ && ready_ ? &connection_->client()->state() : nullptr;
    const bool live = haveSample_ && ready_;
    stateBadge_->showKind(live ? RobotState::kind(last_) : RobotState::Kind::Offline);
    setLiveText(stateWords_, live ? RobotState::describe(last_, robot, food) : tr("No robot connected"));
    steps_->showSample(live ? &last_ : nullptr, robot);
    // Without a robot the banner says so; the glance row returns with the first sample.
    stateBadge_->setVisible(live);
    stateWords_->setVisible(live);
    joints_->showSample(haveSample_ ? &last_ : nullptr);
    if (!haveSample_) {
        setLiveText(distance_, tr("Distance: –"));
        setLiveText(spoonPosition_, tr("Spoon: –"));
        return;
    }
    const proto::Telemetry &t = last_;
    setLiveText(distance_, t.z <= live::kZxFarthest ? tr("Distance: %1").arg(loc.toString(int(t.z)))
                                              : tr("Distance: nothing in range"));
    const Eigen::Vector3d tip = armView_->tipPosition();
    setLiveText(spoonPosition_, tr("Spoon: x %1, y %2, z %3")
                                    .arg(formatLength(tip.x()), formatLength(tip.y()), formatLength(tip.z())));
}

void LivePanel::refreshBanner()
{
    const RobotClient::Status status =
        connection_ ? connection_->client()->status() : RobotClient::Status::Disconnected;
    const QString problem = connection_ ? connection_->lastProblem() : QString();
    QString title, detail;
    switch (status) {
    case RobotClient::Status::Ready:
        break;
    case RobotClient::Status::Handshaking:
    case RobotClient::Status::Syncing:
        title = tr("Connecting to the robot…");
        detail = tr("Reading the robot's settings.");
        break;
    case RobotClient::Status::Incompatible:
        title = tr("This robot's firmware does not match the console");
        detail = problem;
        break;
    case RobotClient::Status::Disconnected:
        title = tr("No robot connected");
        if (connection_ && connection_->link())
            detail = problem.isEmpty() ? tr("Trying to reach the robot…")
                                       : tr("Trying again: %1").arg(problem);
        else
            detail = tr("Connect to a robot (or the simulated robot) to watch it work.");
        break;
    }
    setLiveText(banner_, title);
    setLiveText(bannerDetail_, detail);
    banner_->setVisible(!title.isEmpty());
    bannerDetail_->setVisible(!detail.isEmpty());
}

void LivePanel::retranslate()
{
    banner_->setAccessibleName(tr("Connection"));
    bannerDetail_->setAccessibleName(tr("Connection details"));
    distancePlot_->setTitle(tr("ZX distance"));
    distancePlot_->setUnit(tr("sensor units, larger is farther"));
    distancePlot_->setSeriesName(0, tr("distance"));
    distancePlot_->setReferenceLabel(0, tr("presence"));
    distancePlot_->setReferenceLabel(1, tr("mouth stop"));
    distancePlot_->setAccessibleName(tr("ZX distance plot"));
    distancePlot_->setAccessibleDescription(
        tr("The ZX sensor's distance over time; the dashed lines are the presence threshold and "
           "the taught mouth distance; gaps mean nothing was in range"));
    distance_->setAccessibleName(tr("ZX distance"));

    spoonPlot_->setTitle(tr("Spoon position"));
    const bool mm = lengthUnit() == LengthUnit::Millimetres;
    if (plotInMillimetres_ != mm) { // points already drawn are in the other unit
        plotInMillimetres_ = mm;
        spoonPlot_->clear();
    }
    spoonPlot_->setUnit(mm ? tr("millimetres") : tr("inches"));
    spoonPlot_->setSeriesName(0, tr("x"));
    spoonPlot_->setSeriesName(1, tr("y"));
    spoonPlot_->setSeriesName(2, tr("z"));
    spoonPlot_->setAccessibleName(tr("Spoon position plot"));
    spoonPlot_->setAccessibleDescription(tr("The spoon tip's x, y and z over time, in the arm's base frame"));
    spoonPosition_->setAccessibleName(tr("Spoon position"));

    setLiveText(windowLabel_, tr("Plot &history:"));
    windowLabel_->setAccessibleName(tr("Plot history"));
    window_->setSuffix(tr(" s"));
    window_->setAccessibleName(tr("Plot history in seconds"));
    window_->setToolTip(tr("How many seconds the plots show"));
    rows_->setAccessibleName(tr("Live view"));
    stateWords_->setAccessibleName(tr("Robot state in words"));

    refreshBanner();
    refreshReadings();
}

void LivePanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange || event->type() == QEvent::LocaleChange)
        retranslate();
    QWidget::changeEvent(event);
}

} // namespace ui
} // namespace spoonful
