#!/usr/bin/env python3
"""default_poses.py - derives the firmware's default poses (settings.cpp) by inverse kinematics.

Run it when the default scene changes and paste its table into settings.cpp. The geometry is the
paper's Table II (Craig's modified DH): shoulder 3 in above the table, links of 5, 5 and 12 in
(the 12 in ends at the spoon tip), joints 2-4 pitching about parallel axes, so in the arm's plane
    r = 5 cos t2 + 5 cos(t2+t3) + 12 cos(t2+t3+t4)
    z = 3 + 5 sin t2 + 5 sin(t2+t3) + 12 sin(t2+t3+t4),   spoon pitch = t2+t3+t4.
Servo to DH by arm.h's default calibration: t_i = (servo_i - off_i) / 10 deg, off = 900 except
the shoulder (0). Servo limits (arm.h): shoulder 15-165 deg, elbow and wrist 0-180 deg.

Why the bowls sit at r ~ 17-20 in: the elbow's 0-180 servo range is t3 = -90..+90, so the wrist
can come no closer than 5*sqrt(2) = 7.07 in to the shoulder. With a 12 in spoon held nearly level
near the table, the tip is then at least 7.07 + 12 = 19 in out; a dip at -35 deg needs r >= 14.4.
"""
import math

L2, L3, L4, D1 = 5.0, 5.0, 12.0, 3.0
LIMITS = {2: (15.0, 165.0), 3: (-90.0, 90.0), 4: (-90.0, 90.0)}  # DH degrees

# name, base servo deg, target r (in), z (in), spoon pitch (deg, whole)
TARGETS = [
    ("rest", 90, 7.5, 11.0, 5),      # shoulder leant back, spoon level-ish, clear of the face
    ("mouth", 90, 15.0, 12.0, 0),    # straight ahead at mouth height, level
    ("approach", None, 17.5, 5.0, -20),  # above the bowl centre
    ("dip", None, 17.5, 1.5, -35),       # into the food
    ("scoop", None, 19.5, 1.75, -5),     # dragged outward through the food, levelling
    ("lift", None, 19.5, 6.0, 0),        # straight up, level for the carry
]
BOWL_BASES = [150, 180, 30, 0]


def fk(t2, t3, t4):
    a, b, c = math.radians(t2), math.radians(t2 + t3), math.radians(t2 + t3 + t4)
    elbow = (L2 * math.cos(a), D1 + L2 * math.sin(a))
    wrist = (elbow[0] + L3 * math.cos(b), elbow[1] + L3 * math.sin(b))
    tip = (wrist[0] + L4 * math.cos(c), wrist[1] + L4 * math.sin(c))
    return elbow, wrist, tip, t2 + t3 + t4


def ik(r, z, pitch):
    """Both solutions (t2, t3, t4) in DH degrees, elbow-up first."""
    p = math.radians(pitch)
    wr, wz = r - L4 * math.cos(p), z - L4 * math.sin(p) - D1
    c = (wr * wr + wz * wz - L2 * L2 - L3 * L3) / (2 * L2 * L3)
    if abs(c) > 1:
        return []
    sols = []
    for sign in (-1, 1):  # t3 < 0 bends the elbow up when reaching forward
        t3 = sign * math.degrees(math.acos(c))
        k = math.atan2(L3 * math.sin(math.radians(t3)), L2 + L3 * math.cos(math.radians(t3)))
        t2 = math.degrees(math.atan2(wz, wr) - k)
        sols.append((t2, t3, pitch - t2 - t3))
    return sols


def within(t):
    return all(LIMITS[j][0] <= v <= LIMITS[j][1] for j, v in zip((2, 3, 4), t))


def solve(r, z, pitch):
    """Whole servo degrees for shoulder, elbow, wrist; pitch kept exact by the wrist."""
    for t in ik(r, z, pitch):
        if not within(t):
            continue
        best = None
        for d2 in (-1, 0, 1):
            for d3 in (-1, 0, 1):
                s2 = round(t[0]) + d2
                s3 = round(t[1] + 90) + d3
                s4 = pitch - s2 - (s3 - 90) + 90  # exact pitch in whole degrees
                tt = (s2, s3 - 90, s4 - 90)
                if not within(tt):
                    continue
                elbow, wrist, tip, _ = fk(*tt)
                if elbow[1] <= 0 or wrist[1] <= 0:
                    continue  # the arm itself must stay above the table
                err = math.hypot(tip[0] - r, tip[1] - z)
                if best is None or err < best[0]:
                    best = (err, (s2, s3, s4), elbow, wrist, tip)
        if best:
            return best
    raise SystemExit(f"unreachable within limits: r={r} z={z} pitch={pitch}")


def main():
    for name, base, r, z, pitch in TARGETS:
        err, (s2, s3, s4), elbow, wrist, tip = solve(r, z, pitch)
        t = (s2, s3 - 90, s4 - 90)
        print(f"{name:9} base {base if base is not None else '(bowl)'}  servo {s2:3} {s3:3} {s4:3}"
              f"  -> r {tip[0]:6.2f} z {tip[1]:5.2f} pitch {sum(t):4}  (target r {r} z {z};"
              f" elbow z {elbow[1]:.2f}, wrist z {wrist[1]:.2f}, error {err:.2f} in)")
    print("bowl bases:", BOWL_BASES)


if __name__ == "__main__":
    main()
