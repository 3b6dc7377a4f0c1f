#!/usr/bin/env python3
"""avrsim_order.py - order food from the real Uno image in spoonful-avrsim and time it.

Usage: firmware/host/avrsim_order.py AVRSIM [--elf FILE] [--phrase '*rice#'] [--bowl 1] [--stop-at S]
                                      [--phase MS]

Starts spoonful-avrsim (real time, nobody in front of the sensor), waits for "[ready]" and a
simulated second more, then has the harness put the phrase on the serial line at a moment of the
chip's clock ("at T byte HH"), so that its last byte's stop bit is known to the cycle: T plus 10
bits at 9600 baud a byte. It polls the harness's "servos" control command (simulated seconds)
and prints the time from that stop bit to the first confirmed servo pulse change ("servos T"'s
first-change: past the probe's 4 us dead band, confirmed by the next pulse), to 2 degrees of
travel, and to the robot's "[cycle N mouth]" on the pseudo-terminal. --phase MS moves T within
the 20 ms servo frame (0-19). With --stop-at, a STOP byte goes S simulated seconds after the phrase
instead, and the harness's stop latency is what to read. Its "stats" (stack, longest loop pass,
stops) follow.
"""
import argparse
import os
import re
import subprocess
import sys
import termios
import threading
import time


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("avrsim")
    ap.add_argument("--elf")
    ap.add_argument("--phrase", default="*rice#")
    ap.add_argument("--bowl", type=int, default=1)
    ap.add_argument("--stop-at", type=float)
    ap.add_argument("--phase", type=float, default=0.0)
    a = ap.parse_args()
    link = "/tmp/avrsim-order-%d" % os.getpid()
    cmd = [a.avrsim, "--link", link, "--no-person"] + (["--elf", a.elf] if a.elf else [])
    p = subprocess.Popen(cmd, stdin=subprocess.PIPE, stderr=subprocess.PIPE, stdout=subprocess.DEVNULL,
                         text=True, bufsize=1)
    servos = []
    lines = []
    cond = threading.Condition()

    def reader():
        for line in p.stderr:
            with cond:
                if line.startswith("servos "):
                    servos.append(line)
                lines.append(line)
                cond.notify_all()

    threading.Thread(target=reader, daemon=True).start()

    def command(text):
        p.stdin.write(text)
        p.stdin.flush()

    def query(since=None):
        with cond:
            n = len(servos)
            command("servos\n" if since is None else "servos %.6f\n" % since)
            cond.wait_for(lambda: len(servos) > n, timeout=10)
            s = servos[-1]
        t = float(re.search(r" t=([\d.]+)", s).group(1))
        last = float(re.search(r"last-change=([\d.]+)", s).group(1))
        j = re.search(r" j=([^ ]+)", s).group(1).split(",")
        j = [float(x) if x != "-" else None for x in j]
        if since is None:
            return t, last, j
        return t, last, j, float(re.search(r"first-change=([\d.]+)", s).group(1))

    while not os.path.exists(link):
        time.sleep(0.05)
    fd = os.open(link, os.O_RDWR | os.O_NOCTTY | os.O_NONBLOCK)
    attrs = termios.tcgetattr(fd)
    attrs[0] = attrs[1] = attrs[3] = 0
    attrs[2] = termios.CS8 | termios.CREAD | termios.CLOCAL
    attrs[4] = attrs[5] = termios.B9600
    termios.tcsetattr(fd, termios.TCSANOW, attrs)
    got = b""

    def read_pty():
        nonlocal got
        try:
            got += os.read(fd, 4096)
        except BlockingIOError:
            pass

    while b"[ready]" not in got:
        read_pty()
        time.sleep(0.05)
    t_ready = query()[0]
    while query()[0] < t_ready + 1.0:  # idle for a simulated second: the path checks are done
        time.sleep(0.05)
    t0, _, start = query()
    # Half a simulated second ahead, on a multiple of 20 ms of the chip's clock plus the phase
    # asked for (the servo frames keep one phase to that clock, set when the firmware starts).
    at = (int((t0 + 0.5) / 0.02) * 0.02) + a.phase / 1000.0
    command("".join("at %.6f byte %02x\n" % (at, b) for b in a.phrase.encode()))
    last_byte = at + len(a.phrase) * 10 / 9600.0
    if a.stop_at is not None:
        command("at %.6f byte 18\n" % (last_byte + a.stop_at))
    two = mouth = None
    mouth_word = ("[cycle %d mouth]" % a.bowl).encode()
    while mouth is None:
        t, last, j = query()
        read_pty()
        if t < last_byte:
            time.sleep(0.01)
            continue
        if two is None and any(x is not None and s is not None and abs(x - s) >= 2.0 for x, s in zip(j, start)):
            two = t - last_byte
        if mouth_word in got:
            mouth = t - last_byte
        if a.stop_at is not None and t >= last_byte + a.stop_at + 0.5:
            mouth = -1
            break
        if t > t0 + 60:
            break
    first = query(since=last_byte)[3] - last_byte
    p.stdin.write("stats\n")
    p.stdin.flush()
    time.sleep(1)
    p.stdin.write("quit\n")
    p.stdin.flush()
    p.wait(timeout=20)
    print("phrase %s (last stop bit at %.6f s): first servo change %.1f ms, 2 degrees %.0f ms, "
          "spoon at the mouth %.2f s (simulated time)" % (a.phrase, last_byte, first * 1000, two * 1000, mouth))
    sys.stdout.write("".join(l for l in lines if l.startswith("avrsim:   ")))


if __name__ == "__main__":
    main()
