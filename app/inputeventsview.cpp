// inputeventsview.cpp - see inputeventsview.h. What an event means comes from core
// (describeEvent, inputSourceWords); this file lists it.
#include "inputeventsview.h"

#include <QEvent>
#include <QHeaderView>
#include <QTreeWidget>
#include <QHBoxLayout>

#include "connection.h"
#include "inputtrybox.h"
#include "robotclient.h"
#include "robotevent.h"
#include "robotwords.h"

namespace spoonful::ui {

namespace {
enum Column { kTime, kSource, kWhat, kColumns };
} // namespace

InputEventsView::InputEventsView(Connection *connection, QWidget *parent) : QGroupBox(parent)
{
    setObjectName(QStringLiteral("live.inputEvents"));
    // The list beside the try box, not over it: the arm row then asks for the try box's height
    // and no more, and the list takes whatever the row has (a list's own minimum and preferred
    // heights made the Live view scroll at 1280 x 800 with larger text).
    auto *layout = new QHBoxLayout(this);
    list_ = new QTreeWidget(this);
    list_->setMinimumHeight(fontMetrics().lineSpacing() * 4); // the header and three events
    list_->setMinimumWidth(fontMetrics().averageCharWidth() * 26); // a time, a source, the start of what
    // What happened takes the width there is and is cut short (…) where it has less, never a
    // scroll bar; its tooltip holds the robot's own line.
    list_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    list_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Ignored);
    list_->setObjectName(QStringLiteral("live.inputEventList"));
    list_->setColumnCount(kColumns);
    list_->setRootIsDecorated(false);
    list_->setUniformRowHeights(true);
    list_->setSelectionMode(QAbstractItemView::NoSelection);
    list_->setFocusPolicy(Qt::TabFocus); // read with the keyboard, never takes a click's focus
    list_->header()->setSectionResizeMode(kTime, QHeaderView::ResizeToContents);
    list_->header()->setSectionResizeMode(kSource, QHeaderView::ResizeToContents);
    list_->header()->setStretchLastSection(true);
    layout->addWidget(list_, 1);
    try_ = new InputTryBox(connection, this);
    layout->addWidget(try_, 0, Qt::AlignTop);
    if (connection) {
        connect(connection->client(), &RobotClient::eventReceived, this, &InputEventsView::addEvent);
        // A new robot, or the same one after a restart: the moment the source was is gone.
        connect(connection->client(), &RobotClient::statusChanged, this, [this] { lastSource_.clear(); });
    }
    retranslate();
}

void InputEventsView::addEvent(const QString &line)
{
    const RobotEvent e = describeEvent(line);
    if (e.kind != RobotEvent::Kind::Input)
        return;
    Entry entry{QTime::currentTime(), line, QString()};
    if (e.is(proto::Event::Switch) || e.is(proto::Event::Gesture))
        lastSource_ = line;
    // A select, serve, ignored or refused input names no source: it follows the last one.
    if (inputSourceWords(e).isEmpty())
        entry.source = lastSource_;
    entries_.prepend(entry);
    list_->insertTopLevelItem(0, new QTreeWidgetItem);
    while (entries_.size() > kMaxRows) {
        entries_.removeLast();
        delete list_->takeTopLevelItem(list_->topLevelItemCount() - 1);
    }
    render(0);
}

void InputEventsView::clear()
{
    entries_.clear();
    list_->clear();
    lastSource_.clear();
}

QStringList InputEventsView::rows() const
{
    QStringList out;
    for (int i = 0; i < list_->topLevelItemCount(); ++i) {
        const QTreeWidgetItem *item = list_->topLevelItem(i);
        out << item->text(kSource) + QStringLiteral(": ") + item->text(kWhat);
    }
    return out;
}

void InputEventsView::render(int row)
{
    const Entry &entry = entries_.at(row);
    QTreeWidgetItem *item = list_->topLevelItem(row);
    const RobotEvent e = describeEvent(entry.line);
    QString source = inputSourceWords(e);
    if (source.isEmpty() && !entry.source.isEmpty())
        source = inputSourceWords(describeEvent(entry.source));
    item->setText(kTime, locale().toString(entry.time, QStringLiteral("HH:mm:ss")));
    item->setText(kSource, source);
    item->setText(kWhat, e.words);
    item->setToolTip(kWhat, QLatin1Char('[') + entry.line + QLatin1Char(']')); // the robot's own words
}

void InputEventsView::retranslate()
{
    setTitle(tr("Switches and gestures"));
    setAccessibleName(tr("Input events"));
    list_->setHeaderLabels({tr("Time"), tr("Source"), tr("What happened")});
    list_->setAccessibleName(tr("Latest input events"));
    list_->setAccessibleDescription(
        tr("What the switches, the gesture sensor and the scan did, latest first, including bounces "
           "that were filtered"));
    list_->setToolTip(tr("Press a switch or move a hand in front of the sensor: each event shows here"));
    for (int i = 0; i < entries_.size(); ++i)
        render(i);
}

void InputEventsView::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QGroupBox::changeEvent(event);
}

} // namespace spoonful::ui
