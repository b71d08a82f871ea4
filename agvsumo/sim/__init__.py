"""One run: the loop that steps SUMO, the fleet and the controller (:mod:`.loop`), its
measures (:mod:`.metrics`), warm-up, positions track, the sumo-gui overlay and the files a
run writes."""
