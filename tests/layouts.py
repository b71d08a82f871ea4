"""Small layouts the tests of several packages build."""

from agvsumo.layout import parse_layout


def ring(name, n, step=8.0, extra="", types=None, bidi=()):
    """A one-way ring r0 -> r1 -> ... -> r(n-1) -> r0 (``bidi``: the k-th segment two-way);
    r(n-1) is a pick and drop station unless ``types`` says otherwise."""
    types = {f"r{n - 1}": 'type="pick drop"', **(types or {})}
    st = "".join(f'<station id="r{k}" x="{k * step}" y="{0 if k < n / 2 else 8}" '
                 f'{types.get(f"r{k}", "")}/>' for k in range(n))  # fmt: skip
    segs = "".join(
        f'<segment from="r{k}" to="r{(k + 1) % n}"'
        + (' bidirectional="true"' if k in bidi else "")
        + "/>"
        for k in range(n)
    )
    return parse_layout(f'<layout name="{name}">{st}{segs}{extra}</layout>')
