"""SUMO's own outputs of a run (agvsumo.sumo.outputs), read back with SUMO's sumolib."""

import sumolib
from helpers import ROOT, cli

W = ROOT / "scenarios" / "warehouse.sumocfg"


def test_sumo_outputs_are_written_for_sumos_tools(tmp_path):
    out = tmp_path / "run"
    proc = cli("run", W, "--duration", "60", "-q", "--out", out, "--sumo-output",
               "fcd,tripinfo", "--sumo-arg=--fcd-output.acceleration")  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    assert "and SUMO's fcd,tripinfo to" in proc.stdout
    steps = list(sumolib.xml.parse(str(out / "fcd.xml"), "timestep"))
    assert len(steps) == 60 and {v.id for v in steps[-1].vehicle} == {f"agv{i}" for i in range(14)}
    assert steps[-1].vehicle[0].acceleration is not None  # the --sumo-arg took effect
    trips = list(sumolib.xml.parse(str(out / "tripinfo.xml"), "tripinfo"))
    assert len(trips) == 14  # (unfinished: AGVs never arrive)


def test_sumo_outputs_refuse_what_would_break_the_run():
    for args, needle in [
        (["--sumo-output", "fcd"], "give --out DIR too"),
        (["--sumo-arg=--time-to-teleport 10"], "agvsumo sets --time-to-teleport itself"),
        (["--sumo-arg=--nosuch-option 1"], "SUMO 1.28.0 has no option --nosuch-option"),
    ]:
        proc = cli("run", W, "--duration", "5", "-q", *args)
        assert proc.returncode == 1 and needle in proc.stderr, proc.stderr
        assert "Traceback" not in proc.stderr
