// textsize.cpp - see textsize.h.
#include "textsize.h"

#include <QApplication>
#include <QEvent>
#include <QSettings>

#include <algorithm>

namespace spoonful::ui {

namespace {

const QString kKey = QStringLiteral("console/textSize");
int g_current = 100;

// The font the console started with, before any scaling: the sizes are of it.
QFont startingFont()
{
    static const QFont font = QApplication::font();
    return font;
}

} // namespace

TextSizeMenu::TextSizeMenu(QWidget *window) : QMenu(window)
{
    setObjectName(QStringLiteral("textSizeMenu"));
    // One size up or down from the one in use, no further than the sizes there are.
    auto step = [](int by) {
        const int at = int(std::find(kSizes.begin(), kSizes.end(), current()) - kSizes.begin());
        apply(kSizes[size_t(std::clamp(at + by, 0, int(kSizes.size()) - 1))], true);
    };
    larger_ = addAction(QString(), this, [step] { step(+1); });
    smaller_ = addAction(QString(), this, [step] { step(-1); });
    normal_ = addAction(QString(), this, [] { apply(kSizes.front(), true); });
    larger_->setObjectName(QStringLiteral("textLarger"));
    smaller_->setObjectName(QStringLiteral("textSmaller"));
    normal_->setObjectName(QStringLiteral("textNormal"));
    larger_->setShortcuts({QKeySequence::ZoomIn, QKeySequence(Qt::CTRL | Qt::Key_Equal)}); // Ctrl++ without Shift too
    smaller_->setShortcut(QKeySequence::ZoomOut);
    normal_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    window->addActions({larger_, smaller_, normal_});
    retranslate();
}

int TextSizeMenu::current() { return g_current; }

int TextSizeMenu::preferred()
{
    const int kept = QSettings().value(kKey, kSizes.front()).toInt();
    return std::find(kSizes.begin(), kSizes.end(), kept) != kSizes.end() ? kept : kSizes.front();
}

void TextSizeMenu::apply(int percent, bool keep)
{
    if (std::find(kSizes.begin(), kSizes.end(), percent) == kSizes.end())
        percent = kSizes.front();
    if (keep)
        QSettings().setValue(kKey, percent);
    if (percent == g_current)
        return;
    const double ratio = double(percent) / g_current;
    // The widgets that set a size of their own, read before the application font changes (a
    // size they inherit follows by itself, and must not be scaled twice).
    QList<QPair<QWidget *, QFont>> own;
    for (QWidget *w : QApplication::allWidgets())
        if (w->testAttribute(Qt::WA_SetFont) && (w->font().resolveMask() & QFont::SizeResolved)) {
            QFont f = w->font();
            f.setPointSizeF(f.pointSizeF() * ratio);
            own.append({w, f});
        }
    QFont font = startingFont();
    font.setPointSizeF(font.pointSizeF() * percent / 100.0);
    QApplication::setFont(font);
    for (const auto &[w, f] : own)
        w->setFont(f);
    g_current = percent;
}

void TextSizeMenu::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QMenu::changeEvent(event);
}

void TextSizeMenu::retranslate()
{
    setTitle(tr("&Text size"));
    larger_->setText(tr("&Larger text"));
    smaller_->setText(tr("&Smaller text"));
    normal_->setText(tr("&Normal text"));
}

} // namespace spoonful::ui
