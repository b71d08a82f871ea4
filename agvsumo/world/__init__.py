"""What a run is about, without SUMO: transports and their demand, battery rules, what
controllers see (the view) and what they decide, and the run's event record."""
