// textsize.h - the console's text size, a caregiver's choice: View > Text size > Larger (Ctrl++),
// Smaller (Ctrl+-), Normal (Ctrl+0), kept in the preferences ("console/textSize", percent).
//
// The sizes are the ones every view is laid out and tested for at 1280 x 800 (tst_fitscreen,
// docs/console.md): 100, 115 and 125 % of the font the console started with. A change takes
// effect at once: the application font is scaled, and so is every font a widget set with a
// size of its own (the Stop button's, the state's), by the same ratio, so the window looks as
// it would had the console started at that size.
#ifndef SPOONFUL_APP_TEXTSIZE_H
#define SPOONFUL_APP_TEXTSIZE_H

#include <QMenu>

#include <array>

namespace spoonful::ui {

class TextSizeMenu : public QMenu {
    Q_OBJECT
public:
    static constexpr std::array<int, 3> kSizes{100, 115, 125}; // percent of the starting font

    // Its actions also act as shortcuts in window.
    explicit TextSizeMenu(QWidget *window);

    // The size in use, and the one kept in the preferences (100 when none or not one of kSizes).
    static int current();
    static int preferred();
    // Scales the text to percent (one of kSizes) of the font the console started with. Without
    // keep, the preference stays as it was (tests, pictures).
    static void apply(int percent, bool keep = false);

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslate();

    QAction *larger_, *smaller_, *normal_;
};

} // namespace spoonful::ui

#endif
