// stopkeys.cpp - see stopkeys.h.
#include "stopkeys.h"

#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>

namespace spoonful::ui {

StopKeys::StopKeys(QWidget *window) : QObject(window), window_(window)
{
    qApp->installEventFilter(this);
}

StopKeys::~StopKeys()
{
    if (qApp)
        qApp->removeEventFilter(this);
}

bool StopKeys::isTextEntry(const QWidget *w)
{
    if (!w)
        return false;
    if (auto *line = qobject_cast<const QLineEdit *>(w))
        return !line->isReadOnly();
    if (auto *combo = qobject_cast<const QComboBox *>(w))
        return combo->isEditable();
    if (auto *text = qobject_cast<const QTextEdit *>(w))
        return !text->isReadOnly();
    if (auto *plain = qobject_cast<const QPlainTextEdit *>(w))
        return !plain->isReadOnly();
    return false;
}

bool StopKeys::belongsToWindow(const QWidget *w) const
{
    for (; w; w = w->parentWidget())
        if (w == window_)
            return true;
    return false;
}

bool StopKeys::eventFilter(QObject *watched, QEvent *event)
{
    if (event->type() != QEvent::KeyPress || !window_ || !watched->isWidgetType())
        return false;
    auto *widget = static_cast<QWidget *>(watched);
    if (!belongsToWindow(widget))
        return false;
    auto *key = static_cast<QKeyEvent *>(event);
    // The same press on its way up to a parent of the widget that had it last.
    const bool seen = event == lastEvent_ && key->timestamp() == lastTimestamp_ && lastReceiver_
                      && lastReceiver_ != widget && widget->isAncestorOf(lastReceiver_);
    lastEvent_ = event;
    lastTimestamp_ = key->timestamp();
    lastReceiver_ = widget;
    const bool inMainWindow = widget->window() == window_;
    const Qt::KeyboardModifiers mods = key->modifiers() & ~Qt::KeypadModifier;

    switch (key->key()) {
    case Qt::Key_Escape:
        if (!seen)
            emit stopPressed();
        return inMainWindow;
    case Qt::Key_Space:
        if (mods != Qt::NoModifier || isTextEntry(widget))
            return false;
        if (!seen)
            emit stopPressed();
        return true;
    case Qt::Key_Return:
    case Qt::Key_Enter:
        // Space no longer presses buttons in the main window: Enter does. (Dialogs have their
        // own default buttons and keep them.)
        if (inMainWindow && mods == Qt::NoModifier && !seen) {
            if (auto *button = qobject_cast<QAbstractButton *>(widget); button && button->isEnabled()) {
                button->animateClick();
                return true;
            }
        }
        return false;
    default:
        return false;
    }
}

} // namespace spoonful::ui
