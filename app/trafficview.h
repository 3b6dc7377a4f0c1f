// trafficview.h - the protocol traffic, like a serial monitor: every line sent and received.
//
// Read-only, with the time of each line and its direction ("→" to the robot, "←" from it).
// The 20 Hz status lines can be hidden (they are, by default) so that commands and their
// replies stand out. Pause freezes the view while lines keep being recorded; Clear empties it;
// Copy copies the selection, or everything shown when nothing is selected. Only the last
// kMaxLines lines are kept, so a console left running for days does not grow.
#ifndef SPOONFUL_APP_TRAFFICVIEW_H
#define SPOONFUL_APP_TRAFFICVIEW_H

#include <QByteArray>
#include <QTime>
#include <QTimer>
#include <QWidget>

#include <deque>

class QCheckBox;
class QLabel;
class QPlainTextEdit;
class QPushButton;

namespace spoonful {
class Connection;
}

namespace spoonful::ui {

class TrafficView : public QWidget {
    Q_OBJECT
public:
    static constexpr int kMaxLines = 5000;

    explicit TrafficView(spoonful::Connection *connection, QWidget *parent = nullptr);

    int recordedLines() const { return int(lines_.size()); }
    QString shownText() const;            // what the view shows now (after the next flush)
    bool paused() const { return paused_; }
    bool telemetryHidden() const { return hideTelemetry_; }

public slots:
    void clear();
    void copy();                          // the selection, or everything shown
    void setPaused(bool paused);
    void setTelemetryHidden(bool hidden);
    void flush();                         // shows what arrived since the last flush

protected:
    void changeEvent(QEvent *event) override;

private:
    struct Line {
        QTime time;
        bool sent;
        bool telemetry;
        QByteArray text;
    };
    void record(bool sent, const QByteArray &text);
    bool visible(const Line &line) const { return !(hideTelemetry_ && line.telemetry); }
    static QString format(const Line &line);
    void rebuild();
    void retranslate();
    void updateCounts();

    std::deque<Line> lines_;
    int unshown_ = 0;  // recorded lines at the end of lines_ that the view does not show yet
    bool paused_ = false;
    bool hideTelemetry_ = true;
    QTimer flushTimer_;

    QPlainTextEdit *log_;
    QCheckBox *hideTelemetryBox_;
    QPushButton *pause_;
    QPushButton *clear_;
    QPushButton *copy_;
    QLabel *count_;
};

} // namespace spoonful::ui

#endif
