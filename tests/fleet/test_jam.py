"""jam.csv: every AGV's place and wait when a run ends stuck."""

from agvsumo.fleet.agv import Agv
from agvsumo.fleet.jam import COLUMNS, jam_table


def test_the_snapshot_names_each_agvs_place_wait_and_cycle():
    a = Agv("agv0", 0, [("x", "s1")])
    b = Agv("agv1", 1, [("s1", "s2")])
    c = Agv("agv2", 2, [("s0", "s1"), ("s3", "s1")])  # driving, then queued before s1
    a.plan, b.plan = ["s2"], ["s1"]
    a.blocked_by, a.blocked_at, a.waiting_since = 1, ("s2", "chain:0"), 40.0
    b.blocked_by, b.blocked_at, b.waiting_since, b.load = 0, ("s1",), 30.0, "t7"
    a.held, b.held = {"s1", "chain:0"}, {"s2"}
    c.go()
    c.queued, c.blocked_by = True, 0
    frame = jam_table([a, b, c], 100.0)
    assert tuple(frame.columns) == COLUMNS and len(frame) == 3
    rows = frame.set_index("agv")
    assert rows.loc["agv0", "where"] == "s1" and rows.loc["agv0", "waits_for"] == "agv1"
    assert rows.loc["agv0", "asks_for"] == "s2 chain:0"
    assert rows.loc["agv0", "holds"] == "chain:0 s1"
    assert rows.loc["agv0", "cycle"] == "agv0 agv1" and rows.loc["agv1", "cycle"] == "agv1 agv0"
    assert rows.loc["agv1", "load"] == "t7" and rows.loc["agv1", "state"] == "waiting"
    # a queued AGV is where its place is, waits for the one ahead, and is in no cycle
    assert rows.loc["agv2", "where"] == "s3->s1" and bool(rows.loc["agv2", "queued"])
    assert rows.loc["agv2", "waits_for"] == "agv0" and rows.loc["agv2", "cycle"] == ""
