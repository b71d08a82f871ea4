"""What the TLS tests of the bridge need around mosquitto (tests/vda5050/test_vda5050_tls.py): a CA
and certificates made on the spot, mosquitto's password file, and mosquitto itself with
a configuration of the test's own.

The certificates come from the ``cryptography`` package where it is installed, else from
the ``openssl`` command. Both give the same files (:data:`PKI_FILES`): ``ca``, the CA that
signs ``server`` (for 127.0.0.1 and localhost), ``elsewhere`` (for another host name
only) and ``client`` (a client certificate; its key also encrypted, ``client-encrypted``);
and ``other-ca``, a CA nobody trusts. Each certificate has what Python's strict checks
(3.13's default) ask for: key identifiers, a critical basicConstraints, key usages.
"""

from __future__ import annotations

import base64
import datetime
import hashlib
import os
import pwd
import re
import secrets
import shutil
import socket
import subprocess
import time
from pathlib import Path

from mqtt_broker import free_port

PASSPHRASE = "not-given"  # of client-encrypted.key
#: (name, common name, subject alternative names, extended key usage) signed by ``ca``
LEAVES = [
    ("server", "127.0.0.1", ["IP:127.0.0.1", "DNS:localhost"], "serverAuth"),
    ("elsewhere", "elsewhere.invalid", ["DNS:elsewhere.invalid"], "serverAuth"),
    ("client", "agvsumo-bridge", [], "clientAuth"),
]
PKI_FILES = ["ca.pem", "ca.key", "other-ca.pem", "client-encrypted.key"] + [
    f"{name}.{ext}" for name, *_ in LEAVES for ext in ("pem", "key")
]


def executable(*paths: str) -> str | None:
    return next((p for p in paths if os.access(p, os.X_OK)), None)


MOSQUITTO = shutil.which("mosquitto") or executable("/usr/sbin/mosquitto",
                                                    "/usr/local/sbin/mosquitto")  # fmt: skip
MOSQUITTO_PASSWD = executable("/usr/bin/mosquitto_passwd", "/usr/sbin/mosquitto_passwd")


def pki_tools() -> list[str]:
    """The ways of making certificates here: ``cryptography``, ``openssl``."""
    tools = []
    try:
        import cryptography  # noqa: F401

        tools.append("cryptography")
    except ImportError:
        pass
    if shutil.which("openssl"):
        tools.append("openssl")
    return tools


def make_pki(out: Path, tool: str) -> Path:
    """The files of :data:`PKI_FILES` in ``out`` (made with ``tool``)."""
    out.mkdir(parents=True, exist_ok=True)
    (_pki_cryptography if tool == "cryptography" else _pki_openssl)(out)
    return out


def _pki_cryptography(out: Path) -> None:
    import ipaddress

    from cryptography import x509
    from cryptography.hazmat.primitives import hashes, serialization
    from cryptography.hazmat.primitives.asymmetric import ec
    from cryptography.x509.oid import ExtendedKeyUsageOID, NameOID

    now = datetime.datetime.now(datetime.UTC)

    def usage(sign: bool):
        return x509.KeyUsage(digital_signature=not sign, key_cert_sign=sign, crl_sign=sign,
                             content_commitment=False, key_encipherment=False,
                             data_encipherment=False, key_agreement=False,
                             encipher_only=False, decipher_only=False)  # fmt: skip

    def cert(cn, key, issuer, issuer_key, ca, extra=()):
        b = (x509.CertificateBuilder()
             .subject_name(x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, cn)]))
             .issuer_name(issuer).public_key(key.public_key())
             .serial_number(x509.random_serial_number())
             .not_valid_before(now - datetime.timedelta(hours=1))
             .not_valid_after(now + datetime.timedelta(days=2))
             .add_extension(x509.BasicConstraints(ca=ca, path_length=None), critical=True)
             .add_extension(usage(ca), critical=True)
             .add_extension(x509.SubjectKeyIdentifier.from_public_key(key.public_key()), False)
             .add_extension(x509.AuthorityKeyIdentifier.from_issuer_public_key(
                 issuer_key.public_key()), False))  # fmt: skip
        for ext in extra:
            b = b.add_extension(ext, critical=False)
        return b.sign(issuer_key, hashes.SHA256())

    def write(name, key, crt, password=None):
        enc = (serialization.BestAvailableEncryption(password.encode()) if password
               else serialization.NoEncryption())  # fmt: skip
        (out / f"{name}.key").write_bytes(key.private_bytes(
            serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8, enc))  # fmt: skip
        if crt is not None:
            (out / f"{name}.pem").write_bytes(crt.public_bytes(serialization.Encoding.PEM))

    cas = {}
    for name in ("ca", "other-ca"):
        key = ec.generate_private_key(ec.SECP256R1())
        subject = x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, f"agvsumo test {name}")])
        cas[name] = (subject, key)
        write(name, key, cert(f"agvsumo test {name}", key, subject, key, True))
    subject, ca_key = cas["ca"]
    for name, cn, sans, purpose in LEAVES:
        key = ec.generate_private_key(ec.SECP256R1())
        names = [x509.IPAddress(ipaddress.ip_address(v[3:])) if v.startswith("IP:")
                 else x509.DNSName(v[4:]) for v in sans]  # fmt: skip
        oid = (ExtendedKeyUsageOID.SERVER_AUTH if purpose == "serverAuth"
               else ExtendedKeyUsageOID.CLIENT_AUTH)  # fmt: skip
        extra = [x509.ExtendedKeyUsage([oid])]
        extra += [x509.SubjectAlternativeName(names)] if names else []
        write(name, key, cert(cn, key, subject, ca_key, False, extra))
        if name == "client":
            write("client-encrypted", key, None, PASSPHRASE)


def _pki_openssl(out: Path) -> None:
    def openssl(*args: str) -> None:
        r = subprocess.run(["openssl", *args], cwd=out, capture_output=True, text=True)
        if r.returncode:
            raise RuntimeError(f"openssl {' '.join(args)}: {r.stderr.strip()}")

    new_key = ["-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes"]
    for name in ("ca", "other-ca"):
        (out / f"{name}.cnf").write_text(
            f"[req]\ndistinguished_name = dn\nx509_extensions = v3\nprompt = no\n"
            f"[dn]\nCN = agvsumo test {name}\n[v3]\nbasicConstraints = critical,CA:TRUE\n"
            "keyUsage = critical,keyCertSign,cRLSign\nsubjectKeyIdentifier = hash\n"
            "authorityKeyIdentifier = keyid:always\n")  # fmt: skip
        openssl("req", "-x509", "-config", f"{name}.cnf", *new_key, "-keyout", f"{name}.key",
                "-out", f"{name}.pem", "-days", "2")  # fmt: skip
    for k, (name, cn, sans, purpose) in enumerate(LEAVES):
        (out / f"{name}.cnf").write_text(
            f"[req]\ndistinguished_name = dn\nprompt = no\n[dn]\nCN = {cn}\n")  # fmt: skip
        openssl("req", "-new", "-config", f"{name}.cnf", *new_key, "-keyout", f"{name}.key",
                "-out", f"{name}.csr")  # fmt: skip
        (out / f"{name}.ext").write_text(
            "basicConstraints = critical,CA:FALSE\nkeyUsage = critical,digitalSignature\n"
            f"extendedKeyUsage = {purpose}\nsubjectKeyIdentifier = hash\n"
            "authorityKeyIdentifier = keyid\n"
            + (f"subjectAltName = {','.join(sans)}\n" if sans else ""))  # fmt: skip
        openssl("x509", "-req", "-in", f"{name}.csr", "-CA", "ca.pem", "-CAkey", "ca.key",
                "-set_serial", str(1000 + k), "-days", "2", "-extfile", f"{name}.ext",
                "-out", f"{name}.pem")  # fmt: skip
    openssl("pkey", "-in", "client.key", "-aes256", "-passout", f"pass:{PASSPHRASE}",
            "-out", "client-encrypted.key")  # fmt: skip


def mosquitto_version() -> tuple[int, ...]:
    """mosquitto's version (``mosquitto -h`` says it on its first line)."""
    r = subprocess.run([MOSQUITTO, "-h"], capture_output=True, text=True)
    found = re.search(r"version (\d+)\.(\d+)\.(\d+)", r.stdout + r.stderr)
    return tuple(int(g) for g in found.groups()) if found else (2, 0, 0)


def password_hash(password: str, salt: bytes, version: tuple[int, ...]) -> str:
    """A password file's hash as mosquitto checks it: from 2.0 ``$7$`` (PBKDF2-SHA512, 101
    iterations, 64 bytes), before it ``$6$`` (SHA-512 of password and salt); the salt (12
    bytes) and the hash in base64."""
    b64 = lambda b: base64.b64encode(b).decode()  # noqa: E731
    if version >= (2,):
        digest = hashlib.pbkdf2_hmac("sha512", password.encode(), salt, 101, 64)
        return f"$7$101${b64(salt)}${b64(digest)}"
    return f"$6${b64(salt)}${b64(hashlib.sha512(password.encode() + salt).digest())}"


def write_passwords(path: Path, users: dict[str, str], tool: str | None = MOSQUITTO_PASSWD) -> None:
    """mosquitto's password file for ``users`` (name: password): made by mosquitto_passwd
    where it is installed, else written here in the format of the mosquitto installed."""
    if tool is None:
        version = mosquitto_version()
        path.write_text("".join(f"{user}:{password_hash(pw, secrets.token_bytes(12), version)}\n"
                                for user, pw in users.items()))  # fmt: skip
        return
    for k, (user, pw) in enumerate(users.items()):
        subprocess.run([tool, *(["-c"] if k == 0 else []), "-b", str(path), user, pw],
                       check=True, capture_output=True)  # fmt: skip


def dynsec_client(username: str, password: str, roles: list[str]) -> dict:
    """A client of mosquitto's dynamic-security plugin's file (its PBKDF2 hash, as above)."""
    salt = secrets.token_bytes(12)
    digest = hashlib.pbkdf2_hmac("sha512", password.encode(), salt, 101, 64)
    return {"username": username, "salt": base64.b64encode(salt).decode(),
            "password": base64.b64encode(digest).decode(), "iterations": 101,
            "roles": [{"rolename": r} for r in roles]}  # fmt: skip


def dynsec_plugin() -> str | None:
    """mosquitto's dynamic-security plugin (Debian's mosquitto package has it)."""
    for folder in ("/usr/lib/x86_64-linux-gnu", "/usr/lib/aarch64-linux-gnu", "/usr/lib",
                   "/usr/local/lib"):  # fmt: skip
        found = Path(folder) / "mosquitto_dynamic_security.so"
        if found.is_file():
            return str(found)
    return None


class Mosquitto:
    """mosquitto with ``config`` (its listeners on ``ports`` of 127.0.0.1), run as the
    user running the tests: as root it would otherwise drop to the user ``mosquitto``,
    who cannot read pytest's folders (mode 700)."""

    def __init__(self, tmp: Path, config: str, ports: list[int]):
        self.tmp, self.ports, self.proc = tmp, ports, None
        user = pwd.getpwuid(os.geteuid()).pw_name
        self.conf = tmp / "mosquitto.conf"
        self.conf.write_text(f"user {user}\n{config}")

    def start(self) -> None:
        self.log = open(self.tmp / "mosquitto.log", "w")  # noqa: SIM115 (closed in stop)
        self.proc = subprocess.Popen([MOSQUITTO, "-c", str(self.conf)], stdout=self.log,
                                     stderr=subprocess.STDOUT)  # fmt: skip
        deadline = time.monotonic() + 20
        waiting = list(self.ports)
        while waiting and time.monotonic() < deadline and self.proc.poll() is None:
            try:
                socket.create_connection(("127.0.0.1", waiting[0]), timeout=0.5).close()
                waiting.pop(0)
            except OSError:
                time.sleep(0.05)
        if waiting:
            self.stop()
            log = (self.tmp / "mosquitto.log").read_text().strip().splitlines()
            raise RuntimeError(f"mosquitto did not start on {waiting}: {log[-3:]}")

    def stop(self) -> None:
        if self.proc is not None:
            self.proc.terminate()
            self.proc.wait(10)
            self.proc = None
            self.log.close()


def tls_listener(port: int, pki: Path, cert: str = "server", extra: str = "") -> str:
    """A TLS listener's lines: the CA of ``pki``, the certificate ``cert``, ``extra``."""
    return (f"listener {port} 127.0.0.1\ncafile {pki / 'ca.pem'}\n"
            f"certfile {pki / cert}.pem\nkeyfile {pki / cert}.key\n{extra}")  # fmt: skip


def ports(n: int) -> list[int]:
    found: list[int] = []
    while len(found) < n:
        port = free_port()
        if port not in found:
            found.append(port)
    return found
