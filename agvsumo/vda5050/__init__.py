"""VDA 5050: simulated AGVs a master control drives (issue 18)."""
