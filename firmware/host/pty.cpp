// pty.cpp - the pseudo-terminal behind spoonful-sim (see pty.h).
//
// The pair is made with the POSIX calls (posix_openpt, grantpt, unlockpt, ptsname_r), which
// is what openpty() does inside: glibc's <pty.h> cannot be included here, because this
// directory's own pty.h comes first on the include path.
//
// Linux pty semantics that shape this (checked by hand):
// - Bytes written to the master wait in the slave's input queue for whoever reads the slave
//   next, even across a client's close and reopen; a real serial port drops them at close.
//   So we write only while a client is connected, and flush the queue when the last one goes.
// - Once no descriptor of the slave is open, read() on the master fails with EIO. We keep a
//   slave descriptor of our own instead: the master then stays quiet (EAGAIN) and valid with
//   no client, and we can flush the queue through it even when a client has made the slave
//   exclusive (TIOCEXCL, as QSerialPort does) and a new open() would be refused.
// - Who else has the slave open is not visible from either side, so clients are counted
//   with inotify's open and close events on the slave's path.
#include "pty.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/inotify.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

namespace spoonful {
namespace sim {

namespace {

std::string systemError(const std::string &what)
{
    return what + ": " + std::strerror(errno);
}

} // namespace

Pty::~Pty()
{
    close();
}

bool Pty::open(std::string &error)
{
    close();
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (master < 0) {
        error = systemError("posix_openpt");
        return false;
    }
    char name[256];
    if (::grantpt(master) != 0 || ::unlockpt(master) != 0 ||
        ::ptsname_r(master, name, sizeof name) != 0) {
        error = systemError("pseudo-terminal setup");
        ::close(master);
        return false;
    }
    const int flags = ::fcntl(master, F_GETFL);
    if (flags < 0 || ::fcntl(master, F_SETFL, flags | O_NONBLOCK) < 0) {
        error = systemError("fcntl");
        ::close(master);
        return false;
    }
    const int slave = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (slave < 0) {
        error = systemError(name);
        ::close(master);
        return false;
    }
    // Raw: no echo, no line editing, no CR/LF translation, every byte passes as it is. The
    // settings belong to the terminal, so clients see them; they may change them.
    termios tio{};
    if (::tcgetattr(slave, &tio) == 0) {
        ::cfmakeraw(&tio);
        ::tcsetattr(slave, TCSANOW, &tio);
    }
    master_ = master;
    slave_ = slave;
    slavePath_ = name;
    clients_ = 0;
    countLost_ = false;
    // Watch from now on: our own open above is not a client.
    inotify_ = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (inotify_ >= 0 && ::inotify_add_watch(inotify_, name, IN_OPEN | IN_CLOSE) < 0) {
        ::close(inotify_); // without it we cannot tell whether anyone listens: assume so
        inotify_ = -1;
    }
    return true;
}

bool Pty::link(const std::string &path, std::string &error)
{
    if (master_ < 0) {
        error = "no pseudo-terminal open";
        return false;
    }
    struct stat st{};
    if (::lstat(path.c_str(), &st) == 0) {
        if (!S_ISLNK(st.st_mode)) {
            error = path + " exists and is not a symlink: not replacing it";
            return false;
        }
        if (::unlink(path.c_str()) != 0) {
            error = systemError("cannot remove the old link " + path);
            return false;
        }
    }
    if (::symlink(slavePath_.c_str(), path.c_str()) != 0) {
        error = systemError("cannot make the link " + path);
        return false;
    }
    link_ = path;
    return true;
}

void Pty::close()
{
    if (!link_.empty()) {
        // Remove the link only if it is still ours: someone may have replaced it meanwhile.
        char target[512];
        const ssize_t n = ::readlink(link_.c_str(), target, sizeof target - 1);
        if (n >= 0) {
            target[n] = '\0';
            if (slavePath_ == target)
                ::unlink(link_.c_str());
        }
        link_.clear();
    }
    for (int *fd : {&inotify_, &slave_, &master_}) {
        if (*fd >= 0)
            ::close(*fd);
        *fd = -1;
    }
    clients_ = 0;
}

void Pty::watchClients()
{
    if (inotify_ < 0)
        return;
    bool lastLeft = false;
    alignas(inotify_event) char buffer[1024];
    ssize_t n;
    while ((n = ::read(inotify_, buffer, sizeof buffer)) > 0) {
        for (char *p = buffer; p < buffer + n;) {
            const inotify_event *e = reinterpret_cast<const inotify_event *>(p);
            if (e->mask & IN_Q_OVERFLOW)
                countLost_ = true;
            if (e->mask & IN_OPEN)
                ++clients_;
            if ((e->mask & IN_CLOSE) && clients_ > 0 && --clients_ == 0)
                lastLeft = true;
            p += sizeof(inotify_event) + e->len;
        }
    }
    // The last client went (perhaps another has come since): what it left unread is old.
    if (lastLeft)
        ::tcflush(slave_, TCIFLUSH);
}

size_t Pty::read(uint8_t *buffer, size_t size)
{
    if (master_ < 0 || size == 0)
        return 0;
    watchClients();
    const ssize_t n = ::read(master_, buffer, size);
    if (n <= 0)
        return 0; // EAGAIN: nothing said; nothing else is expected while we hold the slave
    if (clients_ == 0)
        clients_ = 1; // someone wrote, so someone is there, whatever we counted
    return static_cast<size_t>(n);
}

size_t Pty::write(const uint8_t *data, size_t size)
{
    if (size == 0)
        return 0;
    if (master_ < 0 || !clientConnected()) {
        dropped_ += size;
        return 0;
    }
    const ssize_t n = ::write(master_, data, size);
    if (n < 0) {
        dropped_ += size; // EAGAIN: the client does not keep up; a real line loses bytes too
        return 0;
    }
    dropped_ += size - static_cast<size_t>(n);
    return static_cast<size_t>(n);
}

} // namespace sim
} // namespace spoonful
