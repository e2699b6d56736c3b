// Replaced by the CAN codec and link sources.
