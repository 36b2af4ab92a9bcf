<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.cropcloud.cropcloud</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>cropcloud</name>
  <summary>Measure plots, trees and plants in LiDAR maps of fields</summary>
  <description>
    <p>
      cropcloud opens assembled LiDAR maps of fields (LAS, LAZ, PCD, PLY, XYZ) for agronomists and plant breeders.
      It fits the ground, detects and edits the plot grid of a field trial, lets you click tree centres in an
      orchard, clusters single plants and measures percentile heights, crown widths and spacings.
    </p>
    <p>Features:</p>
    <ul>
      <li>Plot grids of row-crop trials with per-plot percentile heights, exported as CSV and GeoJSON</li>
      <li>Orchard trees: canopy height, crown diameter, tree and furrow spacing</li>
      <li>Single plants in pots, strips and rows: height, crown width, area and volume</li>
      <li>Original coordinates kept to the millimetre, CRS carried to every export</li>
      <li>Every edit undoable; projects recomputed headless by cropcloud-cli</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.cropcloud.cropcloud.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>Geography</category>
  </categories>
  <provides>
    <binary>cropcloud</binary>
    <binary>cropcloud-cli</binary>
    <mediatype>application/x-cropcloud-project</mediatype>
    <mediatype>application/vnd.las</mediatype>
    <mediatype>application/vnd.laszip</mediatype>
    <mediatype>application/x-pcl-pcd</mediatype>
    <mediatype>model/x-ply</mediatype>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-13"/>
  </releases>
</component>
