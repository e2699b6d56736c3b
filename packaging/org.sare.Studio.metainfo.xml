<?xml version="1.0" encoding="UTF-8"?>
<!-- Copyright 2026 SARE Studio developers -->
<component type="desktop-application">
  <id>org.sare.Studio</id>
  <name>SARE Studio</name>
  <summary>Operate the SARE soft spine-assist exosuit and analyse EMG trials</summary>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <developer_name>SARE Studio developers</developer_name>
  <update_contact>sare-studio@example.org</update_contact>
  <launchable type="desktop-id">sare-studio.desktop</launchable>
  <icon type="stock">sare-studio</icon>
  <url type="homepage">https://sare-studio.example.org/</url>
  <url type="bugtracker">https://sare-studio.example.org/issues</url>
  <description>
    <p>
      SARE Studio is the desktop and command-line software for the SARE soft spine-assist
      exosuit, a textile suit whose hydraulic artificial muscles help the lumbar erector spinae
      during stoop lifting and whose soft knitting sensor reports the spine's strain.
    </p>
    <p>It is for:</p>
    <ul>
      <li>operators fitting the suit to a worker: connect over CAN, check both nodes, capture
        the upright baseline and full flexion, calibrate the sensor and tune the thresholds;</li>
      <li>clinicians running lifting trials in four scenarios while every signal is recorded
        to EDF+;</li>
      <li>analysts turning EMG recordings (LabChart text, EDF/EDF+, CSV) into efficiency
        reports;</li>
      <li>CI and batch users, who run all of it headless with a simulated suit that speaks the
        same CAN frames.</li>
    </ul>
    <p>
      The assist controller runs with latching safety limits and an emergency stop on the Esc
      key anywhere in the application.
    </p>
  </description>
  <categories>
    <category>Science</category>
    <category>MedicalSoftware</category>
    <category>Engineering</category>
  </categories>
  <keywords>
    <keyword>exosuit</keyword>
    <keyword>exoskeleton</keyword>
    <keyword>EMG</keyword>
    <keyword>CAN</keyword>
  </keywords>
  <screenshots>
    <screenshot type="default">
      <caption>The live view: sensor pressure, strain, flexion and stroke, with the suit panel</caption>
      <image type="source" width="1280" height="800">https://sare-studio.example.org/screenshots/live.png</image>
    </screenshot>
    <screenshot>
      <caption>The start screen, where the operator chooses the suit connection</caption>
      <image type="source" width="1280" height="800">https://sare-studio.example.org/screenshots/start.png</image>
    </screenshot>
  </screenshots>
  <provides>
    <binary>sare-studio</binary>
    <binary>sare</binary>
  </provides>
  <requires>
    <display_length compare="ge">768</display_length>
  </requires>
  <supports>
    <control>pointing</control>
    <control>keyboard</control>
  </supports>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-15">
      <description>
        <p>First release.</p>
        <ul>
          <li>Models of the MSAM actuator, the SKS sensor and lifting biomechanics from the paper.</li>
          <li>The suit's CAN protocol with counters and CRC-8, and a simulated suit on the same frames.</li>
          <li>The assist controller with a latching safety monitor, and EDF+ recording with crash recovery.</li>
          <li>EMG import (LabChart, EDF/EDF+, CSV), SciPy-compatible filtering, iEMG, lifts and efficiency.</li>
          <li>A live view with arm, disarm, acknowledge and emergency stop; the sare command line.</li>
        </ul>
      </description>
    </release>
  </releases>
</component>
