// tst_bluetoothscan.cpp - the Bluetooth search's messages follow a language switch: each comes
// as Words (BluetoothScan::said), so a MessageLabel showing it says it again in the new
// language; the plain message() says the same words once. No adapter is needed: the messages
// tried are the ones said before anything is asked of BlueZ.
#include <QtTest>

#include "bluetoothscan.h"
#include "messagelabel.h"
#include "robotwait.h"
#include "testconfig.h"

using namespace spoonful;
using namespace spoonful::ui;

class TestBluetoothScan : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QVERIFY(!spoonful::testing::ownConfiguration(QStringLiteral("tst_bluetoothscan")).isEmpty()); }

    void messagesFollowTheLanguage()
    {
        BluetoothScan scan;
        MessageLabel line;
        QString plain;
        bool problem = false;
        connect(&scan, &BluetoothScan::said, &line, [&](const Words &w, bool p) {
            line.say(w);
            problem = p;
        });
        connect(&scan, &BluetoothScan::message, this, [&](const QString &text, bool) { plain = text; });
        line.show();

        scan.pair(QBluetoothAddress()); // no device chosen
        const QString english = QStringLiteral("Choose a device to pair first.");
        QCOMPARE(line.text(), english);
        QCOMPARE(plain, english);
        QCOMPARE(scan.latestMessage(), english);
        QVERIFY(problem);

        test::MarkingTranslator marks{"spoonful::ui::BluetoothScan"};
        QVERIFY(QCoreApplication::installTranslator(&marks));
        QTRY_COMPARE(line.text(), marks.marked(english));
        QCOMPARE(scan.latestMessage(), line.text());
        QCOMPARE(plain, english); // said once, as it was
        QVERIFY(QCoreApplication::removeTranslator(&marks));
        QTRY_COMPARE(line.text(), english);
    }

    // The newest message is the one said again.
    void aWrongPinIsSaidAgain()
    {
        BluetoothScan scan;
        MessageLabel line;
        connect(&scan, &BluetoothScan::said, &line, [&](const Words &w, bool) { line.say(w); });
        line.show();
        scan.pair(QBluetoothAddress());
        scan.pair(QBluetoothAddress(QStringLiteral("98:D3:31:FB:2C:11")), QStringLiteral("no spaces allowed"));
        QVERIFY(line.text().startsWith(QStringLiteral("A PIN is 1 to 16")));
        test::MarkingTranslator marks{"spoonful::ui::BluetoothScan"};
        QVERIFY(QCoreApplication::installTranslator(&marks));
        QTRY_VERIFY(line.text().startsWith(QStringLiteral("«A PIN is 1 to 16")));
        QVERIFY(QCoreApplication::removeTranslator(&marks));
        QTRY_VERIFY(line.text().startsWith(QStringLiteral("A PIN is 1 to 16")));
    }
};

QTEST_MAIN(TestBluetoothScan)
#include "tst_bluetoothscan.moc"
