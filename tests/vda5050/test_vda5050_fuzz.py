"""No payload on any topic stops an AGV or the bridge (issue 33): the bridge in its own
process on a real broker (mosquitto, else amqtt), raw bytes, arbitrary JSON and objects
with the messages' keys published on every AGV's order, instantActions and other
subtopics, as a broken or hostile client would; after each batch every AGV still answers a
stateRequest, and at the end an order still runs to its end."""

import json
import time

import pytest
from helpers import SPUR_AND_CORRIDOR, make_scenario
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from mqtt_broker import Broker, Master
from test_vda5050_drive import instant
from test_vda5050_inbound import DEEP, OBJECTS
from test_vda5050_mqtt import bridge, finished, stop
from test_vda5050_orders import order, pick

pytest.importorskip("paho.mqtt")
SERIALS = ("agv0", "agv1")
TOPICS = ("order", "instantActions", "visualization", "nosuchtopic")


@pytest.fixture(scope="module")
def live(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("vda-fuzz")
    if Broker(tmp).kind == "amqtt":
        pytest.importorskip("amqtt", reason="no mosquitto and no amqtt (pip install amqtt)")
    broker = Broker(tmp)
    broker.start()
    cfg = make_scenario(tmp, SPUR_AND_CORRIDOR, 2)
    proc = bridge(cfg, broker, agvs=2, speed=5)
    master = Listener(broker.port)
    master.wait(lambda: all(master.of(s, "state") for s in SERIALS), 60)
    yield master, proc
    _, err = stop(proc)
    master.close()
    broker.stop()
    assert proc.returncode == 0, err[-2000:]
    assert "Traceback" not in err, err[-3000:]


class Listener(Master):
    """The tests' master control, deaf to what the fuzzing itself publishes on the
    topics it listens to (the AGVs' visualization and unknown subtopics)."""

    def _got(self, client, userdata, m) -> None:
        if m.topic.rsplit("/", 1)[-1] in ("nosuchtopic", "order", "instantActions"):
            return
        try:
            json.loads(m.payload)
        except (ValueError, RecursionError):
            return
        if m.topic.endswith("/visualization") and b'"agvPosition"' not in m.payload:
            return
        super()._got(client, userdata, m)


def answers(master, serial: str, n: int) -> None:
    """A stateRequest to ``serial`` gets a state sent after it."""
    before = len(master.of(serial, "state"))
    master.send(serial, "instantActions", instant((f"sr{n}-{time.monotonic_ns()}", "stateRequest")))

    def answered():
        """a state after the stateRequest"""
        return len(master.of(serial, "state")) > before

    master.wait(answered, 20, every=0.02)


PAYLOADS = st.binary(max_size=80) | OBJECTS.map(lambda d: json.dumps(d).encode())
SENT = st.lists(st.tuples(st.sampled_from(SERIALS), st.sampled_from(TOPICS), PAYLOADS),
                min_size=1, max_size=8)  # fmt: skip


@settings(max_examples=10, deadline=None, suppress_health_check=[
    HealthCheck.function_scoped_fixture, HealthCheck.too_slow])  # fmt: skip
@given(sent=SENT)
def test_what_a_broken_client_sends_stops_no_agv(live, sent):
    master, proc = live
    for serial, topic, raw in sent:
        master.client.publish(f"{master.prefix}/{serial}/{topic}", raw, 0)
    for k, serial in enumerate(SERIALS):
        answers(master, serial, k)
    assert proc.poll() is None


def test_deep_and_huge_payloads_then_an_order_runs(live):
    master, proc = live
    for serial in SERIALS:
        for topic in ("order", "instantActions"):
            for raw in (DEEP, b"{" * 100_000, b"[" + b"1," * 300_000 + b"1]"):
                master.client.publish(f"{master.prefix}/{serial}/{topic}", raw, 0)
    for k, serial in enumerate(SERIALS):
        answers(master, serial, 10 + k)
    errors = master.of("agv0", "state")[-1]["errors"]
    assert errors and {e["errorType"] for e in errors} == {"validationError"}
    at = master.of("agv0", "state")[-1]["lastNodeId"]
    path = ["a", "f", "b"] if at == "a" else [at]
    master.send("agv0", "order", order(path, oid="after-fuzz", actions={path[-1]: [pick("p9")]}))
    master.wait(finished(master, "p9"), 60)
    assert proc.poll() is None and master.invalid == []
