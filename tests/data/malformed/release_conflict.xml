<?xml version="1.0"?>
<release-table>
  <skip from="A" to="B"/>
  <release from="A" to="B"/>
</release-table>
