"""Tuning a controller's parameters (``python -m agvsumo tune``): :mod:`.space` what is
searched, :mod:`.study` the Optuna trials, :mod:`.check` the held-back check, the settings
file and the Pareto front."""
