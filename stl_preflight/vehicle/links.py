"""Vehicle link URIs: parsed and allow-listed per backend before any library sees them.

Why. A ``uri`` argument comes from an LLM, which can be prompt-injected, and the vehicle
libraries interpret their connection strings generously: ``pymavlink.mavutil.
mavlink_connection`` *executes* a path that contains ``/bin/`` or ends in ``.elf``, opens
any other existing file as a log, and treats anything else as a serial port. So a uri is
parsed here into a ``VehicleLink`` — the transport, a normalised connection string built
from the parsed parts (never the caller's text) and the key of the physical link — and
everything that is not one of these forms is refused with a ``VehicleError``:

MAVLink (``backend="mavlink"``)
    ``udp:HOST:PORT`` (pymavlink's legacy spelling of ``udpin``), ``udpin:HOST:PORT``,
    ``udpout:HOST:PORT``, ``udpbcast:HOST:PORT``, ``tcp:HOST:PORT``, ``tcpin:HOST:PORT``;
    a serial port ``/dev/ttyNAME`` or ``COMn`` with an optional baud rate, written
    ``/dev/ttyACM0,57600`` or ``/dev/ttyACM0?baud=57600`` (default 115200, pymavlink's).
Crazyflie (``backend="crazyflie"``)
    ``radio://DONGLE/CHANNEL/RATE[/ADDRESS][?rate_limit=N]`` (channel 0-125, rate 250K, 1M
    or 2M, address up to 10 hex digits), ``udp://HOST:PORT`` and ``usb://N`` (cflib's USB
    driver).

HOST is a dotted IPv4 address or a DNS name (letters, digits, ``-``, ``.``), PORT 1-65535.
A uri is at most ``MAX_URI_CHARS`` printable ASCII characters without spaces.

``key`` names the physical link for the one-flight-per-link lock (``flights.py``): the
local port for the listening transports (``udpin``/``tcpin``: two listeners on one port
would share the vehicle's packets), host and port for the connecting ones, the device for
serial and USB, channel + address for the radio (the vehicle, whichever dongle
reaches it).

The backends parse again before opening (defence in depth) and open the transport
class that matches the parsed kind, so pymavlink's dispatcher never sees a string.
"""

from __future__ import annotations

import ipaddress
import re
from dataclasses import dataclass

from stl_preflight.errors import VehicleError

MAX_URI_CHARS = 256
SERIAL_BAUDS = (
    9600,
    19200,
    38400,
    57600,
    115200,
    230400,
    460800,
    500000,
    921600,
    1000000,
    1500000,
    2000000,
    3000000,
)
DEFAULT_BAUD = 115200

_HOST = r"[A-Za-z0-9](?:[A-Za-z0-9.-]{0,251}[A-Za-z0-9])?"
_NET = re.compile(rf"(udp|udpin|udpout|udpbcast|tcp|tcpin):({_HOST}):([0-9]{{1,5}})")
_SERIAL = re.compile(
    r"(/dev/tty[A-Za-z0-9_.-]{1,64}|COM[0-9]{1,3})(?:,([0-9]{1,7})|\?baud=([0-9]{1,7}))?"
)
_RADIO = re.compile(
    r"radio://([0-9]{1,2})/([0-9]{1,3})/(250K|1M|2M)(?:/([0-9A-Fa-f]{1,10}))?(?:\?rate_limit=([0-9]{1,4}))?"
)
_CF_UDP = re.compile(rf"udp://({_HOST}):([0-9]{{1,5}})")
_USB = re.compile(r"usb://([0-9]{1,2})")

MAVLINK_EXAMPLES = (
    "udpin:0.0.0.0:14540, udpout:127.0.0.1:14580, tcp:127.0.0.1:5760 or /dev/ttyACM0,57600"
)
CRAZYFLIE_EXAMPLES = "radio://0/80/2M/E7E7E7E7E7, udp://127.0.0.1:19850 or usb://0"


@dataclass(frozen=True)
class VehicleLink:
    """A parsed, allow-listed vehicle link (see the module docstring)."""

    backend: str  # "mavlink" | "crazyflie"
    kind: str  # udpin udpout udpbcast tcp tcpin serial | radio udp usb
    connection: str  # normalised string for the library, built from the parsed parts
    key: str  # the physical link, for the one-flight-per-link lock
    host: str | None = None
    port: int | None = None
    baud: int | None = None


def parse_vehicle_uri(backend: str, uri: object) -> VehicleLink:
    """The ``VehicleLink`` of ``uri`` on ``backend``, or ``VehicleError`` (code ``bad_uri``)."""
    if backend == "mavlink":
        text = _clean(backend, uri, MAVLINK_EXAMPLES)
        return _mavlink(text)
    if backend == "crazyflie":
        text = _clean(backend, uri, CRAZYFLIE_EXAMPLES)
        return _crazyflie(text)
    raise VehicleError(
        f"backend {backend!r} has no vehicle link uri",
        fix="use backend 'mavlink' or 'crazyflie' with a uri, or 'sim' without one",
        code="bad_uri",
    )


def _refuse(backend: str, uri: str, why: str, examples: str) -> VehicleError:
    shown = uri if len(uri) <= 80 else uri[:77] + "..."
    return VehicleError(
        f"{backend} uri {shown!r} is not allowed: {why}",
        fix=f"pass the vehicle's link in one of the allowed forms, e.g. {examples} "
        "(files, programs and other devices are never opened)",
        code="bad_uri",
    )


def _clean(backend: str, uri: object, examples: str) -> str:
    if not isinstance(uri, str) or not uri:
        raise VehicleError(
            f"backend {backend!r} needs a uri (a string), got {type(uri).__name__}",
            fix=f"pass uri, e.g. {examples}",
            code="missing_uri",
        )
    if len(uri) > MAX_URI_CHARS:
        raise _refuse(backend, uri, f"longer than {MAX_URI_CHARS} characters", examples)
    if not all("!" <= ch <= "~" for ch in uri):
        raise _refuse(backend, uri, "only printable ASCII without spaces is allowed", examples)
    return uri


def _port(backend: str, uri: str, text: str, examples: str) -> int:
    port = int(text)
    if not 1 <= port <= 65535:
        raise _refuse(backend, uri, f"port {port} is outside 1-65535", examples)
    return port


def _host(backend: str, uri: str, host: str, examples: str) -> str:
    if re.fullmatch(r"[0-9.]+", host):
        try:
            return str(ipaddress.IPv4Address(host))
        except ValueError:
            raise _refuse(backend, uri, f"{host!r} is not an IPv4 address", examples) from None
    if ".." in host:
        raise _refuse(backend, uri, f"{host!r} is not a host name", examples)
    host = host.lower()
    return "127.0.0.1" if host == "localhost" else host


def _mavlink(uri: str) -> VehicleLink:
    ex = MAVLINK_EXAMPLES
    net = _NET.fullmatch(uri)
    if net is not None:
        scheme, host_text, port_text = net.groups()
        kind = "udpin" if scheme == "udp" else scheme
        host = _host("mavlink", uri, host_text, ex)
        port = _port("mavlink", uri, port_text, ex)
        listening = kind in ("udpin", "tcpin")
        key = (
            f"mavlink:{kind[:3]}-listen:{port}"
            if listening
            else f"mavlink:{kind[:3]}:{host}:{port}"
        )
        return VehicleLink(
            backend="mavlink",
            kind=kind,
            connection=f"{kind}:{host}:{port}",
            key=key,
            host=host,
            port=port,
        )
    serial = _SERIAL.fullmatch(uri)
    if serial is not None:
        device, baud_a, baud_b = serial.groups()
        if ".." in device or device.lower().endswith(".elf"):
            raise _refuse("mavlink", uri, "not a serial device name", ex)
        baud = int(baud_a or baud_b or DEFAULT_BAUD)
        if baud not in SERIAL_BAUDS:
            raise _refuse(
                "mavlink", uri, f"baud {baud} is not one of {', '.join(map(str, SERIAL_BAUDS))}", ex
            )
        return VehicleLink(
            backend="mavlink", kind="serial", connection=device, key=f"serial:{device}", baud=baud
        )
    why = (
        "only udp/udpin/udpout/udpbcast/tcp/tcpin HOST:PORT or a serial port /dev/tty*, COMn "
        "is accepted"
    )
    raise _refuse("mavlink", uri, why, ex)


def _crazyflie(uri: str) -> VehicleLink:
    ex = CRAZYFLIE_EXAMPLES
    radio = _RADIO.fullmatch(uri)
    if radio is not None:
        dongle, channel_text, rate, address, rate_limit = radio.groups()
        channel = int(channel_text)
        if channel > 125:
            raise _refuse("crazyflie", uri, f"radio channel {channel} is outside 0-125", ex)
        addr = (address or "E7E7E7E7E7").upper().rjust(10, "0")
        text = f"radio://{int(dongle)}/{channel}/{rate}/{addr}"
        if rate_limit is not None:
            text += f"?rate_limit={int(rate_limit)}"
        return VehicleLink(
            backend="crazyflie",
            kind="radio",
            connection=text,
            key=f"crazyflie:radio:{channel}:{addr}",
        )
    udp = _CF_UDP.fullmatch(uri)
    if udp is not None:
        host = _host("crazyflie", uri, udp.group(1), ex)
        port = _port("crazyflie", uri, udp.group(2), ex)
        return VehicleLink(
            backend="crazyflie",
            kind="udp",
            connection=f"udp://{host}:{port}",
            key=f"crazyflie:udp:{host}:{port}",
            host=host,
            port=port,
        )
    usb = _USB.fullmatch(uri)
    if usb is not None:
        n = int(usb.group(1))
        return VehicleLink(backend="crazyflie", kind="usb", connection=f"usb://{n}", key=f"usb:{n}")
    why = "only radio://DONGLE/CHANNEL/RATE[/ADDRESS], udp://HOST:PORT or usb://N is accepted"
    raise _refuse("crazyflie", uri, why, ex)
