"""Where the bridge's AGVs connect, and how (issue 33): ``mqtt://`` or ``mqtts://`` (TLS),
the CA to trust, a client certificate, a login; and the check before SUMO starts.

:func:`endpoint` turns the options into an :class:`Endpoint` or a one-line error naming the
option (a bad URL, an unreadable CA, certificate, key or password file, a certificate
without its key). One TLS context serves every AGV's client: paho's ``tls_set`` makes one
per client, which with the system's trust store took 53 ms and the whole store in memory
each (32 s for 600 AGVs).

:func:`probe` connects one client the way an AGV's client will (TCP, TLS handshake,
CONNACK, SUBACK of its topics) and disconnects, so that an unreachable broker, an
untrusted certificate or a host name it does not name, a refused login and a refused
subscription are each a one-line error before SUMO starts. The same messages serve the
AGVs' own clients later.
"""

from __future__ import annotations

import os
import ssl
import time
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import urlsplit

from agvsumo.errors import AgvsumoError

PORTS = {"mqtt": 1883, "mqtts": 8883}  # the default port of each scheme
PROBE_TIMEOUT = 10.0  # s for the broker's CONNACK and SUBACK
#: CONNACK reasons that no retry mends: bad user name or password, not authorised (MQTT 5's
#: codes, as paho gives 3.1.1's 4 and 5)
LOGIN_REFUSED = (134, 135)
_HOST_MISMATCH = (62, 64)  # X509_V_ERR_HOSTNAME_MISMATCH, X509_V_ERR_IP_ADDRESS_MISMATCH


@dataclass(frozen=True)
class Security:
    """The options of ``vda5050`` for TLS and a login (the password never on the command
    line: from an environment variable or a file)."""

    ca: Path | None = None  # CA bundle to trust (mqtts:// without it: the system's store)
    cert: Path | None = None  # client certificate, with key
    key: Path | None = None
    username: str | None = None
    password_env: str | None = None  # an environment variable that holds the password
    password_file: Path | None = None  # a file whose first line is the password
    insecure: bool = False  # no check of the broker's certificate and host name


@dataclass(frozen=True)
class Endpoint:
    """A broker checked: its address, the TLS context (None: plain MQTT), the login."""

    url: str  # scheme://host:port, for messages
    host: str
    port: int
    tls: ssl.SSLContext | None = None
    insecure: bool = False
    ca: Path | None = None
    cert: bool = False  # a client certificate given
    username: str | None = None
    password: str | None = field(default=None, repr=False)

    def configure(self, client) -> None:
        """Give a paho client this endpoint's TLS and login (before it connects)."""
        if self.tls is not None:
            client.tls_set_context(self.tls)
            client.tls_insecure_set(self.insecure)
        if self.username is not None:
            client.username_pw_set(self.username, self.password)


def endpoint(url: str, security: Security | None = None) -> Endpoint:
    """The broker of ``--broker url`` with ``security``, or a one-line error naming what is
    wrong with them."""
    scheme, host, port = parse_broker(url)
    s = security or Security()
    if scheme == "mqtt":
        tls_only = [n for n, v in (("--ca", s.ca), ("--cert", s.cert), ("--key", s.key),
                                   ("--insecure", s.insecure)) if v]  # fmt: skip
        if tls_only:
            raise AgvsumoError(f"{tls_only[0]} needs TLS: --broker mqtts://{host}:{port}")
    if (s.cert is None) != (s.key is None):
        raise AgvsumoError("--cert and --key go together: the client certificate and its key")
    password = _password(s)
    if password is not None and s.username is None:
        raise AgvsumoError("a password needs --username")
    tls = _tls_context(s) if scheme == "mqtts" else None
    return Endpoint(f"{scheme}://{host}:{port}", host, port, tls, s.insecure, s.ca,
                    s.cert is not None, s.username, password)  # fmt: skip


def parse_broker(url: str) -> tuple[str, str, int]:
    """``(scheme, host, port)`` of ``mqtt://HOST[:PORT]`` (port 1883 by default) or
    ``mqtts://HOST[:PORT]`` (8883), or a one-line error naming it.

    >>> parse_broker("mqtts://broker.example")
    ('mqtts', 'broker.example', 8883)
    """
    parts = urlsplit(url)
    if parts.scheme not in PORTS or not parts.hostname or parts.path not in ("", "/"):
        raise AgvsumoError(f"--broker {url!r}: expected mqtt://HOST[:PORT] or mqtts://HOST[:PORT]")
    if parts.username is not None or parts.password is not None:
        raise AgvsumoError(f"--broker {parts.scheme}://...@{parts.hostname}: no login in the "
                           "URL; use --username and --password-env or --password-file")  # fmt: skip
    try:
        return parts.scheme, parts.hostname, parts.port or PORTS[parts.scheme]
    except ValueError:
        raise AgvsumoError(f"--broker {url!r}: bad port") from None


def _password(s: Security) -> str | None:
    if s.password_env is not None and s.password_file is not None:
        raise AgvsumoError("--password-env or --password-file: one of them, not both")
    if s.password_env is not None:
        if s.password_env not in os.environ:
            raise AgvsumoError(f"--password-env {s.password_env}: no such environment variable")
        return os.environ[s.password_env]
    if s.password_file is not None:
        text = _read(s.password_file, "--password-file").decode("utf-8", "replace")
        lines = text.splitlines()
        if not lines or not lines[0]:
            raise AgvsumoError(f"--password-file {s.password_file}: its first line is empty")
        return lines[0]
    return None


def _read(path: Path, option: str) -> bytes:
    try:
        return Path(path).read_bytes()
    except OSError as exc:
        raise AgvsumoError(f"{option} {path}: cannot read it ({exc.strerror or exc})") from None


def _tls_context(s: Security) -> ssl.SSLContext:
    """A client context: the CA bundle or the system's store, the client certificate."""
    for option, path in (("--ca", s.ca), ("--cert", s.cert), ("--key", s.key)):
        if path is not None:
            _read(path, option)  # (names the file that cannot be read)
    try:
        context = ssl.create_default_context(cafile=None if s.ca is None else str(s.ca))
    except ssl.SSLError as exc:
        raise AgvsumoError(f"--ca {s.ca}: not a PEM CA bundle ({exc.reason or exc})") from None
    if s.cert is not None:
        try:
            context.load_cert_chain(str(s.cert), str(s.key), password=lambda: _no_passphrase(s))
        except ssl.SSLError as exc:
            raise AgvsumoError(f"--cert {s.cert} --key {s.key}: not a PEM certificate and its "
                               f"key ({exc.reason or exc})") from None  # fmt: skip
    if s.insecure:
        context.check_hostname = False
        context.verify_mode = ssl.CERT_NONE
    return context


def _no_passphrase(s: Security) -> str:
    raise AgvsumoError(f"--key {s.key}: the key is encrypted; give it without a passphrase")


def connect_error(ep: Endpoint, exc: OSError) -> AgvsumoError:
    """What went wrong when a client connected (TCP and the TLS handshake)."""
    if isinstance(exc, ssl.SSLCertVerificationError):
        detail = exc.verify_message or exc.reason or str(exc)
        if exc.verify_code in _HOST_MISMATCH:
            return AgvsumoError(f"--broker {ep.url}: the broker's certificate is not for "
                                f"{ep.host} ({detail})")  # fmt: skip
        trusted = f"--ca {ep.ca}" if ep.ca is not None else "the system's trust store (--ca FILE)"
        return AgvsumoError(f"--broker {ep.url}: the broker's certificate is not trusted "
                            f"({detail}): not signed by a CA of {trusted}")  # fmt: skip
    if isinstance(exc, ssl.SSLError):
        hint = ""
        if "WRONG_VERSION" in str(exc):
            hint = " (a plain MQTT listener? then mqtt://)"
        elif "ALERT" in str(exc) and not ep.cert:
            hint = " (does it want a client certificate (--cert, --key)?)"
        return AgvsumoError(f"--broker {ep.url}: TLS handshake failed ({exc.reason or exc}){hint}")
    return AgvsumoError(f"--broker {ep.url}: cannot connect ({exc})")


def refused_login(ep: Endpoint, reason) -> str:
    """A CONNACK that refused the client."""
    if ep.username is None:
        return (f"--broker {ep.url}: the broker refused a connection without a login "
                f"({reason}): give --username, and --password-env or --password-file")  # fmt: skip
    return (f"--broker {ep.url}: the broker refused the connection of user {ep.username!r} "
            f"({reason}): a wrong username or password, or not allowed")  # fmt: skip


def refused_subscription(ep: Endpoint, topic: str, reason) -> str:
    """A SUBACK with a failure code for ``topic``."""
    return (f"--broker {ep.url}: the broker refused the subscription to {topic} ({reason}): "
            "an ACL that forbids it?")  # fmt: skip


def closed_early(ep: Endpoint, reason) -> str:
    """The broker closed the connection before its CONNACK (``reason``: paho's, or the
    error it logged, such as a TLS alert)."""
    if ep.tls is None:
        hint = "a TLS listener? then mqtts://"
    elif ep.cert:
        hint = "does it take this client certificate (--cert)?"
    else:
        hint = "does it want a client certificate (--cert, --key)?"
    return (f"--broker {ep.url}: the broker closed the connection before its CONNACK "
            f"({reason}; {hint})")  # fmt: skip


def probe(ep: Endpoint, client_id: str, subscriptions: list[tuple[str, int]],
          timeout: float = PROBE_TIMEOUT) -> None:  # fmt: skip
    """Connect one client the way an AGV's will (``client_id``, ``subscriptions``): the TLS
    handshake, the CONNACK and the SUBACK, then disconnect; a one-line error if any fails."""
    import paho.mqtt.client as mqtt

    client = mqtt.Client(mqtt.CallbackAPIVersion.VERSION2, client_id=client_id)
    ep.configure(client)
    seen: dict = {}

    def connected(c, userdata, flags, reason, properties=None) -> None:
        seen["connack"] = reason
        if not reason.is_failure:
            c.subscribe(subscriptions)

    client.on_connect = connected
    client.on_log = lambda c, u, level, text: (
        seen.setdefault("error", text) if level == mqtt.MQTT_LOG_ERR else None)  # fmt: skip
    client.on_subscribe = lambda c, u, mid, reasons, p=None: seen.setdefault("suback", reasons)
    client.on_disconnect = lambda c, u, f, reason, p=None: seen.setdefault("closed", reason)
    deadline = time.monotonic() + timeout
    try:
        client.connect(ep.host, ep.port, keepalive=10)
        while not _answered(seen) and time.monotonic() < deadline:
            client.loop(0.05)
    except OSError as exc:  # (ssl.SSLError is one)
        raise connect_error(ep, exc) from None
    finally:
        client.disconnect()
    _check_answers(ep, seen, subscriptions, timeout)


def _answered(seen: dict) -> bool:
    connack = seen.get("connack")
    return "suback" in seen or "closed" in seen or (connack is not None and connack.is_failure)


def _check_answers(ep: Endpoint, seen: dict, subscriptions, timeout: float) -> None:
    connack = seen.get("connack")
    if connack is not None and connack.is_failure:
        raise AgvsumoError(refused_login(ep, connack))
    if connack is None:
        if "closed" in seen:
            why = seen.get("error", seen["closed"])
            raise AgvsumoError(closed_early(ep, why))
        raise AgvsumoError(f"--broker {ep.url}: no CONNACK within {timeout:g} s")
    if "suback" not in seen:
        if "closed" in seen:
            raise AgvsumoError(f"--broker {ep.url}: the broker closed the connection before "
                               f"its SUBACK ({seen['closed']})")  # fmt: skip
        raise AgvsumoError(f"--broker {ep.url}: no SUBACK within {timeout:g} s")
    for (topic, _), reason in zip(subscriptions, seen["suback"], strict=False):
        if reason.is_failure:
            raise AgvsumoError(refused_subscription(ep, topic, reason))
