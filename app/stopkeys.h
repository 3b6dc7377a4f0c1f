// stopkeys.h - Esc and Space mean Stop anywhere in the console's window.
//
// A caregiver who sees the arm do something wrong must not have to find the right widget
// first. StopKeys watches every key press of the application (an event filter on qApp, so it
// sees the key before the focused widget does) and reports Stop for:
// - Esc, always, whatever has the focus, text fields included. In the main window the key
//   goes no further; in a popup or a dialog of the window it still closes that, too.
// - Space, unless the focus is in a text field (a line edit, an editable combo box, a text
//   editor that is not read-only), where it types a space as usual. Space is taken from
//   buttons, too, so it can never press a focused "Feed" or "Go" instead of stopping; Enter
//   and Return press the focused button instead.
#ifndef SPOONFUL_APP_STOPKEYS_H
#define SPOONFUL_APP_STOPKEYS_H

#include <QObject>
#include <QPointer>
#include <QWidget>

namespace spoonful::ui {

class StopKeys : public QObject {
    Q_OBJECT
public:
    // Watches key presses aimed at window or at any popup or dialog that belongs to it.
    explicit StopKeys(QWidget *window);
    ~StopKeys() override;

    // Where Space types a space rather than stopping.
    static bool isTextEntry(const QWidget *widget);

signals:
    void stopPressed();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    bool belongsToWindow(const QWidget *widget) const;

    QPointer<QWidget> window_;
    // A key press nobody takes travels up to the parents, and the filter sees it once per
    // step: one Stop per key press. (Event objects are reused and synthetic ones may all have
    // timestamp 0, hence the receiver as well.)
    const QEvent *lastEvent_ = nullptr;
    quint64 lastTimestamp_ = 0;
    QPointer<QWidget> lastReceiver_;
};

} // namespace spoonful::ui

#endif
