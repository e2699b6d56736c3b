# tests/emg
