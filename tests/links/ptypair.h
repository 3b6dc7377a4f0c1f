// ptypair.h - a real pseudo-terminal for link tests: the test holds the master side and plays
// the robot; the link under test opens the slave (/dev/pts/N) as it would a serial port.
#ifndef SPOONFUL_TESTS_LINKS_PTYPAIR_H
#define SPOONFUL_TESTS_LINKS_PTYPAIR_H

#include <QByteArray>
#include <QString>

class PtyPair {
public:
    PtyPair() = default;
    ~PtyPair();
    PtyPair(const PtyPair &) = delete;
    PtyPair &operator=(const PtyPair &) = delete;

    // Opens a raw pty; the slave is not held open here. false on failure (see error()).
    bool open();
    QString slavePath() const { return slave_; }
    QString error() const { return error_; }
    bool isOpen() const { return master_ >= 0; }
    int masterFd() const { return master_; } // for termios: the baud rate the slave was set to

    // The robot's side: bytes to the link, and what the link sent (waits up to waitMs for at
    // least `atLeast` bytes, running the Qt event loop meanwhile; returns what came).
    bool write(const QByteArray &bytes);
    QByteArray read(int atLeast, int waitMs);
    // Pulling the cable: the slave side sees end of file and errors; /dev/pts/N goes away.
    void closeMaster();

private:
    int master_ = -1;
    QString slave_;
    QString error_;
};

#endif
