"""Every marked command of README.md and docs/*.md works as printed (tests/docs_walk.py):
run with short durations in a copy of the repository's data, exit status 0, and the
claims its page makes, where the marker names them, in what it printed. In the soak tier
(its commands take minutes together)."""

import re
import shutil
import subprocess
import sys

import pytest
from docs_walk import blocks, shortened
from helpers import ROOT

pytestmark = pytest.mark.slow
COPIED = ("scenarios", "networks", "specs", "results", "docs/netedit", "docs/tuning")
BLOCKS = blocks(ROOT)


def test_the_pages_mark_the_commands_a_user_runs_first():
    pages = {b.page for b in BLOCKS}
    assert {"README.md", "docs/peers.md", "docs/tuning.md", "docs/channel.md"} <= pages
    assert len(BLOCKS) >= 8


@pytest.fixture(scope="module")
def tree(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("walk")
    for d in COPIED:
        shutil.copytree(ROOT / d, tmp / d)
    return tmp


@pytest.mark.parametrize("block", BLOCKS, ids=[b.name for b in BLOCKS])
def test_a_documented_command_works_as_printed(block, tree):
    printed = []
    for command in block.commands:
        words = shortened(command, block, sys.executable)
        proc = subprocess.run(words, cwd=tree / block.cwd, capture_output=True, text=True,
                              timeout=600)  # fmt: skip
        assert proc.returncode == 0, f"{block.name}: {' '.join(words)}\n{proc.stderr[-2000:]}"
        assert "Traceback" not in proc.stderr, proc.stderr
        printed.append(proc.stdout + proc.stderr)
    text = "\n".join(printed)
    for claim in block.expect:
        assert re.search(claim, text), f"{block.name}: {claim!r} not printed:\n{text[-3000:]}"
