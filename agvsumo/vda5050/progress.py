"""How far an AGV is along its VDA 5050 order (issue 18): the state's nodeStates and
edgeStates shrinking as it drives, its actionStates, and a cancellation (6.6.3, 6.10).

A node is traversed when the AGV reaches it; it then leaves ``nodeStates``, and the edge
that led to it leaves ``edgeStates``. The first node of an accepted order is where the AGV
stands: traversed at once. A node's actions are WAITING until the AGV reaches it, then run
one after another (RUNNING, then FINISHED or FAILED); an edge's actions run at its start
node, after the node's own, once the edge is released (a pick or a drop is a dwell: it
cannot be done driving).
"""

from __future__ import annotations

from bisect import bisect_right

from agvsumo.vda5050.orders import Order, Step

WAITING, RUNNING, FINISHED, FAILED = "WAITING", "RUNNING", "FINISHED", "FAILED"


class Progress:
    def __init__(self, order: Order):
        self.order = order
        self.done = order.nodes[0].sequence  # the sequenceId of the last traversed node
        self.last_node = order.nodes[0].id
        self.actions: dict[str, list] = {}  # actionId -> [actionType, status, result]
        self.take(order)

    def take(self, order: Order) -> None:
        """The held order becomes ``order`` (an update stitched onto it): its new actions
        join as WAITING, those already known keep their state."""
        self.order = order
        self._edges = {e.sequence: e for e in order.edges}
        for step in order.nodes + order.edges:
            for a in step.actions:
                self.actions.setdefault(a.id, [a.type, WAITING, ""])

    def actions_at(self, node: Step) -> list:
        """What runs at ``node``: its actions, then those of the released edge leaving it
        (a dwell cannot be done driving: an edge's pick or drop runs at its start)."""
        edge = self._edges.get(node.sequence + 1)
        return list(node.actions) + list(edge.actions if edge and edge.released else ())

    def ahead(self) -> list[Step]:
        """The base nodes still to reach, in order."""
        base = self.order.base
        return list(base[bisect_right(self.order.base_sequences, self.done) :])

    def next_node(self) -> Step | None:
        """The first of :meth:`ahead` (asked for each AGV every step)."""
        base = self.order.base
        k = bisect_right(self.order.base_sequences, self.done)
        return base[k] if k < len(base) else None

    def reached(self, node: str) -> list:
        """The AGV stands on ``node``, the next base node: traversed; its actions, which now
        run in turn."""
        step = self.next_node()
        if step is None or step.id != node:
            raise ValueError(f"reached {node}, the order's next node is {step.id}")
        self.done, self.last_node = step.sequence, step.id
        return self.actions_at(step)

    def status(self, action_id: str) -> str:
        return self.actions[action_id][1]

    def set_action(self, action_id: str, status: str, result: str = "") -> None:
        entry = self.actions[action_id]
        entry[1], entry[2] = status, result

    def cancel(self, stop_at: str | None = None, running: str | None = None) -> None:
        """cancelOrder: every action not yet finished fails, but ``running``, which cannot
        be interrupted (the dwell) and ends as it ends; the order is dropped after the node
        the AGV stops at, ``stop_at`` (the first of the base ahead with that id; None: where
        it stands), its ids kept."""
        for aid, entry in self.actions.items():
            if entry[1] in (WAITING, RUNNING) and aid != running:
                entry[1], entry[2] = FAILED, "cancelled"
        o, last = self.order, self.done
        ahead = [n.sequence for n in self.ahead() if n.id == stop_at]
        if stop_at is not None and stop_at != self.last_node and ahead:
            last = ahead[0]
        self.take(Order(o.id, o.update_id, tuple(n for n in o.nodes if n.sequence <= last),
                        tuple(e for e in o.edges if e.sequence < last)))  # fmt: skip

    @property
    def busy(self) -> bool:
        """Nodes still to traverse or actions not over (figure 8, question 3)."""
        nodes = self.order.nodes  # (sorted by sequenceId)
        if nodes and nodes[-1].sequence > self.done:
            return True
        return any(e[1] in (WAITING, RUNNING) for e in self.actions.values())

    def node_states(self) -> tuple:
        return tuple((n.id, n.sequence, n.released) for n in self.order.nodes
                     if n.sequence > self.done)  # fmt: skip

    def edge_states(self) -> tuple:
        return tuple((e.id, e.sequence, e.released) for e in self.order.edges
                     if e.sequence > self.done)  # fmt: skip

    def action_states(self) -> tuple:
        return tuple((aid, kind, status, result)
                     for aid, (kind, status, result) in self.actions.items())  # fmt: skip
