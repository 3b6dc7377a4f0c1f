// tst_consoleoptions.cpp - spoonful-console's options where there is no display at all: --help
// and a mistaken option are text, said on the terminal, not an abort for want of a screen. And
// a start with nothing wrong says nothing on the terminal.
#include <QtTest>

#include <QDir>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>

class TestConsoleOptions : public QObject {
    Q_OBJECT

    struct Run {
        int exitCode = -1;
        QProcess::ExitStatus status = QProcess::CrashExit;
        QString out, err;
    };
    // The console as a terminal without a desktop starts it: no X, no Wayland, no platform set.
    static Run run(const QStringList &args, const QProcessEnvironment &extra = {})
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        for (const char *var : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
            env.remove(QString::fromLatin1(var));
        for (const QString &key : extra.keys())
            env.insert(key, extra.value(key));
        QProcess p;
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(SPOONFUL_CONSOLE), args);
        Run r;
        if (!p.waitForFinished(60000)) {
            p.kill();
            p.waitForFinished();
            return r;
        }
        r.exitCode = p.exitCode();
        r.status = p.exitStatus();
        r.out = QString::fromLocal8Bit(p.readAllStandardOutput());
        r.err = QString::fromLocal8Bit(p.readAllStandardError());
        return r;
    }

private slots:
    void helpNeedsNoDisplay()
    {
        for (const QString &option : {QStringLiteral("--help"), QStringLiteral("-h")}) {
            const Run r = run({option});
            QCOMPARE(r.status, QProcess::NormalExit);
            QVERIFY2(r.exitCode == 0, qPrintable(r.err));
            QVERIFY2(r.out.startsWith(QLatin1String("Usage: ")) && r.out.contains(QLatin1String("spoonful-console [options]")),
                     qPrintable(r.out));
            QVERIFY(r.out.contains(QLatin1String("--port <PATH>")));
            QVERIFY(r.out.contains(QLatin1String("--screenshots <DIR>")));
        }
    }
    void aWrongOptionIsSaidWithoutADisplay()
    {
        const Run r = run({QStringLiteral("--no-such-option")});
        QCOMPARE(r.status, QProcess::NormalExit);
        QVERIFY(r.exitCode != 0);
        QVERIFY2(r.err.contains(QLatin1String("no-such-option")), qPrintable(r.err));
        QVERIFY2(!r.err.contains(QLatin1String("could not connect to display")), qPrintable(r.err));
    }
    // A fresh start, offscreen, in directories of its own, to a usable window and a Ready
    // simulated robot: nothing on stderr but what the offscreen platform itself says. (It
    // once said "QFSFileEngine::open: No file name specified" where no firmware image was
    // found, reading a file with no name.)
    void aPlainStartSaysNothingOnStderr()
    {
        QTemporaryDir home;
        QVERIFY(home.isValid());
        QProcessEnvironment extra;
        extra.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        const struct {
            const char *variable, *sub;
        } places[] = {{"XDG_CONFIG_HOME", "config"}, {"XDG_DATA_HOME", "data"}, {"XDG_CACHE_HOME", "cache"},
                      {"XDG_RUNTIME_DIR", "runtime"}};
        for (const auto &p : places) {
            const QString path = home.filePath(QLatin1String(p.sub));
            QVERIFY(QDir().mkpath(path));
            QVERIFY(QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner));
            extra.insert(QLatin1String(p.variable), path);
        }
        const Run r = run({QStringLiteral("--sim"), QStringLiteral("--measure-startup")}, extra);
        QCOMPARE(r.status, QProcess::NormalExit);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains(QLatin1String("startup: usable window after")), qPrintable(r.out));
        QStringList said = r.err.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        said.removeAll(QStringLiteral("This plugin does not support propagateSizeHints()")); // Qt's offscreen platform
        QVERIFY2(said.isEmpty(), qPrintable(said.join(QLatin1Char('\n'))));
    }
};

QTEST_GUILESS_MAIN(TestConsoleOptions)
#include "tst_consoleoptions.moc"
