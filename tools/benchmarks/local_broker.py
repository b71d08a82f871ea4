"""A local MQTT broker on 127.0.0.1 and a free port, for the VDA 5050 bridge's benchmark
and tests: mosquitto where it is installed (``.ci/run`` installs it), else amqtt from PyPI
(the test extra). ``Broker(folder).start()``, ``.url``, ``.stop()``."""

import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Broker:
    def __init__(self, tmp: Path):
        self.port = free_port()
        self.tmp = tmp
        self.kind = "mosquitto" if shutil.which("mosquitto") else "amqtt"
        self.proc = None

    def start(self) -> None:
        if self.kind == "mosquitto":
            conf = self.tmp / "mosquitto.conf"
            conf.write_text(f"listener {self.port} 127.0.0.1\nallow_anonymous true\n")
            cmd = [shutil.which("mosquitto"), "-c", str(conf)]
        else:
            conf = self.tmp / "amqtt.yaml"
            conf.write_text("listeners:\n  default:\n    type: tcp\n"
                            f"    bind: 127.0.0.1:{self.port}\n"
                            "plugins:\n  amqtt.plugins.authentication.AnonymousAuthPlugin:\n"
                            "    allow_anonymous: true\n")  # fmt: skip
            cmd = [sys.executable, "-c", "from amqtt.scripts.broker_script import main; main()",
                   "-c", str(conf)]  # fmt: skip
        self.proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline:
            try:
                socket.create_connection(("127.0.0.1", self.port), timeout=0.5).close()
                return
            except OSError:
                time.sleep(0.1)
        raise RuntimeError(f"{self.kind} did not start on port {self.port}")

    def stop(self) -> None:
        if self.proc is not None:
            self.proc.terminate()
            self.proc.wait(10)
            self.proc = None

    @property
    def url(self) -> str:
        return f"mqtt://127.0.0.1:{self.port}"
