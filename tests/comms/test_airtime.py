"""The channel's capacity (comms/airtime.py): hand-computed airtime, and runs in which
every controller's messages take it."""

import math

import numpy as np
import pytest
from helpers import ROOT

from agvsumo.comms import Airtime, Channel, Message, Receivers
from agvsumo.comms.airtime import message_bytes
from agvsumo.sim.loop import RunConfig, run

WAREHOUSE = ROOT / "scenarios" / "warehouse.sumocfg"


def test_messages_queue_for_the_medium():
    # 100 bytes/s, 1 s steps: a "cancel" frame (62 + 8 = 70 bytes) takes 0.7 s
    air = Airtime(100.0, 1.0, max_wait=1.0)
    assert message_bytes("cancel") == 70
    assert air.admit("cancel", 0) == 0  # on air 0 - 0.7 s: within the step
    assert air.admit("cancel", 0) == 1  # 0.7 - 1.4 s: one step late
    assert air.dropped == {} and air.sent == 2


def test_a_message_that_would_wait_too_long_is_dropped():
    air = Airtime(100.0, 1.0, max_wait=1.0)
    for _ in range(2):
        air.admit("cancel", 0)  # the medium is busy until 1.4 s
    assert air.admit("cancel", 0) is None  # it would wait 1.4 s > 1 s
    assert air.dropped == {"cancel": 1} and air.sent == 2
    assert air.mean_wait_s() == pytest.approx(0.35)  # (0 + 0.7) / 2
    assert air.load_pct(10.0) == pytest.approx(14.0)  # 1.4 s of 10


def test_radio_cells_each_have_the_capacity():
    air = Airtime(100.0, 1.0, cell=10.0, max_wait=5.0)
    assert air.admit("cancel", 0, (1.0, 1.0)) == 0
    assert air.admit("cancel", 0, (15.0, 1.0)) == 0  # another cell: free
    assert air.admit("cancel", 0, (9.0, 9.0)) == 1  # the first cell again


def test_broadcasts_take_airtime_once_and_arrive_late():
    ch = Channel(airtime=Airtime(100.0, 1.0, max_wait=5.0))
    rec = Receivers(("a", "b", "c"), np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]))
    for k in range(2):  # 62 + 22 bytes each: 0.84 s of airtime
        ch.broadcast(Message("agv-field", "x", k), "agv", 0.0, 0.0, math.inf)
    first = ch.end_step({"agv": rec})
    assert [m.payload for m in first["a"]] == [0]  # the second ends at 1.68 s: a step late
    later = ch.end_step({"agv": rec})
    assert [m.payload for m in later["a"]] == [1] and ch.delivered["agv-field"] == 6
    assert ch.airtime.sent == 2


@pytest.mark.parametrize("controller", ["cnet", "greedy", "dyncnet"])
def test_every_controller_feels_loss_and_a_narrow_channel(controller):
    def measures(**settings):
        config = RunConfig(WAREHOUSE, controller=controller, duration=900, seed=4,
                           settings=tuple((k, str(v)) for k, v in settings.items()))  # fmt: skip
        result = run(config)
        assert result.status == "ok"
        return result.measures

    base, lossy, narrow = measures(), measures(msg_loss=0.3), measures(msg_bandwidth=60)
    assert base["lost_messages"] == 0 and lossy["lost_messages"] > 0
    assert base["receptions"] != lossy["receptions"]  # they went through the channel
    assert narrow["channel_load_pct"] > 30 and narrow["airtime_wait_s"] > 0
    assert narrow["receptions"] != base["receptions"]


def test_radio_cells_in_a_run_split_the_floor_where_the_agvs_are():
    """A run with ``msg_cell`` gives each cell the capacity (the channel knows where each
    AGV and station is): the busiest cell carries less than the one medium did."""

    def measures(**settings):
        config = RunConfig(WAREHOUSE, controller="cnet", duration=600, seed=4,
                           settings=tuple((k, str(v)) for k, v in settings.items()))  # fmt: skip
        result = run(config)
        assert result.status == "ok"
        return result.measures

    one, cells = measures(msg_bandwidth=60), measures(msg_bandwidth=60, msg_cell=20)
    assert cells["channel_load_pct"] < one["channel_load_pct"]
    assert cells["airtime_wait_s"] < one["airtime_wait_s"]
