<?xml version="1.0"?>
<release-table>
  <keep from="A" to="B"/>
</release-table>
