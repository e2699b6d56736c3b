# tests/devices
