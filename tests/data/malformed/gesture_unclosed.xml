<?xml version="1.0"?>
<gesture>
  <phase>
    <hand_tx>0</hand_tx>
</gesture>
