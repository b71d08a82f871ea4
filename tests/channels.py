"""A channel that loses chosen messages, for the protocols' tests."""

import numpy as np

from agvsumo.comms import Channel


class Dropping(Channel):
    """Lossy (so messages are acknowledged); loses the first ``n`` messages of each kind
    in ``drop``."""

    def __init__(self, delay=0, **drop):
        super().__init__(loss=1e-12, delay=delay)
        self.drop = {k.replace("_", "-"): n for k, n in drop.items()}

    def _fates(self, kind, late):
        lost = np.zeros(len(late), bool)
        if self.drop.get(kind, 0) > 0:
            self.drop[kind] -= 1
            lost[:] = True
        self.lost[kind] += int(lost.sum())
        now = ~lost & (late == 0) if self.delay == 0 else np.zeros(len(late), bool)
        self.delivered[kind] += int(now.sum())
        return now, lost


def decide_steps(ctrl, agvs, transports, steps):
    """Decide in each step of ``steps`` with the inbox the channel delivered at the end of
    the step before; the decisions by step."""
    from views import view

    out, inbox = {}, {}
    for step in steps:
        out[step] = ctrl.decide(view(agvs, transports, step=step), inbox)
        inbox = ctrl.channel.end_step({})
    return out
