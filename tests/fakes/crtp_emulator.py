"""A Crazyflie that real cflib connects to: CRTP over UDP on 127.0.0.1 (cflib's udp:// driver).

One UDP datagram = one CRTP packet (header byte + ≤ 30 bytes), as in
``cflib/crtp/udpdriver.py``. Implemented, byte for byte as cflib 0.1.34 expects:

* link control: null/scan probe, ``Bitcraze Crazyflie`` source magic, echo (latency pings);
* platform: CRTP protocol version (12: supervisor port, TOC/param v2);
* log: reset, TOC info/items v2 (CRC, count), create/append/start/stop/delete blocks v2,
  periodic block data with 24-bit millisecond timestamps;
* param: TOC v2, read, write (echoed as the value update), misc set-by-name;
* memory: one trajectory memory (count, details, write with acks, read);
* high-level commander: takeoff2, land2, stop, go_to (v1 and v2, linear or smooth),
  define/start trajectory (Poly4D pieces from trajectory memory);
* supervisor: state bitfield, arming (refused while the estimator has not converged or
  the battery is low), emergency stop (also the legacy localization e-stop), recovery;
* localization: extpos (motion capture) feeds the estimator.

Simulated-vehicle convention (what ``stl_preflight.vehicle.crazyflie`` checks): a read-only
``sim.simulated`` uint8 param equal to 1. Real firmware has no ``sim`` param group, so a
real Crazyflie is never taken for a simulator; ``simulated=False`` here imitates one.

The vehicle is a point mass tracking the commander's setpoint (critically damped, ω = 6
rad/s); the Kalman variances ``kalman.varP*`` decay after ``kalman.resetEstimation`` (with
``positioning="extpos"`` only while extpos packets arrive). Its clock runs ``time_scale``
times faster than the wall clock. ``drop_link(s)`` goes silent (no rx, no tx) for ``s``
wall seconds. Every loop is bounded; ``close()`` stops all threads.
"""

from __future__ import annotations

import contextlib
import math
import socket
import struct
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

LOG_TOC: list[tuple[str, str, int]] = [  # group, name, type id (cflib LogTocElement.types)
    ("stateEstimate", "x", 7),
    ("stateEstimate", "y", 7),
    ("stateEstimate", "z", 7),
    ("stateEstimate", "vx", 7),
    ("stateEstimate", "vy", 7),
    ("stateEstimate", "vz", 7),
    ("pm", "vbat", 7),
    ("kalman", "varPX", 7),
    ("kalman", "varPY", 7),
    ("kalman", "varPZ", 7),
    ("supervisor", "info", 2),
]
LOG_FMT = {1: "<B", 2: "<H", 3: "<L", 4: "<b", 5: "<h", 6: "<i", 7: "<f", 8: "<e"}
PARAM_FMT = {0x08: "<B", 0x09: "<H", 0x0A: "<L", 0x00: "<b", 0x01: "<h", 0x02: "<i", 0x06: "<f"}
TRAJ_MEM_SIZE = 4096
PROTOCOL_VERSION = 12


@dataclass
class _Seg:
    """A setpoint segment: p(τ) for τ in [0, duration] (vehicle time since t_start)."""

    t_start: float
    duration: float
    fn: Callable[[float], tuple[list[float], list[float]]]
    kind: str


@dataclass
class _Block:
    ids: list[tuple[int, int]] = field(default_factory=list)  # (toc ident, fetch type)
    period_s: float = 0.1
    running: bool = False
    next_t: float = 0.0


class CrazyflieEmulator:
    def __init__(
        self,
        *,
        start: tuple[float, float, float] = (0.0, 0.0, 0.0),
        time_scale: float = 1.0,
        simulated: bool = True,
        battery_v: float = 4.1,
        positioning: str = "internal",
    ) -> None:
        self.time_scale = time_scale
        self.simulated = simulated
        self.battery_v = battery_v
        self.positioning = positioning
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(0.05)
        self.port = self.sock.getsockname()[1]
        self.peer: tuple[str, int] | None = None
        self.lock = threading.RLock()
        self.stop_event = threading.Event()
        self.t = 0.0
        self.p = list(start)
        self.v = [0.0, 0.0, 0.0]
        self.sp_p = list(start)
        self.sp_v = [0.0, 0.0, 0.0]
        self.seg: _Seg | None = None
        self.armed = False
        self.flying = False
        self.locked = False
        self.arm_requests = 0
        self.ever_armed = False
        self.commands: list[str] = []
        self.var = 1.0
        self.converging = False
        self.last_extpos_t = -1e9
        self.extpos: list[float] | None = None
        self.blocks: dict[int, _Block] = {}
        self.mem = bytearray(TRAJ_MEM_SIZE)
        self.trajectories: dict[int, tuple[int, int]] = {}  # id -> (offset, n pieces)
        self.drop_until = 0.0
        self.params: list[
            tuple[str, str, int, bool, float]
        ] = [  # group, name, type, read-only, value
            ("kalman", "resetEstimation", 0x08, False, 0),
            ("stabilizer", "estimator", 0x08, False, 2),
            ("commander", "enHighLevel", 0x08, False, 1),
        ]
        if simulated:
            self.params.append(("sim", "simulated", 0x08, True, 1))
        self._threads = [
            threading.Thread(target=self._rx_loop, name="crtp-emu-rx", daemon=True),
            threading.Thread(target=self._physics_loop, name="crtp-emu-phys", daemon=True),
        ]
        for th in self._threads:
            th.start()

    # ------------------------------------------------------------------ public
    @property
    def uri(self) -> str:
        return f"udp://127.0.0.1:{self.port}"

    def drop_link(self, wall_s: float) -> None:
        self.drop_until = time.monotonic() + wall_s

    def true_position(self) -> tuple[float, float, float]:
        with self.lock:
            return (self.p[0], self.p[1], self.p[2])

    def close(self) -> None:
        self.stop_event.set()
        for th in self._threads:
            th.join(timeout=2.0)
        self.sock.close()

    def __enter__(self) -> CrazyflieEmulator:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # ------------------------------------------------------------------ io
    def _dropped(self) -> bool:
        return time.monotonic() < self.drop_until

    def _send(self, port: int, channel: int, data: bytes) -> None:
        if self.peer is None or self._dropped():
            return
        header = ((port & 0x0F) << 4) | (3 << 2) | (channel & 0x03)
        with contextlib.suppress(OSError):
            self.sock.sendto(bytes([header]) + data, self.peer)

    def _rx_loop(self) -> None:
        while not self.stop_event.is_set():
            try:
                raw, addr = self.sock.recvfrom(64)
            except (TimeoutError, OSError):
                continue
            if not raw or self._dropped():
                continue
            self.peer = addr
            with self.lock:
                self._handle(raw[0], bytes(raw[1:]))

    def _handle(self, header: int, data: bytes) -> None:
        port, ch = (header & 0xF0) >> 4, header & 0x03
        if header == 0xFF:
            self._send(15, 3, b"")
        elif port == 15:
            if ch == 0:
                self._send(15, 0, data)  # echo
            elif ch == 1:
                self._send(15, 1, b"Bitcraze Crazyflie")
        elif port == 13 and ch == 1 and data[:1] == b"\x00":
            self._send(13, 1, bytes([0, PROTOCOL_VERSION]))
        elif port == 5:
            self._log(ch, data)
        elif port == 2:
            self._param(ch, data)
        elif port == 4:
            self._memory(ch, data)
        elif port == 8:
            self._hl(data)
        elif port == 9:
            self._supervisor(ch, data)
        elif port == 6:
            if ch == 0 and len(data) >= 12:
                self.extpos = list(struct.unpack("<fff", data[:12]))
                self.last_extpos_t = self.t
            elif ch == 1 and data[:1] == b"\x03":
                self._estop("localization emergency stop")
        elif port == 3 and len(data) >= 14:
            _roll, _pitch, _yaw, thrust = struct.unpack("<fffH", data[:14])
            if thrust == 0 and self.flying:
                self._estop("zero-thrust setpoint while flying")

    # ------------------------------------------------------------------ TOCs
    def _toc(self, port: int, data: bytes, items: list[tuple[str, str, int]], crc: int) -> None:
        cmd = data[0]
        if cmd == 3:  # info v2: count, crc
            self._send(port, 0, struct.pack("<BHI", 3, len(items), crc) + bytes([16, 16]))
        elif cmd == 2 and len(data) >= 3:
            idx = data[1] | (data[2] << 8)
            if idx < len(items):
                group, name, typ = items[idx]
                self._send(
                    port,
                    0,
                    struct.pack("<BH", 2, idx)
                    + bytes([typ])
                    + group.encode()
                    + b"\0"
                    + name.encode()
                    + b"\0",
                )

    def _log(self, ch: int, data: bytes) -> None:
        if ch == 0:
            self._toc(5, data, LOG_TOC, 0x5EEDC0DE)
            return
        cmd = data[0]
        if cmd == 5:  # reset
            self.blocks.clear()
            self._send(5, 1, bytes([5, 0, 0]))
        elif cmd in (6, 7):  # create / append v2
            bid = data[1]
            block = self.blocks.setdefault(bid, _Block()) if cmd == 7 else _Block()
            body = data[2:]
            for i in range(0, len(body) - 2, 3):
                fetch = body[i] & 0x0F
                ident = body[i + 1] | (body[i + 2] << 8)
                block.ids.append((ident, fetch))
            self.blocks[bid] = block
            self._send(5, 1, bytes([cmd, bid, 0]))
        elif cmd == 3:  # start
            bid, period = data[1], data[2]
            if bid in self.blocks:
                b = self.blocks[bid]
                b.period_s, b.running, b.next_t = period * 0.01, True, self.t
                self._send(5, 1, bytes([3, bid, 0]))
            else:
                self._send(5, 1, bytes([3, bid, 2]))
        elif cmd == 4:  # stop
            if data[1] in self.blocks:
                self.blocks[data[1]].running = False
            self._send(5, 1, bytes([4, data[1], 0]))
        elif cmd == 2:  # delete
            self.blocks.pop(data[1], None)
            self._send(5, 1, bytes([2, data[1], 0]))

    def _log_value(self, ident: int) -> float:
        group, name, _ = LOG_TOC[ident]
        est = self._estimate()
        table = {
            "x": est[0],
            "y": est[1],
            "z": est[2],
            "vx": self.v[0],
            "vy": self.v[1],
            "vz": self.v[2],
        }
        if group == "stateEstimate":
            return table[name]
        if group == "pm":
            return self.battery_v
        if group == "kalman":
            return self.var
        return float(self._bitfield())

    def _estimate(self) -> list[float]:
        if self.positioning == "extpos" and self.extpos is not None:
            return list(self.extpos)
        return list(self.p)

    def _param(self, ch: int, data: bytes) -> None:
        items = [(g, n, t | (0x40 if ro else 0)) for g, n, t, ro, _ in self.params]
        if ch == 0:
            self._toc(2, data, items, 0xC0FFEE00 + len(items))
        elif ch == 1 and len(data) >= 2:  # read: id, status, value
            idx = data[0] | (data[1] << 8)
            if idx < len(self.params):
                _, _, typ, _, value = self.params[idx]
                self._send(2, 1, data[:2] + b"\0" + struct.pack(PARAM_FMT[typ], _cast(typ, value)))
        elif ch == 2 and len(data) >= 3:  # write: id, value → echoed as update
            idx = data[0] | (data[1] << 8)
            if idx < len(self.params):
                g, n, typ, ro, _ = self.params[idx]
                value = struct.unpack(
                    PARAM_FMT[typ], data[2 : 2 + struct.calcsize(PARAM_FMT[typ])]
                )[0]
                if not ro:
                    self.params[idx] = (g, n, typ, ro, value)
                    self._param_written(g, n, value)
                self._send(
                    2, 2, data[:2] + struct.pack(PARAM_FMT[typ], _cast(typ, self.params[idx][4]))
                )

    def _param_written(self, group: str, name: str, value: float) -> None:
        self.commands.append(f"param {group}.{name}={value:g}")
        if (group, name) == ("kalman", "resetEstimation") and value:
            self.var = 1.0
            self.converging = True

    def _memory(self, ch: int, data: bytes) -> None:
        if ch == 0:
            if data[0] == 1:
                self._send(4, 0, bytes([1, 1]))
            elif data[0] == 2 and data[1] == 0:
                self._send(4, 0, bytes([2, 0, 0x12]) + struct.pack("<I", TRAJ_MEM_SIZE) + bytes(8))
        elif ch == 2 and len(data) >= 5:  # write
            mem_id, addr = data[0], struct.unpack("<I", data[1:5])[0]
            chunk = data[5:]
            ok = mem_id == 0 and addr + len(chunk) <= TRAJ_MEM_SIZE
            if ok:
                self.mem[addr : addr + len(chunk)] = chunk
            self._send(4, 2, bytes([mem_id]) + struct.pack("<IB", addr, 0 if ok else 1))
        elif ch == 1 and len(data) >= 6:  # read
            mem_id, addr, n = data[0], struct.unpack("<I", data[1:5])[0], data[5]
            self._send(
                4,
                1,
                bytes([mem_id]) + struct.pack("<IB", addr, 0) + bytes(self.mem[addr : addr + n]),
            )

    # ------------------------------------------------------------------ commanders
    def _hl(self, data: bytes) -> None:
        cmd = data[0]
        if cmd == 7:  # takeoff2
            _, _, height, _, _, dur = struct.unpack("<BBff?f", data[:15])
            self.commands.append(f"takeoff {height:.2f} {dur:.2f}")
            if self.armed and not self.locked:
                self.flying = True
                goal = [self.p[0], self.p[1], height]
                self._start_seg(goal, dur, linear=False, kind="takeoff")
        elif cmd == 8:  # land2
            _, _, height, _, _, dur = struct.unpack("<BBff?f", data[:15])
            self.commands.append(f"land {height:.2f} {dur:.2f}")
            if self.flying:
                self._start_seg(
                    [self.sp_p[0], self.sp_p[1], height], dur, linear=False, kind="land"
                )
        elif cmd == 3:
            self.commands.append("stop")
            self._estop("high-level stop")
        elif cmd in (4, 12):  # go_to v1 / v2
            if cmd == 4:
                _, _, rel, x, y, z, _, dur = struct.unpack("<BBBfffff", data[:23])
                linear = False
            else:
                _, _, rel, linear, x, y, z, _, dur = struct.unpack("<BBBBfffff", data[:24])
            goal = [x, y, z] if not rel else [self.sp_p[0] + x, self.sp_p[1] + y, self.sp_p[2] + z]
            self.commands.append(f"go_to {goal[0]:.2f} {goal[1]:.2f} {goal[2]:.2f} {dur:.2f}")
            if self.flying:
                self._start_seg(goal, dur, linear=bool(linear), kind="go_to")
        elif cmd == 6:  # define trajectory
            _, tid, _, _, offset, n = struct.unpack("<BBBBIB", data[:9])
            self.trajectories[tid] = (offset, n)
        elif cmd in (5, 13):  # start trajectory
            if cmd == 5:
                _, _, rel, _, tid, scale = struct.unpack("<BBBBBf", data[:9])
            else:
                _, _, rel, _, _, tid, scale = struct.unpack("<BBBBBBf", data[:10])
            if self.flying and tid in self.trajectories:
                self._start_poly(tid, scale, bool(rel))

    def _start_seg(self, goal: list[float], dur: float, *, linear: bool, kind: str) -> None:
        p0, v0 = list(self.sp_p), list(self.sp_v)
        dur = max(dur, 1e-3)

        def fn(tau: float) -> tuple[list[float], list[float]]:
            s = min(max(tau / dur, 0.0), 1.0)
            if linear:
                return [a + s * (b - a) for a, b in zip(p0, goal, strict=True)], [
                    (b - a) / dur if s < 1 else 0.0 for a, b in zip(p0, goal, strict=True)
                ]
            # quintic from (p0, v0, 0) to (goal, 0, 0)
            out_p, out_v = [], []
            for a, va, b in zip(p0, v0, goal, strict=True):
                c = _quintic(a, va * dur, b)
                out_p.append(sum(ci * s**i for i, ci in enumerate(c)))
                out_v.append(sum(i * ci * s ** (i - 1) for i, ci in enumerate(c) if i) / dur)
            return out_p, out_v

        self.seg = _Seg(self.t, dur, fn, kind)

    def _start_poly(self, tid: int, scale: float, relative: bool) -> None:
        offset, n = self.trajectories[tid]
        pieces = []
        for i in range(n):
            vals = struct.unpack("<33f", bytes(self.mem[offset + 132 * i : offset + 132 * (i + 1)]))
            pieces.append((vals[0:8], vals[8:16], vals[16:24], vals[32]))
        shift = list(self.sp_p) if relative else [0.0, 0.0, 0.0]
        total = sum(p[3] for p in pieces) * scale

        def fn(tau: float) -> tuple[list[float], list[float]]:
            t = min(max(tau / scale, 0.0), sum(p[3] for p in pieces))
            for cx, cy, cz, d in pieces:
                if t <= d or (cx, cy, cz, d) == pieces[-1]:
                    t = min(t, d)
                    pos = [
                        sum(c * t**k for k, c in enumerate(cs)) + sh
                        for cs, sh in zip((cx, cy, cz), shift, strict=True)
                    ]
                    vel = [
                        sum(k * c * t ** (k - 1) for k, c in enumerate(cs) if k) / scale
                        for cs in (cx, cy, cz)
                    ]
                    return pos, vel
                t -= d
            return list(self.sp_p), [0.0, 0.0, 0.0]

        self.seg = _Seg(self.t, total, fn, "trajectory")

    def _supervisor(self, ch: int, data: bytes) -> None:
        cmd = data[0]
        if cmd == 0x0C:
            self._send(9, 0, bytes([0x8C]) + struct.pack("<H", self._bitfield()))
        elif cmd == 0x01:
            do_arm = bool(data[1])
            self.arm_requests += 1
            ok = (not do_arm) or self._can_be_armed()
            if ok:
                self.armed = do_arm
                self.ever_armed = self.ever_armed or do_arm
            self.commands.append(f"arm {do_arm} -> {ok}")
            self._send(9, 1, bytes([0x81, int(ok), int(self.armed)]))
        elif cmd == 0x03:
            self._estop("supervisor emergency stop")
        elif cmd == 0x02:
            self.locked = False
            self._send(9, 1, bytes([0x82, 1, 1]))

    def _can_be_armed(self) -> bool:
        return not self.locked and self.var < 1e-3 and self.battery_v > 3.3

    def _bitfield(self) -> int:
        bits = [
            self._can_be_armed(),
            self.armed,
            False,
            self.armed,
            self.flying,
            False,
            self.locked,
            False,
            self.seg is not None,
            self.seg is None or self.t > self.seg.t_start + self.seg.duration,
            False,
        ]
        return sum(1 << i for i, b in enumerate(bits) if b)

    def _estop(self, why: str) -> None:
        self.commands.append(f"estop: {why}")
        self.armed = False
        self.flying = False
        self.locked = True
        self.seg = None

    # ------------------------------------------------------------------ physics
    def _physics_loop(self) -> None:
        dt = 0.01
        wall0, sim0 = time.monotonic(), self.t
        while not self.stop_event.is_set():
            with self.lock:
                for _ in range(2):
                    self._step(dt)
                elapsed = self.t - sim0
            lag = elapsed / self.time_scale - (time.monotonic() - wall0)
            if lag > 0:
                time.sleep(min(lag, 0.05))

    def _step(self, dt: float) -> None:
        if self.converging:
            fresh = self.positioning != "extpos" or self.t - self.last_extpos_t < 0.3
            self.var = self.var * math.exp(-dt / 0.05) if fresh else min(1.0, self.var * 1.05)
        if self.seg is not None:
            tau = self.t - self.seg.t_start
            self.sp_p, self.sp_v = self.seg.fn(tau)
            if tau >= self.seg.duration and self.seg.kind == "land":
                self.seg = None
                if self.sp_p[2] <= 0.05:
                    self.flying = False
        if self.flying:
            w = 6.0
            for i in range(3):
                a = w * w * (self.sp_p[i] - self.p[i]) + 2 * w * (self.sp_v[i] - self.v[i])
                self.v[i] += a * dt
                self.p[i] += self.v[i] * dt
        else:  # on the ground (or falling: an e-stop drops it)
            self.v = [0.0, 0.0, 0.0]
            self.p[2] = 0.0
            self.sp_p, self.sp_v = list(self.p), [0.0, 0.0, 0.0]
        self.t += dt
        self.battery_v -= 1e-5 * dt if self.flying else 0.0
        for bid, block in self.blocks.items():
            if block.running and self.t >= block.next_t:
                block.next_t += block.period_s
                ts = int(self.t * 1000) & 0xFFFFFF
                payload = bytes([bid]) + struct.pack("<I", ts)[:3]
                for ident, fetch in block.ids:
                    payload += struct.pack(LOG_FMT[fetch], _cast_log(fetch, self._log_value(ident)))
                self._send(5, 2, payload)


def _quintic(a: float, v: float, b: float) -> list[float]:
    """Coefficients in s ∈ [0, 1] from (a, v, 0) to (b, 0, 0) (v already scaled by the duration)."""
    d = b - a
    return [a, v, 0.0, 10 * d - 6 * v, -15 * d + 8 * v, 6 * d - 3 * v]


def _cast(typ: int, value: float) -> float | int:
    return float(value) if typ == 0x06 else int(value)


def _cast_log(typ: int, value: float) -> float | int:
    return float(value) if typ in (7, 8) else int(value)
