// livepanel_layout.cpp - the Live panel's widgets, built one group at a time, and the
// splitters' sizes kept between runs. What they show is livepanel.cpp's.
#include "livepanel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>
#include <QSplitter>
#include <QVBoxLayout>

#include <algorithm>

#include "armview.h"
#include "inputeventsview.h"
#include "livepanel_p.h"
#include "livereadouts.h"
#include "rehearsebox.h"
#include "robotstate.h"
#include "traceplot.h"

namespace spoonful::ui {

// "No robot connected" and why, above everything else.
void LivePanel::buildBanner(QVBoxLayout *outer)
{
    // The tab's frame is margin enough above and below: the view fits 1280 x 800 at 125 % text.
    const QMargins m = outer->contentsMargins();
    outer->setContentsMargins(m.left(), 4, m.right(), 4);
    banner_ = liveDisplay(this, "liveBanner");
    QFont big = banner_->font();
    big.setBold(true);
    big.setPointSizeF(big.pointSizeF() * 1.3);
    banner_->setFont(big);
    bannerDetail_ = liveDisplay(this, "liveBannerDetail");
    outer->addWidget(banner_);
    outer->addWidget(bannerDetail_);
}

// The state at a glance, then the cycle and the robot's health, always at the top.
void LivePanel::buildGlance(QVBoxLayout *content)
{
    auto *glance = new QHBoxLayout;
    stateBadge_ = new StateBadge(content_);
    stateWords_ = liveDisplay(content_, "liveStateWords");
    QFont words = stateWords_->font();
    words.setPointSizeF(words.pointSizeF() * 1.2);
    stateWords_->setFont(words);
    glance->addWidget(stateBadge_);
    glance->addWidget(stateWords_, 1);
    content->addLayout(glance);
    // The cycle's steps on a line of their own under the state: beside it they squeezed its
    // words into several lines while a spoonful went, which made the view taller than a
    // 1280 x 800 window has with larger text.
    steps_ = new CycleSteps(content_);
    content->addWidget(steps_);
    cycle_ = new CycleReadout(content_);
    content->addWidget(cycle_);
}

// The arm drawn, its joints, and what the switches and the gesture sensor did.
QSplitter *LivePanel::buildArmRow()
{
    armSplit_ = new QSplitter(Qt::Horizontal, rows_);
    armSplit_->setObjectName(QStringLiteral("liveArmSplit"));
    armSplit_->setChildrenCollapsible(false);
    armView_ = new ArmView(armSplit_);
    armView_->setObjectName(QStringLiteral("liveArmView"));
    joints_ = new JointReadout(armSplit_);
    inputEvents_ = new InputEventsView(connection_, armSplit_);
    armSplit_->addWidget(armView_);
    armSplit_->addWidget(joints_);
    armSplit_->addWidget(inputEvents_);
    armSplit_->setStretchFactor(0, 3);
    armSplit_->setStretchFactor(1, 1);
    armSplit_->setStretchFactor(2, 2);
    return armSplit_;
}

// Rehearsing the person and the faults, beside the distance they make; then the two plots,
// each with its reading under it: ZX distance, and the spoon's x, y, z.
QSplitter *LivePanel::buildPlotRow()
{
    plotSplit_ = new QSplitter(Qt::Horizontal, rows_);
    plotSplit_->setObjectName(QStringLiteral("livePlotSplit"));
    plotSplit_->setChildrenCollapsible(false);
    rehearse_ = new RehearseBox(connection_, plotSplit_);
    plotSplit_->addWidget(rehearse_);
    auto plotBox = [this](TracePlot **plot, const char *plotName, QLabel **reading, const char *readingName) {
        auto *box = new QWidget(plotSplit_);
        auto *layout = new QVBoxLayout(box);
        layout->setContentsMargins(0, 0, 0, 0);
        *plot = new TracePlot(box);
        (*plot)->setObjectName(QLatin1String(plotName));
        *reading = liveDisplay(box, readingName);
        layout->addWidget(*plot, 1);
        layout->addWidget(*reading);
        plotSplit_->addWidget(box);
    };
    plotBox(&distancePlot_, "liveDistancePlot", &distance_, "liveDistance");
    distancePlot_->addSeries(QString());
    distancePlot_->setYRange(0.0, live::kZxFarthest);
    distancePlot_->addReference(QString()); // 0: presence threshold
    distancePlot_->addReference(QString()); // 1: the mouth pose's distance (closer stops the arm)
    plotBox(&spoonPlot_, "liveSpoonPlot", &spoonPosition_, "liveSpoonPosition");
    for (int i = 0; i < 3; ++i)
        spoonPlot_->addSeries(QString());
    spoonPlot_->setAutoRange(4.0);
    plotSplit_->setStretchFactor(0, 0);
    plotSplit_->setStretchFactor(1, 1);
    plotSplit_->setStretchFactor(2, 1);
    return plotSplit_;
}

// The history length is a preference: settable with or without a robot. In the cycle readout's
// free corner, at the right: on a line of its own under the view it made Live too tall for
// 1280 x 800 in Spanish with larger text while a spoonful went.
void LivePanel::buildHistory()
{
    auto *line = new QHBoxLayout;
    windowLabel_ = liveDisplay(cycle_, "liveWindowLabel");
    windowLabel_->setWordWrap(false);
    window_ = new QSpinBox(cycle_);
    window_->setObjectName(QStringLiteral("liveWindow"));
    window_->setRange(live::kMinWindow, live::kMaxWindow);
    windowLabel_->setBuddy(window_);
    line->addStretch(1);
    line->addWidget(windowLabel_);
    line->addWidget(window_);
    cycle_->addToCorner(line);
}

void LivePanel::restoreLayout()
{
    QSettings prefs = live::preferences();
    const int seconds = std::clamp(prefs.value(QStringLiteral("live/window"), live::kDefaultWindow).toInt(),
                                   live::kMinWindow, live::kMaxWindow);
    window_->setValue(seconds);
    distancePlot_->setWindow(seconds);
    spoonPlot_->setWindow(seconds);
    rows_->restoreState(prefs.value(QStringLiteral("live/rows")).toByteArray());
    // "live/armRow": the row with the input events (the two-widget row was "live/armSplit").
    // Without sizes kept, the drawing, the joints and the input events at about 4 : 2 : 5: by
    // their size hints alone the joints, short of room, got their minimum (gauges a few pixels
    // wide) while the drawing kept its preferred width.
    if (!armSplit_->restoreState(prefs.value(QStringLiteral("live/armRow")).toByteArray()))
        armSplit_->setSizes({400, 200, 500});
    // "live/plotRow": the row with the Rehearse box (the two-plot row was "live/plotSplit").
    plotSplit_->restoreState(prefs.value(QStringLiteral("live/plotRow")).toByteArray());
}

LivePanel::~LivePanel()
{
    QSettings prefs = live::preferences();
    prefs.setValue(QStringLiteral("live/rows"), rows_->saveState());
    prefs.setValue(QStringLiteral("live/armRow"), armSplit_->saveState());
    prefs.setValue(QStringLiteral("live/plotRow"), plotSplit_->saveState());
}

} // namespace spoonful::ui
