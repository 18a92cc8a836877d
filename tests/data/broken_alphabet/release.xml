<?xml version="1.0" encoding="UTF-8"?>
<release-table>
  <skip from="A" to="L"/>
  <skip from="A" to="Q"/>
</release-table>
