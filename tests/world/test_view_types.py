"""The view's types: activities and tasks are enums equal to the names files carry, and the
Decision union names every decision the fleet applies."""

import typing

from agvsumo.world import view
from agvsumo.world.view import Activity, Decision, Task


def test_activities_and_tasks_are_their_names_in_files():
    assert [str(a) for a in Activity] == ["idle", "moving", "waiting", "dwelling", "charging"]
    assert [f"{t}" for t in Task] == ["pick", "drop", "wait-drop", "charge"]
    assert Task.WAIT_DROP == "wait-drop" and {"charge": 1}[Task.CHARGE] == 1
    assert (view.PICK, view.IDLE) == (Task.PICK, Activity.IDLE)


def test_the_decision_union_is_complete():
    decisions = {
        obj for obj in vars(view).values()
        if isinstance(obj, type) and hasattr(obj, "__dataclass_fields__")
        and "agv" in obj.__dataclass_fields__ and obj is not view.AgvView
    }  # fmt: skip
    assert set(typing.get_args(Decision)) == decisions
    assert {"Charge", "StopCharge"} <= {d.__name__ for d in decisions}
