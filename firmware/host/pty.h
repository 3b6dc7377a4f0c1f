// pty.h - a pseudo-terminal that plays the robot's serial port for spoonful-sim.
//
// The console, a terminal program or a test opens the slave (/dev/pts/N, or a symlink to it)
// exactly as it would open the HC-06's serial port; the simulator sits on the master side.
// It behaves like the radio link to the module, not like a pipe:
// - while no client has the slave open, what the robot sends is dropped, and what a client
//   left unread when it closed is discarded, so the next client never reads stale replies;
// - clients may close and reopen the slave as often as they like;
// - the simulator never blocks on it: writes that would block are dropped.
#ifndef SPOONFUL_HOST_PTY_H
#define SPOONFUL_HOST_PTY_H

#include <cstddef>
#include <cstdint>
#include <string>

namespace spoonful {
namespace sim {

class Pty {
public:
    Pty() = default;
    ~Pty();
    Pty(const Pty &) = delete;
    Pty &operator=(const Pty &) = delete;

    // Opens a raw pseudo-terminal. false with a reason on failure.
    bool open(std::string &error);
    // Also makes path a symlink to the slave. An existing symlink is replaced; anything else
    // at path is left alone and refused. The link is removed by close().
    bool link(const std::string &path, std::string &error);
    void close();

    const std::string &slavePath() const { return slavePath_; }
    int masterFd() const { return master_; }
    bool clientConnected() const { return inotify_ < 0 || countLost_ || clients_ > 0; }

    // Bytes the client wrote, at most size; 0 when there are none or no client is there.
    size_t read(uint8_t *buffer, size_t size);
    // Sends bytes to the client. Returns how many went out; the rest is dropped.
    size_t write(const uint8_t *data, size_t size);
    uint64_t dropped() const { return dropped_; }

private:
    void watchClients();

    int master_ = -1;
    int slave_ = -1;          // our own: keeps the pair alive and lets us flush its queue
    int inotify_ = -1;        // opens and closes of the slave by clients
    int clients_ = 0;         // open client descriptions, as inotify counted them
    bool countLost_ = false;  // inotify overflowed: assume someone is there from now on
    std::string slavePath_;
    std::string link_;
    uint64_t dropped_ = 0;
};

} // namespace sim
} // namespace spoonful

#endif
