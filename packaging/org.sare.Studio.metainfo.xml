<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.sare.Studio</id>
  <name>SARE Studio</name>
  <summary>Operate the SARE soft spine-assist exosuit and analyse EMG trials</summary>
  <metadata_license>CC0-1.0</metadata_license>
  <launchable type="desktop-id">sare-studio.desktop</launchable>
  <description>
    <p>Connects to the suit's soft knitting sensor and hydraulic actuator over CAN, runs the assist
    controller with its safety limits, fits the suit to a worker, runs the four lifting scenarios and
    computes EMG efficiency reports.</p>
  </description>
</component>
