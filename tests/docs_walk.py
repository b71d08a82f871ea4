"""The commands of README.md and docs/*.md that a test walks (tests/cli/test_docs_walk.py).

A block is walked when the line before its ```` ```bash ```` fence is a marker::

    <!-- walk: duration=60 set=--trials:2 expect="status ok" cwd=docs/netedit -->

Options (shell words): ``duration=S`` caps every ``--duration`` at S seconds and gives
``run``, ``demand`` and ``peer-taxi`` one where the page has none; ``set=FLAG:VALUE``
gives FLAG that value (``--trials:2``); ``expect=REGEX`` (repeatable) is a claim the
page makes, looked for in what the block printed; ``cwd=DIR`` runs the block there (a
folder of the copy). A block's commands run one after the other in a copy of the
repository's data folders, each must exit 0. ``pip install ... &&`` is left off (the
package is installed), as are ``# comments`` and ``[optional parts]``.
"""

from __future__ import annotations

import re
import shlex
from dataclasses import dataclass, field
from pathlib import Path

MARKER = re.compile(r"^<!-- walk:?(.*?)-->\s*$")
SHORT_RUNS = ("run", "demand", "peer-taxi")


@dataclass
class Block:
    page: str
    line: int
    commands: list[str]
    duration: float | None = None
    sets: dict[str, str] = field(default_factory=dict)
    expect: list[str] = field(default_factory=list)
    cwd: str = "."

    @property
    def name(self) -> str:
        return f"{self.page}:{self.line}"


def blocks(root: Path) -> list[Block]:
    """Every marked block of README.md and docs/*.md."""
    out = []
    for page in [root / "README.md", *sorted((root / "docs").glob("*.md"))]:
        lines = page.read_text().splitlines()
        for k, text in enumerate(lines[:-1]):
            m = MARKER.match(text)
            if m and lines[k + 1].startswith("```bash"):
                end = next(j for j in range(k + 2, len(lines)) if lines[j].startswith("```"))
                block = Block(str(page.relative_to(root)), k + 2, _commands(lines[k + 2 : end]))
                _options(block, m.group(1))
                out.append(block)
    return out


def _commands(lines: list[str]) -> list[str]:
    joined, out = " ".join(x.rstrip("\\") if x.endswith("\\") else x + "\n" for x in lines), []
    for line in joined.splitlines():
        line = re.sub(r"\s#\s.*$", "", line).strip()
        line = re.sub(r"\s*\[[^\]]*\]", "", line)
        line = re.sub(r"^pip install [^&]*&&\s*", "", line)
        if line:
            out.append(line)
    return out


def _options(block: Block, text: str) -> None:
    for word in shlex.split(text):
        key, _, value = word.partition("=")
        if key == "duration":
            block.duration = float(value)
        elif key == "set":
            flag, _, v = value.partition(":")
            block.sets[flag] = v
        elif key == "expect":
            block.expect.append(value)
        elif key == "cwd":
            block.cwd = value
        else:
            raise ValueError(f"{block.name}: unknown walk option {key!r}")


def shortened(command: str, block: Block, python: str) -> list[str]:
    """The command's words as the test runs it: its own Python, the block's settings."""
    words = shlex.split(command)
    if words[:3] == ["python", "-m", "agvsumo"] or words[:1] == ["python"]:
        words[0] = python
    for flag, value in block.sets.items():
        if flag in words:
            words[words.index(flag) + 1] = value
    if block.duration is not None:
        if "--duration" in words:
            k = words.index("--duration") + 1
            words[k] = f"{min(float(words[k]), block.duration):g}"
        elif len(words) > 3 and words[3] in SHORT_RUNS:
            words += ["--duration", f"{block.duration:g}"]
    return words
