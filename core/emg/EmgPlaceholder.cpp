// Replaced by the EMG sources.
