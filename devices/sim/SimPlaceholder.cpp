// Replaced by the simulated suit sources.
