// screenshots.h - pictures of every main view, against the simulated robot, for the docs.
//
// `spoonful-console --screenshots DIR` (see docs/screenshots.md) connects the window to a
// fresh simulated robot, lets it feed a spoonful and saves each view as DIR/<view>.png at a
// fixed size: connect (Ready), live (the person eating, the cycle's plots behind), teach,
// settings, voice (a phrase typed, its match shown), traffic (the commands of the session).
#ifndef SPOONFUL_APP_SCREENSHOTS_H
#define SPOONFUL_APP_SCREENSHOTS_H

#include <QSize>
#include <QString>
#include <QStringList>

namespace spoonful::ui {

class MainWindow;

struct ScreenshotOptions {
    QString directory;
    QSize size{1280, 820};   // logical pixels
    double speed = 2.0;      // the simulated robot's time factor: quick, but the plots still read
};

// Returns the files written; on failure an empty list and *error says why.
QStringList renderScreenshots(MainWindow &window, const ScreenshotOptions &options, QString *error);

} // namespace spoonful::ui

#endif
