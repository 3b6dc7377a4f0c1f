// panelcolumns.h - a view's boxes in three columns side by side, in a scroll area of its own.
//
// At 1280 x 800 the Teach view shows every box this way without scrolling, up to 125 % text
// (docs/console.md, "Fitting a 1280 x 800 screen"); the scroll area is there for more.
// The boxes go in in their tab order, so the keyboard walks the columns one after the other.
#ifndef SPOONFUL_APP_PANELCOLUMNS_H
#define SPOONFUL_APP_PANELCOLUMNS_H

#include <QFrame>
#include <QHBoxLayout>
#include <QScrollArea>
#include <QVBoxLayout>
#include <QWidget>

#include <array>

namespace spoonful::ui {

struct PanelColumns {
    QScrollArea *scroll;
    QWidget *content; // the parent of every box in the columns
    std::array<QVBoxLayout *, 3> column;
};

inline PanelColumns panelColumns(QWidget *parent = nullptr)
{
    PanelColumns p{};
    p.scroll = new QScrollArea(parent);
    p.scroll->setWidgetResizable(true);
    p.scroll->setFrameShape(QFrame::NoFrame);
    p.content = new QWidget;
    auto *columns = new QHBoxLayout(p.content);
    columns->setContentsMargins(0, 0, 0, 0);
    for (QVBoxLayout *&c : p.column) {
        c = new QVBoxLayout;
        columns->addLayout(c, 1);
    }
    p.scroll->setWidget(p.content);
    return p;
}

} // namespace spoonful::ui

#endif
