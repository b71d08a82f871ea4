"""The bridge over TLS with a login (issue 33), against mosquitto with a CA, certificates, a
password file and an ACL made here (tests/mqtt_tls.py): an order to its end over mqtts://
with the first state within a second of a master subscribing; a wrong password, an
untrusted CA, a host name the certificate does not name, a missing client certificate and
a refused subscription, each a one-line error; an AGV that cannot publish under another's
topics; the options' own errors. amqtt cannot stand in: its ACLs do not do this, so where
mosquitto is missing these tests are skipped."""

import base64
import json
import signal
import socket
import ssl
import threading
import time
from datetime import UTC, datetime

import pandas as pd
import pytest
from helpers import SPUR_AND_CORRIDOR, cli, make_scenario
from mqtt_broker import Master
from mqtt_tls import (
    MOSQUITTO,
    MOSQUITTO_PASSWD,
    PASSPHRASE,
    PKI_FILES,
    Mosquitto,
    dynsec_client,
    dynsec_plugin,
    make_pki,
    mosquitto_version,
    password_hash,
    pki_tools,
    ports,
    tls_listener,
    write_passwords,
)
from test_vda5050_drive import DROP
from test_vda5050_mqtt import bridge, finished, online
from test_vda5050_orders import order, pick

from agvsumo.errors import AgvsumoError
from agvsumo.sim.track import COLUMNS
from agvsumo.vda5050.broker import Security, endpoint
from agvsumo.vda5050.messages import Vehicle, connection
from agvsumo.vda5050.mqtt import client_id

pytest.importorskip("paho.mqtt")

PASSWORDS = {"bridge": "bridge-secret-1", "master": "master-secret-2"}
#: the ACL of docs/vda5050.md: the master control everything, each AGV's client (its id is
#: MANUFACTURER/SERIAL) only its own topics
ACL = "user master\ntopic readwrite uagv/#\n\npattern readwrite uagv/v2/%c/#\n"
#: agv0's order: from a up the spur to y (pick) and back to x (drop), clear of agv1 on c
TO_Y_AND_X = order(["a", "f", "b", "x", "y", "x"], actions={"y": [pick("p1")]})
TO_Y_AND_X["nodes"][-1]["actions"] = [DROP]
needs_mosquitto = pytest.mark.skipif(
    MOSQUITTO is None, reason="no mosquitto (apt-get install mosquitto): amqtt, the stand-in "
    "broker of the other tests, cannot do the ACL part")  # fmt: skip


@pytest.fixture(scope="module")
def pki(tmp_path_factory):
    tools = pki_tools()
    if not tools:
        pytest.skip("neither the cryptography package nor the openssl command: no certificates")
    return make_pki(tmp_path_factory.mktemp("pki"), tools[0])


@pytest.fixture(scope="module")
def cfg(tmp_path_factory):
    return make_scenario(tmp_path_factory.mktemp("vda-tls"), SPUR_AND_CORRIDOR, 2)


class Secure:
    """One mosquitto: TLS listeners with a login (password file) and the ACL: ``port``
    (the server certificate), ``elsewhere`` (a certificate for another host name),
    ``client_certs`` (wants a client certificate signed by the CA)."""

    def __init__(self, tmp, pki):
        self.pki = pki
        self.port, self.elsewhere, self.client_certs = ports(3)
        write_passwords(tmp / "passwords", PASSWORDS)
        (tmp / "acl").write_text(ACL)
        self.mosquitto = Mosquitto(tmp, (
            f"per_listener_settings false\nallow_anonymous false\n"
            f"password_file {tmp / 'passwords'}\nacl_file {tmp / 'acl'}\n"
            + tls_listener(self.port, pki) + tls_listener(self.elsewhere, pki, "elsewhere")
            + tls_listener(self.client_certs, pki, extra="require_certificate true\n")),
            [self.port, self.elsewhere, self.client_certs])  # fmt: skip
        self.password_file = tmp / "bridge-password"
        self.password_file.write_text(PASSWORDS["bridge"] + "\n")

    @property
    def url(self) -> str:
        return f"mqtts://127.0.0.1:{self.port}"

    def login(self, password_file=None) -> list:
        """The bridge's options for the CA and its login."""
        return ["--ca", self.pki / "ca.pem", "--username", "bridge", "--password-file",
                password_file or self.password_file]  # fmt: skip

    def master(self, client="test-master", manufacturer="agvsumo") -> Master:
        return Master(self.port, f"uagv/v2/{manufacturer}", ca=self.pki / "ca.pem",
                      username="master", password=PASSWORDS["master"],
                      client_id=client)  # fmt: skip


@pytest.fixture(scope="module")
def secure(tmp_path_factory, pki):
    if MOSQUITTO is None:
        pytest.skip(needs_mosquitto.kwargs["reason"])
    broker = Secure(tmp_path_factory.mktemp("mosquitto"), pki)
    broker.mosquitto.start()
    yield broker
    broker.mosquitto.stop()


def one_line_error(r, *says):
    assert r.returncode == 1, (r.stdout, r.stderr)
    assert r.stderr.count("\n") == 1 and "Traceback" not in r.stderr, r.stderr
    for text in says:
        assert text in r.stderr, r.stderr


def test_over_mqtts_with_a_login_the_first_states_come_every_second_then_an_order_runs(
        cfg, secure, tmp_path):  # fmt: skip
    """Two AGVs behind the ACL; a master control that subscribes after the bridge's first
    states gets one within a second or two; agv0 then drives an order to its end and
    its states go at the normal rule, while agv1, never addressed, still sends one a
    second. ``--out`` has positions.csv, as ``run --out`` writes it."""
    early = secure.master("early-master")
    proc = bridge(cfg, secure, *secure.login(), "--out", tmp_path / "out", agvs=2)
    try:
        online(early, "agv0")
        online(early, "agv1")
        late = secure.master("late-master")
        late.wait(lambda: late.subscribed_at, 10)
        took = late.wait(lambda: [late.first_after("agv0", "state", late.subscribed_at)]
                         if late.of("agv0", "state") else None, 5)  # fmt: skip
        assert took[0] < 2.0
        start = time.monotonic()
        time.sleep(2.2)
        assert len(early.of("agv1", "state", since=start)) >= 2  # (30 s without the rule)
        early.send("agv0", "order", TO_Y_AND_X)
        last = early.wait(finished(early, "p1", "d1"), 60)
        assert last["lastNodeId"] == "x" and not last["loads"]
        time.sleep(0.5)  # (the states of the order's last changes)
        quiet = time.monotonic()
        time.sleep(2.2)
        assert early.of("agv0", "state", since=quiet) == []  # heard a message: normal rule
        assert len(early.of("agv1", "state", since=quiet)) >= 2
    finally:
        proc.send_signal(signal.SIGTERM)
        out, err = proc.communicate(timeout=60)
    assert proc.returncode == 0, err
    assert "orders received 1, finished 1" in out
    for master in (early, late):
        assert master.invalid == []
        master.close()
    positions = pd.read_csv(tmp_path / "out" / "positions.csv")
    assert list(positions.columns) == COLUMNS and set(positions.agv) == {"agv0", "agv1"}
    moved = positions.groupby("agv")[["x", "y"]].nunique().max(axis=1)
    assert moved["agv0"] > 10 and moved["agv1"] == 1  # agv0 drove, agv1 stood
    assert "dwelling" in set(positions[positions.agv == "agv0"].activity)


@needs_mosquitto
@pytest.mark.parametrize(
    "case, says",
    [
        ("wrong password", ["refused the connection of user 'bridge'", "username or password"]),
        ("untrusted CA", ["certificate is not trusted", "other-ca.pem"]),
        ("system trust store", ["certificate is not trusted", "the system's trust store"]),
        ("host name", ["certificate is not for 127.0.0.1", "mismatch"]),
        ("no client certificate", ["closed the connection", "client certificate"]),
    ],
)
def test_what_the_broker_refuses_is_a_one_line_error_before_sumo(cfg, secure, tmp_path, case,
                                                                 says):  # fmt: skip
    wrong = tmp_path / "wrong"
    wrong.write_text("not-the-password\n")
    url, args = secure.url, secure.login()
    if case == "wrong password":
        args = secure.login(wrong)
    elif case == "untrusted CA":
        args[1] = secure.pki / "other-ca.pem"
    elif case == "system trust store":
        args = args[2:]
    elif case == "host name":
        url = f"mqtts://127.0.0.1:{secure.elsewhere}"
    else:
        url = f"mqtts://127.0.0.1:{secure.client_certs}"
    r = cli("vda5050", cfg, "--broker", url, *args, "--duration", "5", timeout=60)
    one_line_error(r, url, *says)


@needs_mosquitto
def test_a_client_certificate_and_insecure_connect(cfg, secure):
    """--cert and --key where the listener wants them; --insecure where the certificate
    names another host, with its warning line."""
    url = f"mqtts://127.0.0.1:{secure.client_certs}"
    pki = secure.pki
    r = cli("vda5050", cfg, "--broker", url, *secure.login(), "--cert", pki / "client.pem",
            "--key", pki / "client.key", "--duration", "2", "--speed-factor", "0",
            timeout=60)  # fmt: skip
    assert r.returncode == 0 and "AGVs online" in r.stdout, r.stderr
    url = f"mqtts://127.0.0.1:{secure.elsewhere}"
    r = cli("vda5050", cfg, "--broker", url, *secure.login()[2:], "--insecure", "--duration",
            "2", "--speed-factor", "0", timeout=60)  # fmt: skip
    assert r.returncode == 0 and "AGVs online" in r.stdout, r.stderr
    assert r.stderr.startswith("vda5050: warning: --insecure:") and r.stderr.count("\n") == 1


@needs_mosquitto
def test_an_agv_cannot_publish_under_another_agvs_topics(secure):
    """The ACL of the docs with the bridge's client ids (MANUFACTURER/SERIAL): agv0's client,
    logged in as the bridge, reaches the master control on its own topic and not on agv1's
    (a manufacturer of its own: no retained messages of the other tests' bridges)."""
    import paho.mqtt.client as mqtt

    master = secure.master(manufacturer="acl-test")
    master.wait(lambda: master.subscribed_at, 10)
    agv0, agv1 = (Vehicle(s, "acl-test", "uagv", "2.1.0") for s in ("agv0", "agv1"))
    client = mqtt.Client(mqtt.CallbackAPIVersion.VERSION2, client_id=client_id(agv0))
    client.tls_set(ca_certs=str(secure.pki / "ca.pem"))
    client.username_pw_set("bridge", PASSWORDS["bridge"])
    client.connect("127.0.0.1", secure.port)
    client.loop_start()
    try:
        for vehicle in (agv1, agv0):  # (in this order: agv0's arriving means agv1's had come)
            msg = connection(vehicle, "ONLINE", datetime.now(UTC))
            client.publish(vehicle.topic("connection"), json.dumps(msg), 1).wait_for_publish(5)
        master.wait(lambda: master.of("agv0", "connection"), 10)
    finally:
        client.disconnect()
        client.loop_stop()
    assert master.of("agv1", "connection") == [] and master.invalid == []
    master.close()


@pytest.fixture
def dynsec(tmp_path, pki):
    """mosquitto with its dynamic-security plugin (mosquitto's ACL file grants every
    subscription and filters what it delivers; the plugin refuses subscriptions): user
    ``nothing`` may subscribe to nothing, ``agv0`` to agv0's topics only."""
    plugin = dynsec_plugin() if MOSQUITTO is not None else None
    if plugin is None:
        pytest.skip("no mosquitto with its dynamic-security plugin (mosquitto_dynamic_security.so)")
    own = [{"acltype": t, "topic": "uagv/v2/agvsumo/agv0/#", "allow": True}
           for t in ("subscribePattern", "publishClientSend", "publishClientReceive")]  # fmt: skip
    send = [{"acltype": "publishClientSend", "topic": "uagv/#", "allow": True}]
    doc = {"clients": [dynsec_client("nothing", PASSWORDS["bridge"], ["send"]),
                       dynsec_client("agv0", PASSWORDS["bridge"], ["send", "agv0"])],
           "roles": [{"rolename": "send", "acls": send}, {"rolename": "agv0", "acls": own}],
           "defaultACLAccess": {"publishClientSend": False, "publishClientReceive": True,
                                "subscribe": False, "unsubscribe": True}}  # fmt: skip
    (tmp_path / "dynsec.json").write_text(json.dumps(doc))
    port = ports(1)[0]
    broker = Mosquitto(tmp_path, f"per_listener_settings false\nallow_anonymous false\n"
                       f"plugin {plugin}\nplugin_opt_config_file {tmp_path / 'dynsec.json'}\n"
                       + tls_listener(port, pki), [port])  # fmt: skip
    broker.start()
    yield f"mqtts://127.0.0.1:{port}"
    broker.stop()


@needs_mosquitto
@pytest.mark.parametrize("user, agvs, refused", [("nothing", 1, "agv0"), ("agv0", 2, "agv1")])
def test_a_refused_subscription_is_a_one_line_error(cfg, dynsec, pki, tmp_path, user, agvs,
                                                    refused):  # fmt: skip
    """User ``nothing``: the check before SUMO names agv0's order topic. User ``agv0``: that
    check passes, and agv1's own client is refused once the bridge runs: the bridge ends
    with the line naming agv1."""
    password = tmp_path / "password"
    password.write_text(PASSWORDS["bridge"])
    r = cli("vda5050", cfg, "--broker", dynsec, "--ca", pki / "ca.pem", "--username", user,
            "--password-file", password, "--agvs", agvs, "--duration", "30",
            timeout=60)  # fmt: skip
    one_line_error(r, f"refused the subscription to uagv/v2/agvsumo/{refused}/order")
    assert (f"{refused}: --broker" in r.stderr) == (refused == "agv1")  # (its own client)


def test_the_options_are_checked_with_a_one_line_error_naming_them(pki, tmp_path, monkeypatch):
    missing, text = tmp_path / "missing.pem", tmp_path / "text.pem"
    text.write_text("not a certificate\n")
    monkeypatch.setenv("AGVSUMO_TEST_PASSWORD", "secret")
    cases = [
        ("mqtts://h", Security(ca=missing), f"--ca {missing}: cannot read it"),
        ("mqtts://h", Security(ca=text), f"--ca {text}: not a PEM CA bundle"),
        ("mqtts://h", Security(cert=pki / "client.pem"), "--cert and --key go together"),
        ("mqtts://h", Security(cert=pki / "client.pem", key=missing), f"--key {missing}: cannot"),
        ("mqtts://h", Security(cert=pki / "client.pem", key=pki / "server.key"), "its key"),
        ("mqtts://h", Security(cert=pki / "client.pem", key=pki / "client-encrypted.key"),
         "the key is encrypted"),
        ("mqtt://h", Security(ca=pki / "ca.pem"), "--ca needs TLS: --broker mqtts://h:1883"),
        ("mqtt://h", Security(insecure=True), "--insecure needs TLS"),
        ("mqtt://h", Security(username="u", password_env="AGVSUMO_NO_SUCH_VARIABLE"),
         "--password-env AGVSUMO_NO_SUCH_VARIABLE: no such environment variable"),
        ("mqtt://h", Security(username="u", password_file=missing), "--password-file"),
        ("mqtt://h", Security(password_env="AGVSUMO_TEST_PASSWORD"), "needs --username"),
        ("mqtt://h", Security(username="u", password_env="AGVSUMO_TEST_PASSWORD",
                              password_file=text), "not both"),
        ("mqtts://u:secret@h", Security(), "no login in the URL"),
        ("ws://h", Security(), "expected mqtt://HOST[:PORT] or mqtts://HOST[:PORT]"),
    ]  # fmt: skip
    for url, security, says in cases:
        with pytest.raises(AgvsumoError) as got:
            endpoint(url, security)
        assert says in str(got.value) and "\n" not in str(got.value), (url, security)
        assert "secret" not in str(got.value)  # (a password is never repeated)
    assert (endpoint("mqtts://h").port, endpoint("mqtt://h").port) == (8883, 1883)
    ep = endpoint("mqtt://h", Security(username="u", password_env="AGVSUMO_TEST_PASSWORD"))
    assert ep.password == "secret" and "secret" not in repr(ep)
    first_line = endpoint("mqtt://h", Security(username="u", password_file=text)).password
    assert first_line == "not a certificate"
    r = cli("vda5050", "scenarios/plant.sumocfg", "--broker", "mqtts://127.0.0.1:1",
            "--ca", missing)  # fmt: skip
    one_line_error(r, f"--ca {missing}: cannot read it")
    assert PASSPHRASE not in r.stderr


@pytest.mark.skipif(MOSQUITTO_PASSWD is None or MOSQUITTO is None,
                    reason="no mosquitto_passwd to compare with")  # fmt: skip
def test_the_password_file_written_without_mosquitto_passwd_is_mosquittos_format(tmp_path):
    """Where mosquitto_passwd is missing the tests write the file themselves: the hash of
    each line mosquitto_passwd writes, with its salt, is what we would write."""
    write_passwords(tmp_path / "passwords", PASSWORDS)
    for line in (tmp_path / "passwords").read_text().splitlines():
        user, stored = line.split(":", 1)
        salt = stored.split("$")[-2]
        assert password_hash(PASSWORDS[user], base64.b64decode(salt), mosquitto_version()) == stored


@pytest.mark.parametrize("tool", ["cryptography", "openssl"])
def test_both_ways_of_making_the_certificates_give_chains_ssl_checks(tmp_path, tool):
    """What the other tests take from the first tool here, the second makes as well: a
    handshake in memory trusts the server certificate for 127.0.0.1 and localhost, with
    Python's strict checks, and refuses the one for another host."""
    if tool not in pki_tools():
        pytest.skip(f"no {tool} here")
    pki = make_pki(tmp_path, tool)
    assert {p.name for p in pki.iterdir()} >= set(PKI_FILES)
    for leaf, host, ok in [("server", "127.0.0.1", True), ("server", "localhost", True),
                           ("elsewhere", "127.0.0.1", False)]:  # fmt: skip
        assert handshake(pki, leaf, host) == ok, (leaf, host)


def handshake(pki, leaf: str, host: str) -> bool:
    server = ssl.SSLContext(ssl.PROTOCOL_TLS_SERVER)
    server.load_cert_chain(pki / f"{leaf}.pem", pki / f"{leaf}.key")
    client = ssl.create_default_context(cafile=str(pki / "ca.pem"))
    client.verify_flags |= getattr(ssl, "VERIFY_X509_STRICT", 0)
    a, b = socket.socketpair()
    with a, b:
        side = threading.Thread(target=_serve_one, args=(server, a), daemon=True)
        side.start()
        try:
            with client.wrap_socket(b, server_hostname=host) as s:
                s.sendall(b"x")
            return True
        except ssl.SSLCertVerificationError:
            return False
        finally:
            a.close()
            side.join(5)


def _serve_one(context, sock) -> None:
    try:
        with context.wrap_socket(sock, server_side=True) as s:
            s.recv(1)
    except (OSError, ssl.SSLError):
        pass
