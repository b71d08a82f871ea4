"""The colours every picture of a run shares: the animation, the heatmap's legend and the
sumo-gui overlay (one palette, so that an activity looks the same everywhere)."""

from __future__ import annotations

import numpy as np
from matplotlib import colormaps

#: activity -> colour of the AGV's dot
COLOURS = {
    "idle": "#9e9e9e",
    "moving": "#424242",
    "to pick": "#1e88e5",
    "loaded": "#fb8c00",
    "dwelling": "#8e24aa",
    "waiting": "#e53935",
    "charging": "#43a047",  # (green: SUMO draws its charging stations yellow)
}


def ring_colours(priority: np.ndarray) -> np.ndarray:
    """A waiting transport's ring by its initial priority: light blue (1) to dark purple
    (10): no green, the charging AGV's colour, and no yellow, SUMO's charging stations'."""
    return colormaps["BuPu"](0.35 + 0.65 * (np.asarray(priority, float) - 1) / 9)
