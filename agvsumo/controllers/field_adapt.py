"""Online adaptation of paramPrior (``--set adaptPrior=true``; off by default; issue 17).

The report ends its parameter study wishing the parameters were adjusted online (6.3,
chapter 7), and its paramPrior study shows the trade-off such an adjustment can steer:
a larger paramPrior evens out the wait among pick locations (figure 6.12: less
starvation of remote picks) at the price of a longer mean wait (figure 6.11). So the
field method watches that balance and moves paramPrior along it:

* **What is watched**: the waits at each pick location over the last ``adaptWindow``
  seconds: transports picked up there (their wait) and transports still waiting there
  (their age so far, a lower bound of their wait, so that a starving pick shows at once).
  The pick locations' transport agents see these where they are; no message is added.
* **Every ``adaptEvery`` seconds**: ``r`` = the largest mean wait of a pick location over
  the mean wait of all those transports. If ``r > adaptTarget`` (default 2, the starvation
  bound of issue 17), paramPrior is multiplied by ``adaptStep`` (1.25); if ``r <
  adaptTarget / adaptStep ** 2``, divided by it (the mean wait is then worth more than the
  evenness); in between it stays. paramPrior stays within 0.5 .. 50, the range ``tune``
  searches. With fewer than ``MIN_OBSERVED`` transports in the window nothing changes.

These are our choices; the report gives no rule.
"""

from __future__ import annotations

from collections import deque

MIN_OBSERVED = 10
PRIOR_RANGE = (0.5, 50.0)


class PriorAdapter:
    def __init__(self, params: dict):
        self.target = float(params["adaptTarget"])
        self.every = float(params["adaptEvery"])
        self.window = float(params["adaptWindow"])
        self.step = float(params["adaptStep"])
        self.picked: deque[tuple[float, str, float]] = deque()  # (time, pick, wait)
        self.next = self.every
        self.history: list[tuple[float, float, float]] = []  # (time, paramPrior, r)

    def saw_pick_up(self, now: float, pick: str, wait: float) -> None:
        self.picked.append((now, pick, wait))

    def due(self, now: float) -> bool:
        return now >= self.next

    def adapt(self, now: float, prior: float, waiting) -> float:
        """The new paramPrior, from the window's waits and the open transports
        ``waiting`` (with ``pick`` and ``created``)."""
        self.next = now + self.every
        while self.picked and self.picked[0][0] < now - self.window:
            self.picked.popleft()
        by_pick: dict[str, list[float]] = {}
        for _, pick, wait in self.picked:
            by_pick.setdefault(pick, []).append(wait)
        for t in waiting:
            by_pick.setdefault(t.pick, []).append(now - t.created)
        waits = [w for ws in by_pick.values() for w in ws]
        if len(waits) < MIN_OBSERVED or sum(waits) <= 0:
            return prior
        mean = sum(waits) / len(waits)
        r = max(sum(ws) / len(ws) for ws in by_pick.values()) / mean
        if r > self.target:
            prior *= self.step
        elif r < self.target / self.step**2:
            prior /= self.step
        prior = min(PRIOR_RANGE[1], max(PRIOR_RANGE[0], prior))
        self.history.append((now, prior, r))
        return prior
