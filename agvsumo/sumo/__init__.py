"""The doors to SUMO: the driver (one libsumo handle per process), the conversion of a
layout into a SUMO network and scenario files, SUMO configurations drawn in netedit, SUMO's
own outputs, the display check for sumo-gui, and the taxi peer (SUMO's own dispatcher)."""
