// tst_fitscreen.cpp - the whole console on a laptop's screen: at 1280 x 800, with the text at
// 100, 115 and 125 %, at start or changed from the keyboard, every view fits without a scroll
// bar (Live through a whole spoonful); View > Text size and its keys; and at 200 % scaling on a
// 1920 x 1080 screen, Stop stays in sight. docs/console.md, "Fitting a 1280 x 800 screen".
#include <QtTest>

#include <QApplication>
#include <QMenu>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSet>
#include <QTabWidget>

#include "connection.h"
#include "consolewindow.h"
#include "connectpanel.h"
#include "language.h"
#include "mainwindow.h"
#include "simlink.h"
#include "stopbar.h"
#include "testconfig.h"
#include "textsize.h"

using namespace spoonful;
using namespace spoonful::ui;

// What makes a view too wide or too tall, printed when it does not fit: the parts shown in w by
// the width (or the height at the width they have) they need, largest first, then the same
// inside the largest, a few levels down.
void printLargestParts(QWidget *w, bool byWidth, int depth = 0)
{
    auto need = [byWidth](QWidget *c) {
        const QSize s = c->minimumSizeHint().expandedTo(c->minimumSize());
        if (byWidth)
            return s.width();
        return c->hasHeightForWidth() ? std::max(s.height(), c->heightForWidth(c->width())) : s.height();
    };
    QList<QWidget *> parts;
    for (QWidget *c : w->findChildren<QWidget *>(Qt::FindDirectChildrenOnly))
        if (c->isVisible() && !c->isWindow())
            parts << c;
    std::stable_sort(parts.begin(), parts.end(), [&](QWidget *a, QWidget *b) { return need(a) > need(b); });
    for (int i = 0; i < std::min<int>(3, int(parts.size())); ++i) {
        QWidget *c = parts.at(i);
        const QSize s = c->minimumSizeHint().expandedTo(c->minimumSize());
        qInfo("%*s%s %s: needs %d x %d, %d high at %d wide", 4 + 2 * depth, "", c->metaObject()->className(),
              qPrintable(c->objectName()), s.width(), s.height(),
              c->hasHeightForWidth() ? c->heightForWidth(c->width()) : -1, c->width());
    }
    if (depth < 5 && !parts.isEmpty())
        printLargestParts(parts.first(), byWidth, depth + 1);
}

class TestFitScreen : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> w_;

    RobotClient *client() { return w_->connection()->client(); }
    proto::State state() { return client()->hasTelemetry() ? client()->telemetry().state : proto::State::Starting; }

    void openWindow() { QVERIFY(testing::openConsoleWindow(w_)); }
    bool waitReadyIdle() { return testing::consoleReadyAndIdle(*w_); }

private slots:
    void initTestCase()
    {
        QVERIFY(!spoonful::testing::ownConfiguration(QStringLiteral("tst_fitscreen")).isEmpty());
        Language::apply(QStringLiteral("en"));
        openWindow();
        QVERIFY(waitReadyIdle());
    }
    void cleanupTestCase() { w_.reset(); }

    // 200% scaling on a 1920 x 1080 screen leaves 960 x 540 logical pixels: every view still
    // fits (the views scroll), and Stop stays in sight.
    void fitsASmallScreenAt200Percent()
    {
        const QSize small(960, 540);
        const QSize min = w_->minimumSizeHint().expandedTo(w_->minimumSize());
        QVERIFY2(min.width() <= small.width() && min.height() <= small.height(),
                 qPrintable(QStringLiteral("%1 x %2").arg(min.width()).arg(min.height())));
        const QSize before = w_->size();
        w_->resize(small);
        for (int i = 0; i < MainWindow::kViews; ++i) {
            w_->showView(MainWindow::View(i));
            QTRY_COMPARE(w_->size(), small);
            QPushButton *stop = w_->stopBar()->stopButton();
            QVERIFY(stop->isVisible());
            const QRect inWindow(stop->mapTo(w_.get(), QPoint(0, 0)), stop->size());
            QVERIFY(w_->rect().contains(inWindow));
        }
        w_->resize(before);
    }

    // The Live view's words, steps and readings change as a spoonful goes: it must fit at every
    // stage of one, not only with the robot idle. Measured at every status line (after the Live
    // panel has shown it) and every pass of the event loop, from the order until the arm is back
    // at rest: the view's minimum size and its height at the width it has (word-wrapped lines
    // need more height the narrower they are) against the tab's room then, and the tab's
    // scroll bars. Prints the most it needed, and in which state.
    bool liveFitsDuringACycle(QWidget *live, QScrollArea *area)
    {
        QSize most(0, 0), least(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);
        int tallest = 0;
        QString widestAt, tallestAt, scrolledAt;
        QSet<int> states;
        bool started = false;
        auto measure = [&] {
            const QSize room = area->maximumViewportSize();
            const QSize need = live->minimumSizeHint().expandedTo(live->minimumSize());
            const int tall = live->hasHeightForWidth() ? live->heightForWidth(room.width()) : need.height();
            const QString now = QString::fromLatin1(proto::stateText(state()));
            if (need.width() > most.width())
                widestAt = now;
            if (std::max(tall, need.height()) > tallest)
                tallestAt = now;
            tallest = std::max({tallest, tall, need.height()});
            most = most.expandedTo(need);
            least = least.boundedTo(room);
            if (scrolledAt.isEmpty() && (area->verticalScrollBar()->isVisible() || area->horizontalScrollBar()->isVisible()))
                scrolledAt = now;
        };
        const auto sample = connect(client(), &RobotClient::telemetryReceived, this, [&](const proto::Telemetry &t) {
            states.insert(int(t.state));
            measure();
        });
        const auto watch = connect(client(), &RobotClient::eventReceived, this, [&](const QString &e) {
            started = started || e == QLatin1String("cycle 1 start");
        });
        client()->feed(0);
        const bool back = QTest::qWaitFor([&] {
            QCoreApplication::processEvents(); // the layouts and scroll bars settle on posted events
            measure();
            return started && state() == proto::State::Idle;
        }, 60000);
        disconnect(sample);
        disconnect(watch);
        qInfo("live during a cycle: needs at most %d x %d (widest %s), %d high at the width it has (tallest %s), "
              "has at least %d x %d%s%s", most.width(), most.height(), qPrintable(widestAt), tallest,
              qPrintable(tallestAt), least.width(), least.height(), scrolledAt.isEmpty() ? "" : ", scroll bars while ",
              qPrintable(scrolledAt));
        for (proto::State s : {proto::State::Scooping, proto::State::Carrying, proto::State::Approaching,
                               proto::State::AtMouth, proto::State::Eating, proto::State::Returning})
            if (!states.contains(int(s))) {
                qWarning("the cycle was not seen %s", proto::stateText(s));
                return false;
            }
        return back && most.width() <= least.width() && tallest <= least.height() && scrolledAt.isEmpty();
    }

    // The window opened again with the application's text at percent of its size, as the
    // console starts with a text size kept in the preferences (TextSizeMenu; the offscreen
    // platform ignores QT_FONT_DPI, so the font itself is scaled, as larger system text does),
    // and in language, as the console starts in the language kept (Language::apply before the
    // window exists), so every translated widget is built afresh in it.
    void reopenWith(int percent, const QString &language = QStringLiteral("en"))
    {
        if (percent == TextSizeMenu::current() && language == Language::current())
            return;
        w_.reset();
        QCOMPARE(Language::apply(language), language);
        TextSizeMenu::apply(percent);
        openWindow();
        QVERIFY(waitReadyIdle());
    }
    void reopenWithText(int percent) { reopenWith(percent); }
    // The text size changed from the keyboard while the window is open: Ctrl++ / Ctrl+- until
    // it is percent.
    void changeTextTo(int percent)
    {
        for (int i = 0; i < 4 && TextSizeMenu::current() != percent; ++i)
            QTest::keySequence(w_.get(), TextSizeMenu::current() < percent ? QKeySequence(Qt::CTRL | Qt::Key_Equal)
                                                                            : QKeySequence(QKeySequence::ZoomOut));
        QCOMPARE(TextSizeMenu::current(), percent);
    }

    // At 1280 x 800 (a common laptop, the aim) every view fits without scrolling, at
    // the default text and at 115 % and 125 %: its panel's minimum size fits the room its tab
    // gives it, so the tab's scroll bars stay away. Live, Teach, Settings (the three)
    // and Connect also by their height at the width they have, which the tab's scroll area goes
    // by; Live also through a whole spoonful. Teach and Settings hold their groups in a scroll
    // area of their own: what is in it must fit too, in its columns. And no scroll bar anywhere
    // in those four views is shown.
    void everyViewFits1280x800_data()
    {
        QTest::addColumn<QString>("language");
        QTest::addColumn<int>("percent");
        QTest::addColumn<bool>("fromTheKeyboard"); // changed in the open window, not at start
        // Every language the console speaks: Spanish and French run longer than English.
        for (const Language::Choice &l : Language::available()) {
            const QByteArray c = l.code.toLatin1();
            for (int percent : TextSizeMenu::kSizes)
                QTest::addRow("%s, text %d %%", c.constData(), percent) << l.code << percent << false;
            QTest::addRow("%s, text 125 %%, Ctrl++ twice", c.constData()) << l.code << 125 << true;
        }
    }
    void everyViewFits1280x800()
    {
        QFETCH(QString, language);
        QFETCH(int, percent);
        QFETCH(bool, fromTheKeyboard);
        if (fromTheKeyboard) {
            reopenWith(100, language);
            changeTextTo(percent);
        } else {
            reopenWith(percent, language);
        }
        QVERIFY(waitReadyIdle());
        const QSize before = w_->size();
        const QSize screen(1280, 800);
        w_->resize(screen);
        QTRY_COMPARE(w_->size(), screen);
        QStringList tooBig, scrollsInside, barsShown, connectTooTall;
        for (int i = 0; i < MainWindow::kViews; ++i) {
            const auto view = MainWindow::View(i);
            const QString key = MainWindow::viewKey(view);
            w_->showView(view);
            QWidget *panel = w_->panel(view);
            auto *area = qobject_cast<QScrollArea *>(panel->parentWidget()->parentWidget());
            QVERIFY(area);
            QTRY_VERIFY(panel->isVisible());
            QCoreApplication::processEvents(); // the layouts and scroll bars settle on posted events
            const QSize room = area->maximumViewportSize();
            const QSize need = panel->minimumSizeHint().expandedTo(panel->minimumSize());
            // The tab's scroll area goes by the height at its width when the panel has one.
            const int tall = panel->hasHeightForWidth() ? panel->heightForWidth(room.width()) : -1;
            const bool bars = area->verticalScrollBar()->isVisible() || area->horizontalScrollBar()->isVisible();
            qInfo("%d %%, %s: needs %d x %d (%d high at %d wide), has %d x %d%s", percent, qPrintable(key),
                  need.width(), need.height(), tall, room.width(), room.width(), room.height(),
                  bars ? ", scroll bars shown" : "");
            if (need.width() > room.width() || need.height() > room.height())
                (view == MainWindow::View::Connect ? connectTooTall : tooBig) << key;
            if (need.width() > room.width()) {
                qInfo("  too wide: widest parts");
                printLargestParts(panel, true);
            }
            if (std::max(need.height(), tall) > room.height()) {
                qInfo("  too tall: tallest parts");
                printLargestParts(panel, false);
            }
            // The three views and Connect, where a caregiver starts, also by their height
            // at that width, and the bars shown.
            const bool named = view == MainWindow::View::Connect || view == MainWindow::View::Live ||
                               view == MainWindow::View::Teach || view == MainWindow::View::Settings;
            if (named && (tall > room.height() || bars))
                (view == MainWindow::View::Connect ? connectTooTall : tooBig) << key + QStringLiteral(" (at its width)");
            // No scroll bar at all in them: neither the tab's, nor a box's own, nor a list's.
            if (named)
                for (QScrollBar *bar : panel->findChildren<QScrollBar *>())
                    if (bar->isVisible()) {
                        QWidget *owner = bar->parentWidget() ? bar->parentWidget()->parentWidget() : nullptr;
                        barsShown << key + QLatin1Char(' ') +
                                         (owner ? owner->objectName() + QLatin1Char(' ') + owner->metaObject()->className()
                                                : QString());
                    }
            if (view == MainWindow::View::Live && !liveFitsDuringACycle(panel, area))
                tooBig << QStringLiteral("live during a cycle");
            // What is in a scroll area of the view's own (Teach's columns, each Settings page).
            auto checkInside = [&] {
                for (QScrollArea *inner : panel->findChildren<QScrollArea *>()) {
                    if (!inner->isVisible() || !inner->widget())
                        continue;
                    const QSize innerRoom = inner->maximumViewportSize();
                    QWidget *content = inner->widget();
                    const QSize innerNeed = content->minimumSizeHint();
                    // Word-wrapped lines and wrapping form rows need more height the narrower
                    // they are: the height at the width the area gives decides its scroll bar.
                    const int tall = content->hasHeightForWidth() ? content->heightForWidth(innerRoom.width()) : -1;
                    const bool bars = inner->verticalScrollBar()->isVisible() || inner->horizontalScrollBar()->isVisible();
                    qInfo("  inside %s %s: needs %d x %d (%d high at %d wide), has %d x %d%s", qPrintable(key),
                          qPrintable(content->objectName()), innerNeed.width(), innerNeed.height(), tall,
                          innerRoom.width(), innerRoom.width(), innerRoom.height(), bars ? ", scroll bars shown" : "");
                    if (innerNeed.width() > innerRoom.width() || innerNeed.height() > innerRoom.height() ||
                        tall > innerRoom.height() || bars) {
                        scrollsInside << key + QLatin1Char(' ') + content->objectName();
                        const bool wide = innerNeed.width() > innerRoom.width();
                        qInfo("  too %s: %s parts", wide ? "wide" : "tall", wide ? "widest" : "tallest");
                        printLargestParts(content, wide);
                    }
                }
            };
            // Every page of a view's own tabs (Settings), each shown in turn.
            const QList<QTabWidget *> paged = panel->findChildren<QTabWidget *>();
            if (paged.isEmpty())
                checkInside();
            for (QTabWidget *pages : paged) {
                const int shown = pages->currentIndex();
                for (int p = 0; p < pages->count(); ++p) {
                    pages->setCurrentIndex(p);
                    QCoreApplication::processEvents();
                    checkInside();
                }
                pages->setCurrentIndex(shown);
            }
        }
        w_->resize(before);
        QVERIFY2(connectTooTall.isEmpty(), qPrintable(connectTooTall.join(", ")));
        QVERIFY2(tooBig.isEmpty(), qPrintable(tooBig.join(", ")));
        QVERIFY2(scrollsInside.isEmpty(), qPrintable(scrollsInside.join(", ")));
        QVERIFY2(barsShown.isEmpty(), qPrintable(barsShown.join(", ")));
    }
    // View > Text size: Ctrl++ (or Ctrl+=), Ctrl+- and Ctrl+0, kept in the preferences; a font
    // a widget sized itself (the Stop button's, twice the text) follows.
    void textSizeFromTheKeyboard()
    {
        reopenWithText(100);
        QPushButton *stop = w_->stopBar()->stopButton();
        auto stopIsTwiceTheText = [&] {
            return qAbs(stop->font().pointSizeF() - 2.0 * QApplication::font().pointSizeF()) < 0.05;
        };
        QVERIFY(stopIsTwiceTheText());
        const qreal normal = QApplication::font().pointSizeF();
        QTest::keySequence(w_.get(), QKeySequence(Qt::CTRL | Qt::Key_Equal));
        QCOMPARE(TextSizeMenu::current(), 115);
        QCOMPARE(QSettings().value("console/textSize").toInt(), 115);
        QVERIFY(qAbs(QApplication::font().pointSizeF() - normal * 1.15) < 0.05);
        QVERIFY(stopIsTwiceTheText());
        QTest::keySequence(w_.get(), QKeySequence::ZoomIn);
        QTest::keySequence(w_.get(), QKeySequence::ZoomIn); // no larger than the largest
        QCOMPARE(TextSizeMenu::current(), 125);
        QCOMPARE(TextSizeMenu::preferred(), 125);
        QTest::keySequence(w_.get(), QKeySequence::ZoomOut);
        QCOMPARE(TextSizeMenu::current(), 115);
        QTest::keySequence(w_.get(), QKeySequence(Qt::CTRL | Qt::Key_0));
        QCOMPARE(TextSizeMenu::current(), 100);
        QCOMPARE(QSettings().value("console/textSize").toInt(), 100);
        QVERIFY(qAbs(QApplication::font().pointSizeF() - normal) < 0.05);
        QVERIFY(stopIsTwiceTheText());
        QVERIFY(w_->findChild<QMenu *>(QStringLiteral("textSizeMenu")));
    }
    void backToNormalText() { reopenWithText(100); }

};

QTEST_MAIN(TestFitScreen)
#include "tst_fitscreen.moc"
