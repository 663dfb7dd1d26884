#!/usr/bin/env python3
"""An LBL estimator in Python, standard library only, for `exec:` (docs/protocol.md).

    lblcheck sweep --estimator "exec:python3 estimators/examples/python_estimator.py" -o out
    lblcheck fuzz  --estimator "exec:python3 estimators/examples/python_estimator.py" -o out

It shows what a team with a Python (or MATLAB-ported) estimator writes to plug it in: read
one line from stdin, check its CRC-32, answer one line on stdout. The solver is deliberately
plain: with a depth reading, a linear least-squares start (range equations differenced
against the first reply) then Gauss-Newton on the ranges; without one it declines (it does
not solve in 3-D, and says so by declaring no NO_DEPTH capability). A fix whose residuals
are far above the stated timing noise is flagged OUTLIER rather than passed off as good.
"""
import math
import sys
import zlib

PROTOCOL = 2
ABI = 1
CAP_STATELESS = 1
FLAG_OUTLIER = 1
MAX_BEACONS = 16


def seal(payload):
    return "%s*%08x\n" % (payload, zlib.crc32(payload.encode("ascii")) & 0xFFFFFFFF)


def text(value):
    """A text token: percent-encoded, '-' for the empty text."""
    if value == "":
        return "-"
    out = []
    for byte in value.encode("utf-8"):
        ch = chr(byte)
        out.append(ch if "!" <= ch <= "~" and ch not in "%*" else "%%%02X" % byte)
    token = "".join(out)
    return "%2D" if token == "-" else token


def untext(token):
    if token == "-":
        return ""
    raw = bytearray()
    i = 0
    while i < len(token):
        if token[i] == "%" and i + 3 <= len(token):
            raw.append(int(token[i + 1:i + 3], 16))
            i += 3
        else:
            raw.append(ord(token[i]))
            i += 1
    return raw.decode("utf-8", "replace")


def number(token):
    """A number token, or None for '-' (absent)."""
    return None if token == "-" else float(token)


def num(value):
    return repr(float(value))  # the shortest text that reads back to the same double


class Estimator:
    def __init__(self):
        self.beacons = []  # (x, y, z) in metres
        self.sound_speed_mps = 1500.0
        self.turnaround_s = 0.0
        self.range_sigma_m = 0.0

    def fix(self, depth_m, twtt_s):
        """(status, position or None, flags, reason, used_beacons)."""
        if len(twtt_s) != len(self.beacons):
            return "INVALID_INPUT", None, 0, "%d replies for %d beacons" % (
                len(twtt_s), len(self.beacons)), 0
        if depth_m is None:
            return "NO_FIX", None, 0, "needs a depth reading (solves in 2-D only)", 0
        if not math.isfinite(depth_m) or not -1000.0 <= depth_m <= 11000.0:
            # Above a kilometre of air or below the deepest ocean: not a depth reading.
            return "INVALID_INPUT", None, 0, "depth %s m is not a depth" % num(depth_m), 0
        used = []
        for b, t in enumerate(twtt_s):
            if t is None:
                continue  # no reply
            if not math.isfinite(t) or t <= self.turnaround_s:
                return "INVALID_INPUT", None, 0, "reply %d is not a round-trip time" % (b + 1), 0
            used.append((b, 0.5 * (t - self.turnaround_s) * self.sound_speed_mps))
        if len(used) < 3:
            return "NO_FIX", None, 0, "%d replies: 3 are needed" % len(used), 0
        fit = self.solve(depth_m, used)
        if fit is None:
            return "NO_FIX", None, 0, "the replying beacons are in a line, or no convergence", 0
        x, y, rms_m = fit
        # Three or more ranges for two unknowns: a residual far above the noise means the
        # replies disagree (a late reply, a bounce). With a reply to spare, the one whose
        # removal leaves replies that agree is set aside (flagged OUTLIER); else no fix.
        gate_m = 5.0 * self.range_sigma_m + 0.05
        if rms_m <= gate_m:
            return "OK", (x, y, depth_m), 0, "rms %.3g m" % rms_m, sum(1 << b for b, _ in used)
        if len(used) >= 4:
            for k in range(len(used)):
                kept = used[:k] + used[k + 1:]
                fit = self.solve(depth_m, kept)
                if fit is not None and fit[2] <= gate_m:
                    return ("OK", (fit[0], fit[1], depth_m), FLAG_OUTLIER,
                            "reply %d set aside, rms %.3g m" % (used[k][0] + 1, fit[2]),
                            sum(1 << b for b, _ in kept))
        return "NO_FIX", None, 0, "the replies disagree (rms %.3g m)" % rms_m, 0

    def solve(self, depth_m, used):
        """(x, y, rms) of the replies in `used`, or None."""
        start = self.linear_start(depth_m, used)
        if start is None:
            return None
        x, y, rms_m = self.gauss_newton(start, depth_m, used)
        return (x, y, rms_m) if math.isfinite(x) and math.isfinite(y) else None

    def linear_start(self, z, used):
        # Horizontal ranges at the known depth, each circle differenced with the first.
        rows = []
        for b, r in used:
            bx, by, bz = self.beacons[b]
            h2 = max(r * r - (z - bz) ** 2, 0.0)
            rows.append((bx, by, h2))
        x0, y0, h0 = rows[0]
        ata = [[0.0, 0.0], [0.0, 0.0]]
        atb = [0.0, 0.0]
        for bx, by, h2 in rows[1:]:
            a = (2.0 * (bx - x0), 2.0 * (by - y0))
            rhs = h0 - h2 + bx * bx + by * by - x0 * x0 - y0 * y0
            for i in range(2):
                atb[i] += a[i] * rhs
                for j in range(2):
                    ata[i][j] += a[i] * a[j]
        det = ata[0][0] * ata[1][1] - ata[0][1] * ata[1][0]
        scale = max(abs(ata[0][0]), abs(ata[1][1]), 1e-300)
        if abs(det) <= 1e-9 * scale * scale:
            return None
        return ((ata[1][1] * atb[0] - ata[0][1] * atb[1]) / det,
                (ata[0][0] * atb[1] - ata[1][0] * atb[0]) / det)

    def gauss_newton(self, start, z, used):
        x, y = start
        for _ in range(30):
            jtj = [[0.0, 0.0], [0.0, 0.0]]
            jtr = [0.0, 0.0]
            for b, r in used:
                bx, by, bz = self.beacons[b]
                d = math.sqrt((x - bx) ** 2 + (y - by) ** 2 + (z - bz) ** 2)
                if d < 1e-9:
                    continue  # on the beacon: its range says nothing about direction
                g = ((x - bx) / d, (y - by) / d)
                res = d - r
                for i in range(2):
                    jtr[i] += g[i] * res
                    for j in range(2):
                        jtj[i][j] += g[i] * g[j]
            det = jtj[0][0] * jtj[1][1] - jtj[0][1] * jtj[1][0]
            if abs(det) < 1e-12:
                break
            dx = (jtj[1][1] * jtr[0] - jtj[0][1] * jtr[1]) / det
            dy = (jtj[0][0] * jtr[1] - jtj[1][0] * jtr[0]) / det
            x, y = x - dx, y - dy
            if math.hypot(dx, dy) < 1e-10:
                break
        sum2 = 0.0
        for b, r in used:
            bx, by, bz = self.beacons[b]
            sum2 += (math.sqrt((x - bx) ** 2 + (y - by) ** 2 + (z - bz) ** 2) - r) ** 2
        return x, y, math.sqrt(sum2 / len(used))


def main():
    est = Estimator()
    version = PROTOCOL
    configured = False
    pending = None  # (beacons left, options left) while a CONFIG is being read
    out = sys.stdout

    def send(payload):
        out.write(seal(payload))
        out.flush()

    def ready():
        if version >= 2:
            send("READY %s %d %d" % (text("python example (stdlib)"), CAP_STATELESS, MAX_BEACONS))
        else:
            send("READY %s" % text("python example (stdlib)"))

    for raw in sys.stdin:
        line = raw.rstrip("\r\n")
        star = line.rfind("*")
        if star < 0 or len(raw) > 4096:
            send("ERROR checksum %s" % text("no checksum"))
            continue
        payload, crc = line[:star], line[star + 1:]
        if crc.lower() != "%08x" % (zlib.crc32(payload.encode("ascii", "replace")) & 0xFFFFFFFF):
            send("ERROR checksum %s" % text("wrong checksum"))
            continue
        tok = payload.split(" ")
        kind = tok[0]
        try:
            if pending is not None and kind in ("BEACON", "OPTION"):
                beacons_left, options_left, refusal = pending
                if kind == "BEACON":
                    est.beacons.append((float(tok[3]), float(tok[4]), float(tok[5])))
                    beacons_left -= 1
                else:
                    refusal = refusal or "unknown option '%s'" % untext(tok[1])
                    options_left -= 1
                pending = (beacons_left, options_left, refusal)
                if beacons_left == 0 and options_left == 0:
                    pending = None
                    if refusal:
                        configured = False
                        send("ERROR create %s" % text(refusal))
                    else:
                        configured = True
                        ready()
            elif kind == "HELLO":
                offer = int(tok[1])
                if offer < 1 or int(tok[2]) != ABI:
                    send("ERROR version %s" % text("speaks protocol 1-2, ABI 1"))
                    return
                version = min(offer, PROTOCOL)
                send("HELLO %d %d estimator %s 1.0" % (version, ABI, text("python-example")))
            elif kind == "CONFIG":
                est.sound_speed_mps = float(tok[2])
                est.turnaround_s = float(tok[3])
                nb, nopt = int(tok[4]), int(tok[5])
                sigma_s = float(tok[6]) if len(tok) > 6 else 0.0
                est.range_sigma_m = sigma_s * est.sound_speed_mps
                est.beacons = []
                refusal = None
                if not 3 <= nb <= MAX_BEACONS:
                    refusal = "needs 3 to %d beacons, got %d" % (MAX_BEACONS, nb)
                if nb + nopt == 0:
                    send("ERROR create %s" % text(refusal or "no beacons"))
                else:
                    pending = (nb, nopt, refusal)
            elif kind == "RESET":
                if configured:
                    ready()
                else:
                    send("ERROR sequence %s" % text("RESET before CONFIG"))
            elif kind == "PING":
                if not configured:
                    send("ERROR sequence %s" % text("PING before CONFIG"))
                    continue
                ping_id = tok[1]
                depth_m = number(tok[3])
                n = int(tok[7])
                twtt_s = [number(t) for t in tok[8:8 + n]]
                status, pos, flags, reason, used = est.fix(depth_m, twtt_s)
                x, y, z = pos if pos else (math.nan, math.nan, math.nan)
                fields = "FIX %s %s %d %s %s %s 0 %s" % (
                    ping_id, status, 1 if pos else 0, num(x), num(y), num(z), text(reason))
                if version >= 2:
                    fields += " %d %d" % (flags if pos else 0, used if pos else 0)
                send(fields)
            elif kind == "BYE":
                send("BYE")
                return
            else:
                send("ERROR syntax %s" % text("unknown message " + kind))
        except (IndexError, ValueError) as e:
            send("ERROR syntax %s" % text("%s: %s" % (kind, e)))


if __name__ == "__main__":
    main()
