// ptypair.cpp - the test's pseudo-terminal (posix_openpt, raw mode, poll-based reads).
#include "ptypair.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <cstdlib>
#include <termios.h>
#include <unistd.h>

PtyPair::~PtyPair()
{
    closeMaster();
}

bool PtyPair::open()
{
    closeMaster();
    // POSIX calls rather than openpty(): <pty.h> is shadowed by firmware/host/pty.h on the
    // include path.
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
    char name[128] = {};
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0 ||
        ::ptsname_r(master, name, sizeof name) != 0) {
        error_ = QString::fromLocal8Bit(std::strerror(errno));
        if (master >= 0)
            ::close(master);
        return false;
    }
    termios raw{};
    if (::tcgetattr(master, &raw) == 0) {
        cfmakeraw(&raw);
        ::tcsetattr(master, TCSANOW, &raw);
    }
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    master_ = master;
    slave_ = QString::fromLocal8Bit(name);
    return true;
}

bool PtyPair::write(const QByteArray &bytes)
{
    if (master_ < 0)
        return false;
    qsizetype done = 0;
    QElapsedTimer t;
    t.start();
    while (done < bytes.size() && t.elapsed() < 2000) {
        const ssize_t n = ::write(master_, bytes.constData() + done, size_t(bytes.size() - done));
        if (n > 0)
            done += n;
        else if (n < 0 && errno != EAGAIN && errno != EINTR)
            return false;
    }
    return done == bytes.size();
}

QByteArray PtyPair::read(int atLeast, int waitMs)
{
    QByteArray out;
    if (master_ < 0)
        return out;
    QElapsedTimer t;
    t.start();
    while (out.size() < atLeast) {
        const int left = waitMs - int(t.elapsed());
        if (left <= 0)
            break;
        // The link writes from the event loop (QSerialPort buffers): keep it turning.
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        pollfd p{master_, POLLIN, 0};
        if (::poll(&p, 1, qMin(left, 5)) <= 0)
            continue;
        char buf[256];
        const ssize_t n = ::read(master_, buf, sizeof buf);
        if (n > 0)
            out.append(buf, n);
        else if (n < 0 && errno != EAGAIN && errno != EINTR)
            ::usleep(1000); // EIO while no slave is open: wait for the link to open it
    }
    return out;
}

void PtyPair::closeMaster()
{
    if (master_ >= 0)
        ::close(master_);
    master_ = -1;
}
