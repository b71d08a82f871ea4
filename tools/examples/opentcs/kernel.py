"""The kernel's own folder (``OPENTCS_BASE``): the plant model with the driver's vehicle
properties, the kernel configuration, and the kernel's start in a process group of its own."""

from __future__ import annotations

import os
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

from . import INTERFACE, MANUFACTURER, ROOT, CheckFailed
from .processes import Processes

MODEL = ROOT / "networks" / "plant.opentcs.xml"


def vehicle_name(k: int) -> str:
    return f"Vehicle-{k + 1:02d}"


def serial(k: int) -> str:
    return f"agv{k}"


def vehicle_properties(k: int) -> dict[str, str]:
    """What openTCS's driver needs to take a vehicle: its four ``vda5050:*`` properties."""
    return {"vda5050:version": "2.0", "vda5050:interfaceName": INTERFACE,
            "vda5050:manufacturer": MANUFACTURER, "vda5050:serialNumber": serial(k)}  # fmt: skip


def write_model(dest: Path, agvs: int, source: Path = MODEL) -> list[str]:
    """The plant model with its first ``agvs`` vehicles (the others dropped), each with
    :func:`vehicle_properties`; returns the vehicles' names."""
    tree = ET.parse(source)
    model = tree.getroot()
    vehicles = model.findall("vehicle")
    if len(vehicles) < agvs:
        raise CheckFailed(f"{source} has {len(vehicles)} vehicles, {agvs} asked for")
    for v in vehicles[agvs:]:
        model.remove(v)
    names = []
    for k, v in enumerate(vehicles[:agvs]):
        if v.get("name") != vehicle_name(k):
            raise CheckFailed(f"{source}: vehicle {k} is {v.get('name')}, not {vehicle_name(k)}")
        at = [c.tag for c in v].index("vehicleLayout")  # (properties come before it)
        for j, (key, value) in enumerate(vehicle_properties(k).items()):
            v.insert(at + j, ET.Element("property", name=key, value=value))
        names.append(v.get("name"))
    dest.parent.mkdir(parents=True, exist_ok=True)
    tree.write(dest, encoding="UTF-8", xml_declaration=True)
    return names


def kernel_properties(broker_port: int, web_port: int) -> dict[str, str]:
    """The kernel configuration (``config/opentcs-kernel.properties``) over the defaults."""
    return {
        "kernelapp.autoEnableDriversOnStartup": "true",
        "commadapter.vehicle.vda5050.mqtt.brokerHost": "127.0.0.1",
        "commadapter.vehicle.vda5050.mqtt.brokerPort": str(broker_port),
        "commadapter.vehicle.vda5050.mqtt.clientId": f"opentcs-check-{os.getpid()}",
        "servicewebapi.bindAddress": "127.0.0.1",
        "servicewebapi.bindPort": str(web_port),
        "servicewebapi.v8.enable": "false",
        "rmikernelinterface.enable": "false",
        "virtualvehicle.enable": "false",
        "virtualperipheral.enable": "false",
        "defaultdispatcher.parkIdleVehicles": "true",
    }


def kernel_base(kernel: Path, base: Path, agvs: int, broker_port: int, web_port: int) -> list[str]:
    """The kernel's own folder (``OPENTCS_BASE``): config/ (the build's, and our
    properties), data/model.xml, log/; returns the vehicles' names."""
    shutil.copytree(kernel / "config", base / "config", dirs_exist_ok=True)
    (base / "log").mkdir(parents=True, exist_ok=True)
    props = kernel_properties(broker_port, web_port)
    (base / "config" / "opentcs-kernel.properties").write_text(
        "# written by tools/examples/opentcs_check.py\n"
        + "".join(f"{k} = {v}\n" for k, v in props.items())
    )
    return write_model(base / "data" / "model.xml", agvs)


def start_kernel(procs: Processes, kernel: Path, base: Path) -> None:
    """Starts the built ``kernel`` on the folder ``base`` (:func:`kernel_base`), in a process
    group of its own: startKernel.sh's java and whatever it starts are stopped together."""
    # (startKernel.sh runs $JAVA when set, over the JDK the build found)
    env = {k: v for k, v in os.environ.items() if k != "JAVA"} | {"OPENTCS_BASE": str(base)}
    procs.start("kernel", [str(kernel / "startKernel.sh")], base / "kernel.out",
                group=True, cwd=base, env=env)  # fmt: skip
