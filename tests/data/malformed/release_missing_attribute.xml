<?xml version="1.0"?>
<release-table>
  <skip from="A" to="B"/>
  <skip from="B"/>
</release-table>
