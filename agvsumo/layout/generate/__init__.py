"""Layout generators (``python -m agvsumo generate grid|warehouse|random|mesh``).

* :func:`grid_layout` -- a Manhattan grid of one-way aisles (the speed benchmark's), with
  pick, drop and park densities and the pick and drop locations on spurs if asked
  (:func:`spur_grid`);
* :func:`warehouse_layout` -- the shipped warehouse (report 6.1), or one of its shape with
  more or fewer aisles and sidings;
* :func:`loops_and_corridor` and :func:`random_layout` -- the traffic rules' test layouts
  (:mod:`agvsumo.layout.generate.random`);
* :func:`mesh_layout` -- a random street mesh: junctions joined by one-way and two-way
  streets, middle stations, branching dead-end trees at the border, two chargers
  (:mod:`agvsumo.layout.generate.mesh`).

Every generator returns a :class:`~agvsumo.layout.Layout` that passes validation; a bad
option is a ValueError that names it.
"""

from agvsumo.layout.generate.grid import grid_layout, spur_grid
from agvsumo.layout.generate.mesh import mesh_layout
from agvsumo.layout.generate.random import Chooser, loops_and_corridor, random_layout, rng_chooser
from agvsumo.layout.generate.warehouse import crossings, warehouse_layout

__all__ = [
    "Chooser",
    "crossings",
    "grid_layout",
    "loops_and_corridor",
    "mesh_layout",
    "random_layout",
    "rng_chooser",
    "spur_grid",
    "warehouse_layout",
]
