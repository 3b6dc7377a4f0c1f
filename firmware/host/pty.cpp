// pty.cpp - the pseudo-terminal behind spoonful-sim (see pty.h).
//
// The pair is made with the POSIX calls (posix_openpt, grantpt, unlockpt, ptsname_r), which
// is what openpty() does inside: glibc's <pty.h> cannot be included here, because this
// directory's own pty.h comes first on the include path.
//
// Linux semantics this relies on (checked by hand): once the last slave descriptor is closed,
// read() on the master fails with EIO until a client opens the slave again, and the master
// stays usable throughout. So we close our own slave descriptor right after openpty(): EIO
// then simply means "nobody is connected". Bytes written to the master while nobody is
// connected would wait in the slave's input queue for the next client, so we do not write
// then, and when a client goes we flush what it left unread.
#include "pty.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <cstdlib>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

namespace spoonful {
namespace sim {

namespace {

std::string systemError(const char *what)
{
    return std::string(what) + ": " + std::strerror(errno);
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
    const int slave = ::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (slave < 0) {
        error = systemError(name);
        ::close(master);
        return false;
    }
    // Raw: no echo, no line editing, no CR/LF translation, every byte passes as it is. The
    // settings stay with the terminal after we close our descriptor; clients may change them.
    termios tio{};
    if (::tcgetattr(slave, &tio) == 0) {
        ::cfmakeraw(&tio);
        ::tcsetattr(slave, TCSANOW, &tio);
    }
    const int flags = ::fcntl(master, F_GETFL);
    if (flags < 0 || ::fcntl(master, F_SETFL, flags | O_NONBLOCK) < 0) {
        error = systemError("fcntl");
        ::close(master);
        ::close(slave);
        return false;
    }
    ::close(slave);
    master_ = master;
    slavePath_ = name;
    client_ = false;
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
            error = systemError(("cannot remove the old link " + path).c_str());
            return false;
        }
    }
    if (::symlink(slavePath_.c_str(), path.c_str()) != 0) {
        error = systemError(("cannot make the link " + path).c_str());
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
    if (master_ >= 0)
        ::close(master_);
    master_ = -1;
    client_ = false;
}

void Pty::clientLeft()
{
    client_ = false;
    // Drop what the client left unread, so the next one does not get old replies. Opening
    // the slave for a moment is the only way to reach its input queue.
    const int fd = ::open(slavePath_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd >= 0) {
        ::tcflush(fd, TCIFLUSH);
        ::close(fd);
    }
}

size_t Pty::read(uint8_t *buffer, size_t size)
{
    if (master_ < 0 || size == 0)
        return 0;
    const ssize_t n = ::read(master_, buffer, size);
    if (n > 0) {
        client_ = true;
        return static_cast<size_t>(n);
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
        client_ = true; // someone holds the slave open, they just have nothing to say
    } else if (n < 0 && errno == EIO) {
        if (client_)
            clientLeft();
    }
    return 0;
}

size_t Pty::write(const uint8_t *data, size_t size)
{
    if (size == 0)
        return 0;
    if (master_ < 0 || !client_) {
        dropped_ += size;
        return 0;
    }
    const ssize_t n = ::write(master_, data, size);
    if (n < 0) {
        if (errno == EIO)
            clientLeft();
        dropped_ += size;
        return 0;
    }
    dropped_ += size - static_cast<size_t>(n);
    return static_cast<size_t>(n);
}

} // namespace sim
} // namespace spoonful
