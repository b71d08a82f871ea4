"""A live openTCS kernel drives the VDA 5050 bridge (issue 33): ``python
tools/examples/opentcs_check.py``.

It builds openTCS 7.5.0 with its VDA 5050 driver (``build.sh`` of the openTCS folder:
``$AGVSUMO_OPENTCS``, else ``../shared/opentcs`` beside the project; the build caches in
``~/.cache/agvsumo-opentcs``), then starts, on 127.0.0.1 and free ports,

* mosquitto,
* the bridge, ``python -m agvsumo vda5050 scenarios/plant.sumocfg --vda-version 2.0.0
  --agvs N --speed-factor K --out DIR``,
* the kernel, with the plant model ``networks/plant.opentcs.xml`` (its first N vehicles, each
  given the driver's four ``vda5050:*`` properties) and a kernel configuration of its own
  (drivers enabled at start, the broker, the web API on a free port, RMI and the loopback
  driver off, ``defaultdispatcher.parkIdleVehicles = true``),

and drives the plant through openTCS's web API (``/v1``):

1. four transport orders, each "Load cargo" at one rack and "Unload cargo" at another, each
   for one vehicle: ``check-withdraw`` (Vehicle-01) first, alone; once it is withdrawn,
   ``check-pause`` (Vehicle-02), ``check-plain`` (Vehicle-03) and ``check-reuse``
   (Vehicle-01 again) at once;
2. ``check-withdraw`` is withdrawn at once (``immediate=true``) while its vehicle drives:
   openTCS's driver sends ``cancelOrder``, and resends it unchanged (the same actionId)
   whenever a state comes that does not show it yet; the check sends it once more itself,
   unchanged, so that the bridge gets a resend in every run (``--no-resend``: not). The
   order must go WITHDRAWN, then FAILED; the bridge must report that cancelOrder RUNNING,
   then FINISHED, never FAILED (a resent actionId is not run again) and openTCS must then
   have the vehicle where the AGV stopped; Vehicle-01 must then do ``check-reuse`` to its
   end. (Alone, because openTCS frees the withdrawn vehicle's route at once while the AGV
   drives on to the station it is committed to: a vehicle given that station meanwhile
   would make the kernel refuse the AGV's position, and both would stand for good.)
3. Vehicle-02 is paused while it drives ``check-pause`` (``startPause``): it must stop at a
   station and stand there while paused, openTCS's order still BEING_PROCESSED; unpaused
   (``stopPause``) it drives on;
4. every order other than the withdrawn one must end FINISHED, and the bridge's
   ``orders.csv`` must agree: each of the orders' VDA 5050 orders (openTCS's orderId is the
   transport order's name and the drive order's index, ``check-plain-0``) ends
   ``finished`` on the vehicle that openTCS names, the withdrawn one ``failed``
   (``cancelled``). The bridge must stop cleanly, with no collision counted.

It prints what it did and a verdict; exit status 0 when every check passed, 1 when one
failed, 2 when it cannot run here (no java, mvn or mosquitto, no openTCS folder, or the build
failed for lack of network). Every process it started is stopped however it ends (the
kernel's whole process group). On a failure the work folder (the kernel's log, the bridge's
output and ``--out``) is kept and named.

    python tools/examples/opentcs_check.py [--agvs 3] [--speed-factor 20] [--keep]

About 35 s when built (the kernel's start-up 5-15 s of it); the first build about 2 minutes.

The package: :mod:`.build` finds the JDK, mvn and mosquitto and builds the kernel;
:mod:`.kernel` writes its model and configuration and starts it; :mod:`.processes` starts
and stops every process; :mod:`.webapi` is openTCS's web API and its status events;
:mod:`.monitor` watches the AGVs' MQTT topics; :mod:`.harness` starts everything and says,
fails and waits; :mod:`.scenario` drives the orders, the withdrawal and the pause and checks
how they end; :mod:`.check` runs it all and stops everything; :mod:`.cli` is the command
line (``tools/examples/opentcs_check.py``).
"""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
#: the bridge's AGVs as openTCS's driver addresses them (the kernel's model and the monitor)
MANUFACTURER, INTERFACE = "agvsumo", "uagv"


class Unavailable(Exception):
    """The check cannot run here: a tool missing, or the build had no network."""


class CheckFailed(AssertionError):
    """A check failed."""
