"""Progress as a run outcome: stretches without a pick-up or drop while work waits."""

from fake_driver import FakeRun
from layouts import ring

from agvsumo.fleet.agv import Agv
from agvsumo.fleet.progress import Progress
from agvsumo.world.transports import Demand
from agvsumo.world.view import Reroute


def _agv(i=0, load=None, task=None, stranded=False):
    a = Agv(f"agv{i}", i, [("a", "b")])
    a.load, a.task, a.stranded = load, task, stranded
    return a


def test_the_clock_runs_only_while_some_agv_could_do_waiting_work():
    p = Progress(timeout=100.0)
    free, charging = _agv(0), _agv(1, task="charge")
    assert not p.step(10.0, 0, [free])  # nothing waits: no stretch
    assert not p.step(50.0, 2, [free])  # transports wait from here (since 10)
    assert p.longest == 40.0
    assert p.step(110.0, 2, [free])  # 100 s: a live-lock, told once
    assert not p.step(120.0, 2, [free]) and p.longest == 110.0
    p.worked = True  # a pick-up began: the stretch ends
    assert not p.step(130.0, 2, [free])
    assert not p.step(200.0, 2, [charging])  # only a charging AGV: nobody could serve
    assert not p.step(290.0, 2, [charging, _agv(2, stranded=True)])
    assert p.longest == 110.0
    # a loaded AGV's drop is work even with no transport waiting
    assert not p.step(300.0, 0, [_agv(3, load="t1")])
    assert p.step(400.0, 0, [_agv(3, load="t1")])


def test_a_run_with_work_no_agv_does_ends_as_a_livelock():
    """A transport waits and the AGVs only drive round a ring (no controller picks it up):
    the run ends with status livelock after progress_timeout, with one livelock event."""
    run = FakeRun(ring("loop", 6, types={"r2": 'type="pick"', "r5": 'type="drop"'}),
                  ["r0"], park_after=1e9, progress_timeout=120.0)  # fmt: skip
    run.book.create(Demand(0.0, "r2", "r5", 1), 0.0)
    while run.fleet.status == "ok" and run.time < 200:
        a = run.fleet.agvs[0]
        nxt = [] if a.plan or not a.at else [Reroute(a.id, (f"r{(int(a.at[1]) + 1) % 6}",))]
        run.step(nxt)
    assert run.fleet.status == "livelock" and run.time == 120
    (event,) = run.events("livelock")
    assert event[0] == 120.0 and event[5] == 120.0  # waiting since time 0


def test_under_a_master_control_a_livelock_is_recorded_and_the_run_goes_on():
    run = FakeRun(ring("loop", 6, types={"r2": 'type="pick"', "r5": 'type="drop"'}),
                  ["r0"], park_after=1e9, progress_timeout=50.0, autonomous=False)  # fmt: skip
    run.book.create(Demand(0.0, "r2", "r5", 1), 0.0)
    for _ in range(120):
        run.step()
    assert run.fleet.status == "ok" and len(run.events("livelock")) == 1
    assert run.fleet.progress.longest == 120.0


def test_run_says_livelock_and_exits_with_4(tmp_path):
    """End to end on the warehouse with a progress timeout far too short for it: the run
    ends at the first stretch of 5 s with work waiting and no pick-up or drop."""
    from helpers import cli

    out = cli("run", "scenarios/warehouse.sumocfg", "--duration", "300", "-q",
              "--set", "progress_timeout=5", "--out", tmp_path / "run")  # fmt: skip
    assert out.returncode == 4, out.stderr
    assert "status livelock" in out.stdout
    assert "longest time without a pick-up or drop while work waited (s)" in out.stdout
    import json

    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["status"] == "livelock"
    assert summary["measures"]["longest_no_progress_s"] == 5.0
    assert summary["measures"]["simulated_s"] < 300
