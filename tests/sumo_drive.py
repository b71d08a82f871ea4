"""Drive one AGV along a route in real SUMO and return the distance it covered."""

import itertools
from pathlib import Path

import libsumo

from agvsumo.sumo.scenario import AGV_VTYPE


def drive(net: Path, layout, stations: list[str], tmp: Path, max_steps: int = 2000) -> float:
    """Distance SUMO's odometer shows after driving ``stations[0] -> ... -> stations[-1]``,
    starting with the front at ``stations[0]`` (the start of the first edge), so the
    expected value is the sum of the segment lengths."""
    edges = [f"{a}__{b}" for a, b in itertools.pairwise(stations)]
    last_len = layout.graph.edges[stations[-2], stations[-1]]["length"]
    vtype = " ".join(f'{k}="{v}"' for k, v in AGV_VTYPE.items())
    routes = tmp / "drive.rou.xml"
    routes.write_text(
        f'<routes><vType {vtype}/><vehicle id="v" type="agv" depart="0" departPos="0" '
        f'departSpeed="0"><route edges="{" ".join(edges)}"/>'
        f'<stop lane="{edges[-1]}_0" endPos="{last_len}" duration="1000000"/></vehicle></routes>'
    )
    libsumo.start(
        [
            "sumo",
            "-n",
            str(net),
            "-r",
            str(routes),
            "--step-length",
            "0.5",
            "--no-step-log",
            "--time-to-teleport",
            "-1",
            "--no-warnings",
        ]
    )
    try:
        for _ in range(max_steps):
            libsumo.simulationStep()
            if "v" in libsumo.vehicle.getIDList() and libsumo.vehicle.isStopped("v"):
                return libsumo.vehicle.getDistance("v")
        raise AssertionError("the vehicle never reached the end of its route")
    finally:
        libsumo.close()
