<?xml version="1.0" encoding="UTF-8"?>
<release-table>
  <skip from="A" to="B"/>
  <partial from="B" to="A" chains="thumb index" via="2"/>
</release-table>
