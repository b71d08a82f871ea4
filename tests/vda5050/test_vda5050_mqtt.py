"""The bridge end to end over a real broker (mosquitto, else amqtt): ``python -m agvsumo
vda5050`` in its own process, a master control of the tests' own (tests/mqtt_broker.py)
that validates every message it receives against the 2.1.0 schemas. An order with a pick
and a drop to its end, factsheet and state requests, a clean stop (OFFLINE) and what
``--out`` holds; a broker restarted mid-order; a killed bridge (its last will); bad
brokers."""

import json
import signal
import subprocess
import sys

import pandas as pd
import pytest
from helpers import ROOT, SPUR_AND_CORRIDOR, cli, make_scenario
from mqtt_broker import Broker, Master
from test_vda5050_drive import DROP, TO_Y_AND_BACK, actions_of, instant
from test_vda5050_orders import order, pick

from agvsumo.sim.track import COLUMNS

pytest.importorskip("paho.mqtt")


@pytest.fixture(scope="module")
def cfg(tmp_path_factory):
    return make_scenario(tmp_path_factory.mktemp("vda-mqtt"), SPUR_AND_CORRIDOR, 2)


@pytest.fixture
def broker(tmp_path):
    if Broker(tmp_path).kind == "amqtt":
        pytest.importorskip("amqtt", reason="no mosquitto and no amqtt (pip install amqtt)")
    b = Broker(tmp_path)
    b.start()
    yield b
    b.stop()


def bridge(cfg, broker, *args, agvs=1, speed=20):
    return subprocess.Popen(
        [sys.executable, "-m", "agvsumo", "vda5050", str(cfg), "--broker", broker.url,
         "--agvs", str(agvs), "--speed-factor", str(speed), "--visualization", "0.5", *args],
        cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip


def stop(proc) -> tuple[str, str]:
    """A clean stop (SIGTERM): the bridge says OFFLINE and writes --out."""
    proc.send_signal(signal.SIGTERM)
    return proc.communicate(timeout=60)


def checked(proc, master) -> None:
    """The bridge stopped cleanly and every message the master got was valid."""
    assert proc.returncode == 0
    assert master.invalid == []
    master.close()


def online(master, serial="agv0"):
    def seen():
        """the AGV ONLINE"""
        states = master.of(serial, "connection")
        return states and states[-1]["connectionState"] == "ONLINE" and master.of(serial, "state")

    master.wait(seen, 60)


def finished(master, *ids, serial="agv0"):
    def seen():
        """the order's actions FINISHED"""
        s = master.of(serial, "state")
        return s and all(actions_of(s[-1]).get(i) == "FINISHED" for i in ids) and s[-1]

    return seen


def test_an_order_over_the_broker_runs_to_its_end(cfg, broker, tmp_path):
    master = Master(broker.port)
    proc = bridge(cfg, broker, "--out", tmp_path / "out", "--vda-version", "2.0.0")
    try:
        online(master)
        master.send("agv0", "order", order(TO_Y_AND_BACK, actions={"y": [pick("p1")],
                                                                   "d": [DROP]}))  # fmt: skip
        last = master.wait(finished(master, "p1", "d1"), 90)
        assert last["lastNodeId"] == "d" and last["nodeStates"] == [] and not last["loads"]
        assert last["version"] == "2.0.0"
        master.send("agv0", "instantActions", instant(("f1", "factsheetRequest"),
                                                      ("s1", "stateRequest")))  # fmt: skip
        master.wait(lambda: len(master.of("agv0", "factsheet")) >= 2, 20)
        master.wait(lambda: actions_of(master.of("agv0", "state")[-1]).get("s1") == "FINISHED")
    finally:
        proc.send_signal(signal.SIGTERM)
        out, err = proc.communicate(timeout=60)
    assert proc.returncode == 0, err
    assert "orders received 1, finished 1" in out
    master.wait(lambda: master.of("agv0", "connection")[-1]["connectionState"] == "OFFLINE")
    states = master.of("agv0", "state")
    ids = [s["headerId"] for s in states]
    assert ids == sorted(ids) and len(set(ids)) == len(ids)  # counted up per topic
    seq = [s["lastNodeSequenceId"] for s in states if s["orderId"] == "o1"]
    assert seq == sorted(seq) and seq[-1] == 18
    p1 = [actions_of(s).get("p1") for s in states if "p1" in actions_of(s)]
    assert p1 == sorted(p1, key=["WAITING", "RUNNING", "FINISHED"].index)
    assert master.of("agv0", "visualization")
    assert master.invalid == []
    master.close()
    orders = pd.read_csv(tmp_path / "out" / "orders.csv")
    assert list(orders.event) == ["received", "finished"]
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["measures"]["orders_finished"] == 1 and summary["measures"]["collisions"] == 0
    events = pd.read_csv(tmp_path / "out" / "events.csv")
    assert list(events[events.kind.isin(["pickup", "dropped"])].station) == ["y", "d"]
    positions = pd.read_csv(tmp_path / "out" / "positions.csv")  # as run --out writes it
    assert list(positions.columns) == COLUMNS and set(positions.agv) == {"agv0"}
    assert (positions.time.diff().dropna() == 1.0).all() and len(positions) > 20
    assert {"dwelling", "loaded"} <= set(positions.activity)


def test_the_bridge_reconnects_after_a_broker_restart_and_goes_on(cfg, broker):
    master = Master(broker.port)
    proc = bridge(cfg, broker)
    try:
        online(master)
        master.send("agv0", "order", order(TO_Y_AND_BACK, actions={"d": [DROP]} | {
            "y": [pick("p1")]}))  # fmt: skip
        master.wait(lambda: master.of("agv0", "state")[-1]["lastNodeId"] in ("b", "x"), 30)
        broker.stop()
        broker.start()
        before = len(master.of("agv0", "connection"))
        master.wait(lambda: len(master.of("agv0", "connection")) > before, 30)
        assert master.of("agv0", "connection")[-1]["connectionState"] == "ONLINE"
        last = master.wait(finished(master, "p1", "d1"), 90)
        assert last["lastNodeId"] == "d"
    finally:
        stop(proc)
    checked(proc, master)


def test_a_killed_bridge_leaves_its_last_will(cfg, broker):
    """... and, before, a master control that subscribes after the bridge's first states
    gets a state of each AGV within 2 s, not at the periodic 30 s (openTCS's driver sends
    no stateRequest): an AGV not yet addressed sends one a second."""
    master = Master(broker.port)
    proc = bridge(cfg, broker, agvs=2)
    online(master, "agv0")
    online(master, "agv1")
    late = Master(broker.port, client_id="late-master")
    at = late.wait(lambda: late.subscribed_at, 10)
    late.wait(lambda: late.of("agv0", "state") and late.of("agv1", "state"), 2.0)
    assert late.first_after("agv1", "state", at) < 2.0 and late.invalid == []
    late.close()
    proc.kill()
    proc.communicate(timeout=30)
    for serial in ("agv0", "agv1"):
        master.wait(lambda s=serial: master.of(s, "connection")[-1]["connectionState"]
                    == "CONNECTIONBROKEN", 40)  # fmt: skip
    assert master.invalid == []
    master.close()


@pytest.mark.parametrize(
    "url, says",
    [
        ("mqtt://127.0.0.1:1", "cannot connect"),
        ("http://127.0.0.1", "expected mqtt://HOST[:PORT]"),
        ("mqtt://no-such-host.invalid:1883", "cannot connect"),
    ],
)
def test_a_bad_broker_is_a_one_line_error(cfg, url, says):
    r = cli("vda5050", cfg, "--broker", url, "--duration", "10", timeout=120)
    assert r.returncode == 1
    assert r.stderr.count("\n") == 1 and says in r.stderr and "Traceback" not in r.stderr


@pytest.mark.slow  # (19 s; the other broker tests of the fast tier drive orders too)
def test_the_demo_master_control_of_the_docs_drives_the_plant(broker):
    cfg = ROOT / "scenarios" / "plant.sumocfg"
    proc = bridge(cfg, broker, agvs=2)
    master = Master(broker.port)
    try:
        online(master, "agv1")
        demo = subprocess.run(
            [sys.executable, "tools/examples/vda5050_demo.py", str(cfg), "--broker", broker.url,
             "--agv", "agv1", "--pick", "RA2", "--drop", "RA1", "--timeout", "60"],
            cwd=ROOT, capture_output=True, text=True, timeout=180,
        )  # fmt: skip
    finally:
        proc.send_signal(signal.SIGTERM)
        proc.communicate(timeout=60)
    assert demo.returncode == 0, demo.stderr
    lines = demo.stdout.splitlines()
    assert lines[0].startswith("order demo-RA2-RA1: PK2 ")
    assert "pick RUNNING" in demo.stdout and lines[-1].split()[1] == "RA1"
    assert lines[-1].endswith("pick FINISHED  drop FINISHED  driving False")
    assert master.invalid == []
    master.close()


def test_rejection_update_cancel_and_two_agvs_over_the_broker(cfg, broker, tmp_path):
    """The scripted cases of tests/vda5050/test_vda5050_drive.py once more over the broker, in
    one bridge session with two AGVs (agv0 on a, agv1 on c)."""
    master = Master(broker.port)
    proc = bridge(cfg, broker, "--out", tmp_path / "out", agvs=2, speed=10)  # (the cancel
    # must come before the AGV is at the order's end: 2 s of wall time for it)
    last = lambda serial: master.of(serial, "state")[-1]  # noqa: E731
    try:
        online(master, "agv0")
        online(master, "agv1")
        master.send("agv0", "order", order(["a", "b", "c"], oid="bad"))  # no segment a -> b
        master.wait(lambda: any(e["errorType"] == "noRouteError" for e in last("agv0")["errors"]))
        assert last("agv0")["lastNodeId"] == "a" and last("agv0")["orderId"] == ""
        master.send("agv1", "order", order(["c", "e", "d"], oid="away"))
        master.send("agv0", "order", order(["a", "f", "b"], released=2))  # b: the horizon
        master.wait(lambda: last("agv0")["lastNodeId"] == "f" and not last("agv0")["driving"])
        assert [n["nodeId"] for n in last("agv0")["nodeStates"]] == ["b"]
        master.send("agv0", "order", order(["f", "b", "c", "e"], update=1, first_seq=2))
        master.wait(lambda: last("agv0")["lastNodeId"] == "e" and not last("agv0")["nodeStates"])
        assert last("agv0")["orderUpdateId"] == 1 and last("agv0")["errors"] == []
        master.wait(lambda: last("agv1")["lastNodeId"] == "d" and not last("agv1")["driving"])
        master.send("agv1", "order", order(["d", "a", "f", "b", "x", "y"], oid="long"))
        master.wait(lambda: last("agv1")["lastNodeId"] == "a")
        master.send("agv1", "instantActions", instant(("c1", "cancelOrder")))
        done = master.wait(lambda: actions_of(last("agv1")).get("c1") == "FINISHED" and last(
            "agv1"))  # fmt: skip
        assert done["nodeStates"] == [] and not done["driving"]
        assert done["lastNodeId"] in ("a", "f", "b", "x") and done["orderId"] == "long"  # not y
    finally:
        stop(proc)
    checked(proc, master)
    m = json.loads((tmp_path / "out" / "summary.json").read_text())["measures"]
    assert m["collisions"] == 0 and m["shared_station_steps"] == 0 and m["head_on_steps"] == 0
    assert (m["orders_rejected"], m["orders_finished"], m["orders_failed"]) == (1, 2, 1)


def test_a_bad_scenario_or_fleet_is_named_before_the_broker():
    r = cli("vda5050", "no-such.sumocfg", "--broker", "mqtt://127.0.0.1:1")
    assert r.returncode == 1 and "no-such.sumocfg: no such scenario file" in r.stderr
    r = cli("vda5050", "scenarios/warehouse.sumocfg", "--agvs", "999", "--broker",
            "mqtt://127.0.0.1:1")  # fmt: skip
    assert r.returncode == 1 and "at most 225" in r.stderr and r.stderr.count("\n") == 1
