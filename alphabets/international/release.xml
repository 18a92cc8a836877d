<?xml version="1.0" encoding="UTF-8"?>
<!-- Pairs not listed play the release phase. -->
<release-table>
  <skip from="A" to="A"/>
  <partial from="A" to="B" chains="thumb index" via="1" at="0.5"/>
  <partial from="A" to="C" chains="thumb index" via="1" at="0.5"/>
  <partial from="A" to="D" chains="thumb index" via="1" at="0.5"/>
  <partial from="A" to="E" chains="thumb index" via="1" at="0.5"/>
  <partial from="A" to="F" chains="thumb index" via="1" at="0.5"/>
  <skip from="A" to="G"/>
  <partial from="A" to="H" chains="thumb" via="0.25" at="0.3"/>
  <partial from="A" to="I" chains="thumb index" via="1" at="0.5"/>
  <partial from="A" to="J" chains="thumb index" via="1" at="0.5"/>
  <skip from="A" to="K"/>
  <skip from="A" to="L"/>
  <partial from="A" to="M" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="A" to="N" chains="thumb index" via="1" at="0.5"/>
  <partial from="A" to="O" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="A" to="P" chains="thumb" via="0.75" at="0.5"/>
  <skip from="A" to="Q"/>
  <partial from="A" to="R" chains="thumb" via="0.25" at="0.3"/>
  <partial from="A" to="S" chains="thumb index middle" via="1" at="0.5"/>
  <skip from="A" to="T"/>
  <partial from="A" to="U" chains="thumb" via="0.25" at="0.3"/>
  <partial from="A" to="V" chains="thumb" via="0.25" at="0.3"/>
  <partial from="A" to="W" chains="thumb" via="0.5" at="0.3"/>
  <partial from="A" to="X" chains="thumb middle" via="1" at="0.5"/>
  <partial from="A" to="Y" chains="thumb index" via="1" at="0.5"/>
  <partial from="A" to="Z" chains="thumb" via="0.5" at="0.7" stagger="late"/>
  <partial from="B" to="A" chains="thumb" via="0.75" at="0.5"/>
  <skip from="B" to="B"/>
  <skip from="B" to="C"/>
  <skip from="B" to="D"/>
  <skip from="B" to="E"/>
  <skip from="B" to="F"/>
  <partial from="B" to="G" chains="thumb" via="0" at="0.7" stagger="early"/>
  <partial from="B" to="H" chains="thumb" via="0.5" at="0.7"/>
  <partial from="B" to="I" chains="thumb" via="0" at="0.5" stagger="early"/>
  <partial from="B" to="J" chains="thumb" via="0" at="0.5" stagger="early"/>
  <skip from="B" to="K"/>
  <partial from="B" to="L" chains="thumb" via="0" at="0.7" stagger="early"/>
  <skip from="B" to="M"/>
  <skip from="B" to="N"/>
  <skip from="B" to="O"/>
  <partial from="B" to="P" chains="thumb" via="0.5" at="0.5"/>
  <partial from="B" to="Q" chains="thumb" via="0" at="0.7" stagger="early"/>
  <partial from="B" to="R" chains="thumb" via="1" at="0.7"/>
  <partial from="B" to="S" chains="thumb" via="0.5" at="0.5" stagger="early"/>
  <skip from="B" to="T"/>
  <partial from="B" to="U" chains="thumb" via="0.5" at="0.7"/>
  <partial from="B" to="V" chains="thumb" via="0.5" at="0.7"/>
  <skip from="B" to="W"/>
  <skip from="B" to="X"/>
  <partial from="B" to="Y" chains="thumb" via="0" at="0.7" stagger="early"/>
  <partial from="B" to="Z" chains="thumb" via="0.5" at="0.5"/>
  <skip from="C" to="A"/>
  <skip from="C" to="B"/>
  <skip from="C" to="C"/>
  <skip from="C" to="D"/>
  <skip from="C" to="E"/>
  <skip from="C" to="F"/>
  <skip from="C" to="G"/>
  <skip from="C" to="H"/>
  <skip from="C" to="I"/>
  <skip from="C" to="J"/>
  <skip from="C" to="K"/>
  <skip from="C" to="L"/>
  <skip from="C" to="M"/>
  <skip from="C" to="N"/>
  <skip from="C" to="O"/>
  <skip from="C" to="P"/>
  <skip from="C" to="Q"/>
  <skip from="C" to="R"/>
  <skip from="C" to="S"/>
  <skip from="C" to="T"/>
  <skip from="C" to="U"/>
  <skip from="C" to="V"/>
  <skip from="C" to="W"/>
  <skip from="C" to="X"/>
  <skip from="C" to="Y"/>
  <skip from="C" to="Z"/>
  <partial from="D" to="A" chains="thumb middle ring" via="1" at="0.5"/>
  <skip from="D" to="B"/>
  <skip from="D" to="C"/>
  <skip from="D" to="D"/>
  <skip from="D" to="E"/>
  <skip from="D" to="F"/>
  <partial from="D" to="G" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="D" to="H" chains="thumb ring" via="1" at="0.5"/>
  <partial from="D" to="I" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="D" to="J" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="D" to="K" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="D" to="L" chains="thumb middle ring" via="1" at="0.5"/>
  <skip from="D" to="M"/>
  <skip from="D" to="N"/>
  <partial from="D" to="O" chains="thumb" via="0" at="0.3" stagger="late"/>
  <partial from="D" to="P" chains="thumb ring" via="1" at="0.5"/>
  <partial from="D" to="Q" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="D" to="R" chains="thumb index middle ring" via="1" at="0.5"/>
  <partial from="D" to="S" chains="thumb index middle ring" via="1" at="0.5"/>
  <partial from="D" to="T" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="D" to="U" chains="ring" via="0.5" at="0.3"/>
  <partial from="D" to="V" chains="ring" via="0.5" at="0.3"/>
  <skip from="D" to="W"/>
  <skip from="D" to="X"/>
  <partial from="D" to="Y" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="D" to="Z" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="E" to="A" chains="thumb" via="0.75" at="0.3"/>
  <partial from="E" to="B" chains="thumb ring pinky" via="1" at="0.5"/>
  <partial from="E" to="C" chains="thumb" via="0.25" at="0.3"/>
  <partial from="E" to="D" chains="thumb ring" via="1" at="0.5"/>
  <skip from="E" to="E"/>
  <partial from="E" to="F" chains="thumb ring" via="1" at="0.5"/>
  <partial from="E" to="G" chains="thumb" via="0.5" at="0.3" stagger="late"/>
  <partial from="E" to="H" chains="ring" via="0" at="0.5" stagger="late"/>
  <partial from="E" to="I" chains="thumb" via="1" at="0.5"/>
  <partial from="E" to="J" chains="thumb" via="1" at="0.5"/>
  <partial from="E" to="K" chains="thumb" via="0.5" at="0.3" stagger="late"/>
  <partial from="E" to="L" chains="thumb" via="0.5" at="0.3" stagger="late"/>
  <partial from="E" to="M" chains="thumb ring pinky" via="1" at="0.5"/>
  <partial from="E" to="N" chains="thumb ring pinky" via="1" at="0.5"/>
  <partial from="E" to="O" chains="thumb ring" via="1" at="0.5"/>
  <partial from="E" to="P" chains="thumb ring" via="1" at="0.5"/>
  <partial from="E" to="Q" chains="thumb index" via="1" at="0.5"/>
  <partial from="E" to="R" chains="thumb" via="0.5" at="0.3"/>
  <partial from="E" to="S" chains="thumb" via="0.25" at="0.3"/>
  <partial from="E" to="T" chains="thumb index middle ring" via="1" at="0.5"/>
  <partial from="E" to="U" chains="ring" via="0" at="0.5" stagger="late"/>
  <partial from="E" to="V" chains="ring" via="0" at="0.5" stagger="late"/>
  <partial from="E" to="W" chains="thumb ring" via="1" at="0.5"/>
  <partial from="E" to="X" chains="thumb ring" via="1" at="0.5"/>
  <partial from="E" to="Y" chains="thumb" via="1" at="0.5"/>
  <partial from="E" to="Z" chains="ring" via="0" at="0.5" stagger="late"/>
  <partial from="F" to="A" chains="thumb index" via="1" at="0.5"/>
  <skip from="F" to="B"/>
  <skip from="F" to="C"/>
  <skip from="F" to="D"/>
  <skip from="F" to="E"/>
  <skip from="F" to="F"/>
  <skip from="F" to="G"/>
  <skip from="F" to="H"/>
  <partial from="F" to="I" chains="thumb index" via="1" at="0.5"/>
  <partial from="F" to="J" chains="thumb index" via="1" at="0.5"/>
  <skip from="F" to="K"/>
  <skip from="F" to="L"/>
  <skip from="F" to="M"/>
  <skip from="F" to="N"/>
  <skip from="F" to="O"/>
  <partial from="F" to="P" chains="thumb" via="0.5" at="0.7" stagger="late"/>
  <partial from="F" to="Q" chains="index" via="0" at="0.7" stagger="early"/>
  <skip from="F" to="R"/>
  <partial from="F" to="S" chains="thumb index ring" via="1" at="0.5"/>
  <partial from="F" to="T" chains="thumb index" via="1" at="0.5"/>
  <skip from="F" to="U"/>
  <skip from="F" to="V"/>
  <skip from="F" to="W"/>
  <skip from="F" to="X"/>
  <partial from="F" to="Y" chains="thumb index" via="1" at="0.5"/>
  <partial from="F" to="Z" chains="thumb" via="0" at="0.7" stagger="early"/>
  <skip from="G" to="A"/>
  <partial from="G" to="B" chains="thumb" via="0.5" at="0.3" stagger="late"/>
  <skip from="G" to="C"/>
  <skip from="G" to="D"/>
  <partial from="G" to="E" chains="thumb middle" via="1" at="0.5"/>
  <skip from="G" to="F"/>
  <skip from="G" to="G"/>
  <skip from="G" to="H"/>
  <partial from="G" to="I" chains="thumb" via="1" at="0.7"/>
  <partial from="G" to="J" chains="thumb" via="1" at="0.7"/>
  <skip from="G" to="K"/>
  <skip from="G" to="L"/>
  <partial from="G" to="M" chains="thumb middle" via="1" at="0.5"/>
  <partial from="G" to="N" chains="thumb middle" via="1" at="0.5"/>
  <partial from="G" to="O" chains="thumb middle" via="1" at="0.5"/>
  <partial from="G" to="P" chains="thumb" via="0.5" at="0.7"/>
  <skip from="G" to="Q"/>
  <partial from="G" to="R" chains="index middle" via="1" at="0.5"/>
  <partial from="G" to="S" chains="thumb index middle" via="1" at="0.5"/>
  <skip from="G" to="T"/>
  <skip from="G" to="U"/>
  <skip from="G" to="V"/>
  <skip from="G" to="W"/>
  <partial from="G" to="X" chains="thumb middle" via="1" at="0.5"/>
  <skip from="G" to="Y"/>
  <partial from="G" to="Z" chains="thumb" via="0.5" at="0.7"/>
  <partial from="H" to="A" chains="thumb" via="0" at="0.7" stagger="early"/>
  <partial from="H" to="B" chains="thumb" via="0.75" at="0.3"/>
  <skip from="H" to="C"/>
  <skip from="H" to="D"/>
  <partial from="H" to="E" chains="thumb" via="0.5" at="0.5"/>
  <partial from="H" to="F" chains="thumb" via="0.25" at="0.3"/>
  <skip from="H" to="G"/>
  <skip from="H" to="H"/>
  <partial from="H" to="I" chains="thumb" via="0.75" at="0.3"/>
  <partial from="H" to="J" chains="thumb" via="0.75" at="0.3"/>
  <skip from="H" to="K"/>
  <skip from="H" to="L"/>
  <partial from="H" to="M" chains="thumb ring" via="1" at="0.5"/>
  <partial from="H" to="N" chains="thumb ring" via="1" at="0.5"/>
  <skip from="H" to="O"/>
  <skip from="H" to="P"/>
  <skip from="H" to="Q"/>
  <skip from="H" to="R"/>
  <skip from="H" to="S"/>
  <skip from="H" to="T"/>
  <skip from="H" to="U"/>
  <skip from="H" to="V"/>
  <skip from="H" to="W"/>
  <partial from="H" to="X" chains="thumb" via="0.5" at="0.5"/>
  <skip from="H" to="Y"/>
  <skip from="H" to="Z"/>
  <partial from="I" to="A" chains="thumb index" via="1" at="0.5"/>
  <partial from="I" to="B" chains="thumb middle" via="1" at="0.5"/>
  <skip from="I" to="C"/>
  <skip from="I" to="D"/>
  <partial from="I" to="E" chains="thumb" via="0.5" at="0.3" stagger="late"/>
  <partial from="I" to="F" chains="thumb index" via="1" at="0.5"/>
  <partial from="I" to="G" chains="thumb" via="0.25" at="0.7"/>
  <partial from="I" to="H" chains="thumb middle" via="0.75" at="0.5"/>
  <skip from="I" to="I"/>
  <skip from="I" to="J"/>
  <partial from="I" to="K" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="I" to="L" chains="thumb" via="0.5" at="0.7"/>
  <partial from="I" to="N" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="I" to="O" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="I" to="P" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="I" to="Q" chains="thumb index" via="1" at="0.5"/>
  <partial from="I" to="R" chains="thumb index" via="1" at="0.5"/>
  <partial from="I" to="S" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="I" to="T" chains="thumb index" via="1" at="0.5"/>
  <partial from="I" to="U" chains="thumb middle" via="0.25" at="0.5"/>
  <partial from="I" to="V" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="I" to="W" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="I" to="X" chains="thumb middle" via="1" at="0.5"/>
  <partial from="I" to="Y" chains="thumb index" via="1" at="0.5"/>
  <partial from="I" to="Z" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="J" to="A" chains="thumb index" via="1" at="0.5"/>
  <partial from="J" to="B" chains="thumb middle" via="1" at="0.5"/>
  <skip from="J" to="C"/>
  <skip from="J" to="D"/>
  <partial from="J" to="E" chains="thumb index ring" via="1" at="0.5"/>
  <partial from="J" to="F" chains="thumb index" via="0.25" at="0.3"/>
  <partial from="J" to="G" chains="index" via="0.25" at="0.3"/>
  <partial from="J" to="H" chains="thumb" via="0.5" at="0.3" stagger="late"/>
  <skip from="J" to="I"/>
  <skip from="J" to="J"/>
  <partial from="J" to="K" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="J" to="L" chains="thumb index" via="0.25" at="0.5"/>
  <partial from="J" to="M" chains="thumb index ring" via="1" at="0.5"/>
  <partial from="J" to="N" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="J" to="O" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="J" to="P" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="J" to="Q" chains="thumb index" via="1" at="0.5"/>
  <partial from="J" to="R" chains="thumb index" via="1" at="0.5"/>
  <partial from="J" to="S" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="J" to="T" chains="thumb index" via="1" at="0.5"/>
  <partial from="J" to="U" chains="thumb middle" via="0.25" at="0.5"/>
  <partial from="J" to="V" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="J" to="W" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="J" to="X" chains="thumb middle" via="1" at="0.5"/>
  <partial from="J" to="Y" chains="thumb index" via="1" at="0.5"/>
  <partial from="J" to="Z" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="K" to="A" chains="thumb" via="0.25" at="0.3"/>
  <partial from="K" to="B" chains="thumb" via="0.5" at="0.3" stagger="late"/>
  <skip from="K" to="C"/>
  <skip from="K" to="D"/>
  <partial from="K" to="E" chains="thumb" via="0.5" at="0.5" stagger="early"/>
  <skip from="K" to="F"/>
  <partial from="K" to="G" chains="thumb" via="1" at="0.5"/>
  <skip from="K" to="H"/>
  <partial from="K" to="I" chains="thumb" via="0.5" at="0.3"/>
  <partial from="K" to="J" chains="thumb" via="0.5" at="0.3"/>
  <skip from="K" to="K"/>
  <partial from="K" to="L" chains="middle" via="0.5" at="0.7"/>
  <partial from="K" to="M" chains="thumb ring" via="1" at="0.5"/>
  <partial from="K" to="N" chains="thumb ring" via="1" at="0.5"/>
  <skip from="K" to="O"/>
  <skip from="K" to="P"/>
  <partial from="K" to="Q" chains="thumb" via="0.5" at="0.3"/>
  <skip from="K" to="R"/>
  <skip from="K" to="S"/>
  <skip from="K" to="T"/>
  <skip from="K" to="U"/>
  <skip from="K" to="V"/>
  <skip from="K" to="W"/>
  <partial from="K" to="X" chains="thumb ring" via="0.25" at="0.7"/>
  <partial from="K" to="Y" chains="thumb" via="0" at="0.7" stagger="early"/>
  <skip from="K" to="Z"/>
  <skip from="L" to="A"/>
  <skip from="L" to="B"/>
  <skip from="L" to="C"/>
  <skip from="L" to="D"/>
  <partial from="L" to="E" chains="thumb" via="0" at="0.3" stagger="late"/>
  <skip from="L" to="F"/>
  <skip from="L" to="G"/>
  <skip from="L" to="H"/>
  <skip from="L" to="I"/>
  <skip from="L" to="J"/>
  <skip from="L" to="K"/>
  <skip from="L" to="L"/>
  <partial from="L" to="M" chains="thumb middle" via="1" at="0.5"/>
  <partial from="L" to="N" chains="middle" via="0.5" at="0.5"/>
  <partial from="L" to="O" chains="middle" via="0" at="0.7" stagger="early"/>
  <partial from="L" to="P" chains="thumb" via="0.25" at="0.7"/>
  <skip from="L" to="Q"/>
  <partial from="L" to="R" chains="index middle" via="0.5" at="0.3" stagger="early"/>
  <partial from="L" to="S" chains="thumb index middle" via="1" at="0.5"/>
  <skip from="L" to="T"/>
  <skip from="L" to="U"/>
  <skip from="L" to="V"/>
  <skip from="L" to="W"/>
  <partial from="L" to="X" chains="thumb" via="0" at="0.3" stagger="late"/>
  <skip from="L" to="Y"/>
  <skip from="L" to="Z"/>
  <skip from="M" to="B"/>
  <partial from="M" to="C" chains="thumb pinky" via="1" at="0.5"/>
  <partial from="M" to="D" chains="thumb middle pinky" via="1" at="0.5"/>
  <partial from="M" to="E" chains="thumb" via="0" at="0.3" stagger="late"/>
  <partial from="M" to="F" chains="thumb" via="0.5" at="0.3" stagger="late"/>
  <partial from="M" to="G" chains="thumb middle ring pinky" via="1" at="0.5"/>
  <partial from="M" to="H" chains="thumb ring pinky" via="1" at="0.5"/>
  <partial from="M" to="K" chains="thumb middle ring pinky" via="1" at="0.5"/>
  <partial from="M" to="L" chains="thumb middle ring pinky" via="1" at="0.5"/>
  <skip from="M" to="M"/>
  <skip from="M" to="N"/>
  <partial from="M" to="O" chains="thumb middle pinky" via="1" at="0.5"/>
  <partial from="M" to="P" chains="thumb ring pinky" via="1" at="0.5"/>
  <partial from="M" to="T" chains="thumb index middle pinky" via="1" at="0.5"/>
  <partial from="M" to="V" chains="thumb middle ring pinky" via="1" at="0.5"/>
  <partial from="M" to="W" chains="thumb pinky" via="1" at="0.5"/>
  <partial from="M" to="X" chains="thumb pinky" via="1" at="0.5"/>
  <partial from="M" to="Z" chains="thumb ring pinky" via="1" at="0.5"/>
  <partial from="N" to="A" chains="thumb index middle ring" via="1" at="0.5"/>
  <skip from="N" to="B"/>
  <partial from="N" to="C" chains="thumb ring" via="1" at="0.5"/>
  <partial from="N" to="D" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="N" to="E" chains="thumb" via="0" at="0.3" stagger="late"/>
  <partial from="N" to="F" chains="thumb index" via="1" at="0.5"/>
  <partial from="N" to="G" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="N" to="H" chains="thumb ring" via="1" at="0.5"/>
  <partial from="N" to="K" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="N" to="L" chains="thumb middle ring" via="1" at="0.5"/>
  <skip from="N" to="M"/>
  <skip from="N" to="N"/>
  <partial from="N" to="O" chains="thumb index ring" via="1" at="0.5"/>
  <partial from="N" to="P" chains="thumb ring" via="1" at="0.5"/>
  <partial from="N" to="Q" chains="thumb index middle ring" via="1" at="0.5"/>
  <partial from="N" to="R" chains="thumb ring" via="1" at="0.5"/>
  <partial from="N" to="S" chains="thumb index ring" via="1" at="0.5"/>
  <partial from="N" to="T" chains="thumb index" via="1" at="0.5"/>
  <partial from="N" to="U" chains="thumb ring" via="1" at="0.5"/>
  <partial from="N" to="V" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="N" to="W" chains="thumb" via="0.5" at="0.3"/>
  <partial from="N" to="X" chains="thumb" via="0.5" at="0.5"/>
  <partial from="N" to="Z" chains="thumb ring" via="1" at="0.5"/>
  <partial from="O" to="A" chains="thumb index middle" via="1" at="0.5"/>
  <skip from="O" to="B"/>
  <skip from="O" to="C"/>
  <skip from="O" to="D"/>
  <skip from="O" to="E"/>
  <skip from="O" to="F"/>
  <partial from="O" to="G" chains="middle" via="0" at="0.3" stagger="late"/>
  <skip from="O" to="H"/>
  <partial from="O" to="I" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="O" to="J" chains="thumb index middle" via="1" at="0.5"/>
  <skip from="O" to="K"/>
  <partial from="O" to="L" chains="middle" via="0" at="0.3" stagger="late"/>
  <skip from="O" to="M"/>
  <skip from="O" to="N"/>
  <skip from="O" to="O"/>
  <skip from="O" to="P"/>
  <partial from="O" to="Q" chains="thumb index middle" via="1" at="0.5"/>
  <skip from="O" to="R"/>
  <partial from="O" to="S" chains="thumb" via="0" at="0.7" stagger="early"/>
  <partial from="O" to="T" chains="thumb index" via="0.25" at="0.5"/>
  <skip from="O" to="U"/>
  <skip from="O" to="V"/>
  <skip from="O" to="W"/>
  <skip from="O" to="X"/>
  <partial from="O" to="Y" chains="thumb index middle" via="1" at="0.5"/>
  <skip from="O" to="Z"/>
  <partial from="P" to="A" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="P" to="B" chains="thumb" via="0.5" at="0.3"/>
  <skip from="P" to="C"/>
  <partial from="P" to="D" chains="thumb" via="0" at="0.7" stagger="early"/>
  <partial from="P" to="E" chains="thumb" via="0.5" at="0.5" stagger="early"/>
  <skip from="P" to="F"/>
  <partial from="P" to="G" chains="thumb middle" via="1" at="0.5"/>
  <skip from="P" to="H"/>
  <partial from="P" to="I" chains="thumb middle" via="1" at="0.5"/>
  <partial from="P" to="J" chains="thumb middle" via="1" at="0.5"/>
  <partial from="P" to="K" chains="thumb" via="0.25" at="0.3"/>
  <partial from="P" to="L" chains="thumb middle" via="1" at="0.5"/>
  <partial from="P" to="M" chains="thumb ring" via="1" at="0.5"/>
  <partial from="P" to="N" chains="thumb ring" via="1" at="0.5"/>
  <partial from="P" to="O" chains="middle" via="0.25" at="0.3"/>
  <skip from="P" to="P"/>
  <partial from="P" to="Q" chains="thumb middle" via="1" at="0.5"/>
  <skip from="P" to="R"/>
  <skip from="P" to="S"/>
  <partial from="P" to="T" chains="middle" via="0.25" at="0.3"/>
  <skip from="P" to="U"/>
  <skip from="P" to="V"/>
  <skip from="P" to="W"/>
  <partial from="P" to="X" chains="thumb" via="0.25" at="0.3"/>
  <partial from="P" to="Y" chains="thumb index middle" via="1" at="0.5"/>
  <skip from="P" to="Z"/>
  <skip from="Q" to="A"/>
  <partial from="Q" to="B" chains="thumb" via="0.25" at="0.3"/>
  <skip from="Q" to="C"/>
  <skip from="Q" to="D"/>
  <skip from="Q" to="E"/>
  <skip from="Q" to="F"/>
  <skip from="Q" to="G"/>
  <skip from="Q" to="H"/>
  <partial from="Q" to="I" chains="thumb" via="0" at="0.7" stagger="late"/>
  <partial from="Q" to="J" chains="thumb" via="0" at="0.7" stagger="late"/>
  <skip from="Q" to="K"/>
  <skip from="Q" to="L"/>
  <partial from="Q" to="M" chains="thumb" via="0" at="0.3" stagger="late"/>
  <partial from="Q" to="N" chains="thumb" via="0" at="0.3" stagger="late"/>
  <partial from="Q" to="O" chains="middle" via="0.25" at="0.7"/>
  <partial from="Q" to="P" chains="thumb" via="0.25" at="0.7"/>
  <skip from="Q" to="Q"/>
  <skip from="Q" to="R"/>
  <partial from="Q" to="S" chains="thumb index middle" via="1" at="0.5"/>
  <skip from="Q" to="T"/>
  <skip from="Q" to="U"/>
  <skip from="Q" to="V"/>
  <skip from="Q" to="W"/>
  <partial from="Q" to="X" chains="thumb" via="0" at="0.3" stagger="late"/>
  <skip from="Q" to="Y"/>
  <skip from="Q" to="Z"/>
  <partial from="R" to="A" chains="index middle" via="0.5" at="0.7"/>
  <partial from="R" to="B" chains="thumb" via="0.75" at="0.3"/>
  <skip from="R" to="C"/>
  <partial from="R" to="D" chains="index middle" via="1" at="0.5"/>
  <partial from="R" to="E" chains="thumb ring" via="1" at="0.5"/>
  <partial from="R" to="F" chains="thumb" via="0.5" at="0.3"/>
  <partial from="R" to="G" chains="thumb middle" via="1" at="0.5"/>
  <skip from="R" to="H"/>
  <partial from="R" to="I" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="R" to="J" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="R" to="K" chains="index middle" via="1" at="0.5"/>
  <partial from="R" to="L" chains="thumb middle" via="1" at="0.5"/>
  <partial from="R" to="M" chains="thumb ring" via="1" at="0.5"/>
  <partial from="R" to="N" chains="thumb index middle ring" via="1" at="0.5"/>
  <skip from="R" to="O"/>
  <partial from="R" to="P" chains="index" via="0" at="0.3" stagger="early"/>
  <partial from="R" to="Q" chains="index middle" via="1" at="0.5"/>
  <skip from="R" to="R"/>
  <partial from="R" to="S" chains="thumb" via="0" at="0.5" stagger="early"/>
  <skip from="R" to="T"/>
  <partial from="R" to="U" chains="index" via="0" at="0.3" stagger="late"/>
  <skip from="R" to="V"/>
  <skip from="R" to="W"/>
  <partial from="R" to="X" chains="thumb index middle ring" via="1" at="0.5"/>
  <partial from="R" to="Y" chains="thumb" via="0" at="0.7" stagger="early"/>
  <partial from="R" to="Z" chains="index middle" via="1" at="0.5"/>
  <partial from="S" to="A" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="S" to="B" chains="thumb index middle ring" via="1" at="0.5"/>
  <partial from="S" to="C" chains="thumb middle" via="0.5" at="0.5" stagger="late"/>
  <partial from="S" to="D" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="S" to="E" chains="thumb index middle ring" via="1" at="0.5"/>
  <partial from="S" to="F" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="S" to="G" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="S" to="H" chains="thumb" via="0" at="0.5" stagger="late"/>
  <partial from="S" to="I" chains="thumb middle" via="1" at="0.5"/>
  <partial from="S" to="J" chains="thumb middle" via="1" at="0.5"/>
  <partial from="S" to="K" chains="thumb" via="0" at="0.5" stagger="late"/>
  <partial from="S" to="L" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="S" to="M" chains="thumb index middle ring" via="1" at="0.5"/>
  <partial from="S" to="N" chains="thumb index middle ring" via="1" at="0.5"/>
  <partial from="S" to="O" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="S" to="P" chains="index" via="0.25" at="0.3"/>
  <partial from="S" to="Q" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="S" to="R" chains="thumb" via="0" at="0.5" stagger="late"/>
  <skip from="S" to="S"/>
  <partial from="S" to="T" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="S" to="U" chains="thumb" via="0" at="0.5" stagger="late"/>
  <partial from="S" to="V" chains="thumb" via="0" at="0.5" stagger="late"/>
  <partial from="S" to="W" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="S" to="X" chains="thumb index middle ring" via="1" at="0.5"/>
  <partial from="S" to="Y" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="S" to="Z" chains="thumb index middle" via="1" at="0.5"/>
  <skip from="T" to="A"/>
  <partial from="T" to="C" chains="thumb" via="0.5" at="0.5"/>
  <partial from="T" to="D" chains="thumb index" via="1" at="0.5"/>
  <partial from="T" to="E" chains="thumb middle" via="1" at="0.5"/>
  <partial from="T" to="F" chains="thumb index" via="1" at="0.5"/>
  <partial from="T" to="G" chains="thumb index" via="1" at="0.5"/>
  <partial from="T" to="H" chains="thumb index" via="1" at="0.5"/>
  <partial from="T" to="I" chains="thumb" via="0.5" at="0.7" stagger="late"/>
  <partial from="T" to="J" chains="thumb" via="0.5" at="0.7" stagger="late"/>
  <partial from="T" to="K" chains="thumb" via="0.75" at="0.3"/>
  <partial from="T" to="L" chains="thumb index" via="1" at="0.5"/>
  <partial from="T" to="M" chains="thumb middle" via="1" at="0.5"/>
  <partial from="T" to="N" chains="thumb middle" via="1" at="0.5"/>
  <partial from="T" to="O" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="T" to="P" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="T" to="Q" chains="thumb" via="0.25" at="0.3"/>
  <partial from="T" to="R" chains="thumb index" via="1" at="0.5"/>
  <partial from="T" to="S" chains="thumb index middle" via="1" at="0.5"/>
  <skip from="T" to="T"/>
  <partial from="T" to="U" chains="thumb index" via="1" at="0.5"/>
  <partial from="T" to="V" chains="thumb index" via="1" at="0.5"/>
  <partial from="T" to="W" chains="thumb index" via="1" at="0.5"/>
  <partial from="T" to="X" chains="thumb" via="1" at="0.5"/>
  <skip from="T" to="Y"/>
  <partial from="T" to="Z" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="U" to="A" chains="thumb" via="0" at="0.7" stagger="early"/>
  <partial from="U" to="B" chains="thumb" via="0.75" at="0.3"/>
  <skip from="U" to="C"/>
  <skip from="U" to="D"/>
  <partial from="U" to="E" chains="thumb ring" via="1" at="0.5"/>
  <partial from="U" to="F" chains="thumb" via="0.25" at="0.3"/>
  <skip from="U" to="G"/>
  <skip from="U" to="H"/>
  <partial from="U" to="I" chains="thumb" via="0.75" at="0.3"/>
  <partial from="U" to="J" chains="thumb" via="0.75" at="0.3"/>
  <skip from="U" to="K"/>
  <skip from="U" to="L"/>
  <partial from="U" to="M" chains="thumb ring" via="1" at="0.5"/>
  <partial from="U" to="N" chains="thumb ring" via="1" at="0.5"/>
  <skip from="U" to="O"/>
  <skip from="U" to="P"/>
  <skip from="U" to="Q"/>
  <skip from="U" to="R"/>
  <skip from="U" to="S"/>
  <skip from="U" to="T"/>
  <skip from="U" to="U"/>
  <skip from="U" to="V"/>
  <skip from="U" to="W"/>
  <partial from="U" to="X" chains="thumb" via="0.5" at="0.5"/>
  <skip from="U" to="Y"/>
  <skip from="U" to="Z"/>
  <partial from="V" to="A" chains="thumb" via="0" at="0.7" stagger="early"/>
  <partial from="V" to="B" chains="thumb" via="0.75" at="0.3"/>
  <skip from="V" to="C"/>
  <skip from="V" to="D"/>
  <partial from="V" to="E" chains="thumb ring" via="1" at="0.5"/>
  <partial from="V" to="F" chains="thumb" via="0.25" at="0.3"/>
  <skip from="V" to="G"/>
  <skip from="V" to="H"/>
  <partial from="V" to="I" chains="thumb" via="0.75" at="0.3"/>
  <partial from="V" to="J" chains="thumb" via="0.75" at="0.3"/>
  <skip from="V" to="K"/>
  <skip from="V" to="L"/>
  <partial from="V" to="M" chains="thumb ring" via="1" at="0.5"/>
  <partial from="V" to="N" chains="thumb ring" via="1" at="0.5"/>
  <skip from="V" to="O"/>
  <skip from="V" to="P"/>
  <skip from="V" to="Q"/>
  <skip from="V" to="R"/>
  <partial from="V" to="S" chains="thumb" via="0" at="0.5" stagger="early"/>
  <skip from="V" to="T"/>
  <skip from="V" to="U"/>
  <skip from="V" to="V"/>
  <skip from="V" to="W"/>
  <partial from="V" to="X" chains="thumb" via="0.5" at="0.5"/>
  <skip from="V" to="Y"/>
  <skip from="V" to="Z"/>
  <partial from="W" to="A" chains="thumb" via="1" at="0.7"/>
  <partial from="W" to="B" chains="thumb pinky" via="1" at="0.5"/>
  <skip from="W" to="C"/>
  <skip from="W" to="D"/>
  <partial from="W" to="E" chains="thumb pinky" via="1" at="0.5"/>
  <skip from="W" to="F"/>
  <partial from="W" to="G" chains="thumb" via="0" at="0.7" stagger="early"/>
  <partial from="W" to="H" chains="thumb" via="1" at="0.7"/>
  <partial from="W" to="I" chains="thumb" via="0" at="0.5" stagger="early"/>
  <partial from="W" to="J" chains="thumb" via="0" at="0.5" stagger="early"/>
  <skip from="W" to="K"/>
  <partial from="W" to="L" chains="thumb" via="1" at="0.7"/>
  <partial from="W" to="M" chains="thumb pinky" via="1" at="0.5"/>
  <partial from="W" to="N" chains="thumb" via="0.5" at="0.5" stagger="early"/>
  <skip from="W" to="O"/>
  <partial from="W" to="P" chains="thumb" via="0.5" at="0.7" stagger="early"/>
  <partial from="W" to="Q" chains="thumb" via="0" at="0.7" stagger="early"/>
  <partial from="W" to="R" chains="thumb" via="0" at="0.7" stagger="early"/>
  <partial from="W" to="S" chains="thumb index" via="1" at="0.5"/>
  <skip from="W" to="T"/>
  <partial from="W" to="U" chains="thumb" via="0.25" at="0.7"/>
  <partial from="W" to="V" chains="thumb" via="0.25" at="0.7"/>
  <skip from="W" to="W"/>
  <skip from="W" to="X"/>
  <partial from="W" to="Y" chains="thumb" via="0.5" at="0.3"/>
  <partial from="W" to="Z" chains="thumb" via="0" at="0.5" stagger="early"/>
  <partial from="X" to="A" chains="thumb index middle ring" via="1" at="0.5"/>
  <partial from="X" to="B" chains="thumb" via="0.75" at="0.5"/>
  <partial from="X" to="C" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="X" to="D" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="X" to="E" chains="thumb middle ring pinky" via="1" at="0.5"/>
  <skip from="X" to="F"/>
  <partial from="X" to="G" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="X" to="H" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="X" to="I" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="X" to="J" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="X" to="K" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="X" to="L" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="X" to="M" chains="thumb middle ring pinky" via="1" at="0.5"/>
  <partial from="X" to="N" chains="thumb middle ring pinky" via="1" at="0.5"/>
  <partial from="X" to="O" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="X" to="P" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="X" to="Q" chains="thumb index middle ring" via="1" at="0.5"/>
  <partial from="X" to="R" chains="thumb index middle ring" via="1" at="0.5"/>
  <partial from="X" to="S" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="X" to="T" chains="thumb index middle ring" via="1" at="0.5"/>
  <partial from="X" to="U" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="X" to="V" chains="thumb middle ring" via="1" at="0.5"/>
  <skip from="X" to="W"/>
  <skip from="X" to="X"/>
  <partial from="X" to="Z" chains="thumb middle ring" via="1" at="0.5"/>
  <skip from="Y" to="A"/>
  <partial from="Y" to="B" chains="thumb" via="1" at="0.3"/>
  <skip from="Y" to="C"/>
  <skip from="Y" to="D"/>
  <partial from="Y" to="E" chains="thumb" via="0" at="0.3" stagger="late"/>
  <partial from="Y" to="F" chains="thumb index" via="1" at="0.5"/>
  <skip from="Y" to="G"/>
  <skip from="Y" to="H"/>
  <skip from="Y" to="I"/>
  <skip from="Y" to="J"/>
  <skip from="Y" to="K"/>
  <skip from="Y" to="L"/>
  <partial from="Y" to="M" chains="thumb index" via="1" at="0.5"/>
  <partial from="Y" to="N" chains="thumb index" via="1" at="0.5"/>
  <partial from="Y" to="O" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="Y" to="P" chains="thumb" via="0.25" at="0.7"/>
  <partial from="Y" to="Q" chains="thumb" via="0" at="0.7" stagger="late"/>
  <skip from="Y" to="R"/>
  <partial from="Y" to="S" chains="thumb index middle" via="1" at="0.5"/>
  <skip from="Y" to="T"/>
  <skip from="Y" to="U"/>
  <skip from="Y" to="V"/>
  <skip from="Y" to="W"/>
  <partial from="Y" to="X" chains="thumb" via="0" at="0.3" stagger="late"/>
  <skip from="Y" to="Y"/>
  <skip from="Y" to="Z"/>
  <partial from="Z" to="A" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="Z" to="B" chains="thumb ring" via="1" at="0.5"/>
  <partial from="Z" to="C" chains="middle" via="0.25" at="0.3"/>
  <partial from="Z" to="D" chains="thumb middle" via="1" at="0.5"/>
  <partial from="Z" to="E" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="Z" to="F" chains="thumb" via="0" at="0.5" stagger="early"/>
  <partial from="Z" to="G" chains="thumb middle" via="1" at="0.5"/>
  <skip from="Z" to="H"/>
  <partial from="Z" to="I" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="Z" to="J" chains="thumb index middle" via="1" at="0.5"/>
  <partial from="Z" to="K" chains="thumb" via="0" at="0.3" stagger="late"/>
  <partial from="Z" to="L" chains="thumb middle" via="1" at="0.5"/>
  <partial from="Z" to="M" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="Z" to="N" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="Z" to="O" chains="middle" via="0" at="0.5" stagger="early"/>
  <skip from="Z" to="P"/>
  <partial from="Z" to="Q" chains="thumb middle" via="1" at="0.5"/>
  <partial from="Z" to="R" chains="index" via="0" at="0.5" stagger="late"/>
  <skip from="Z" to="S"/>
  <partial from="Z" to="T" chains="middle" via="0.5" at="0.3" stagger="late"/>
  <skip from="Z" to="U"/>
  <skip from="Z" to="V"/>
  <partial from="Z" to="W" chains="thumb" via="0.25" at="0.3"/>
  <partial from="Z" to="X" chains="thumb middle ring" via="1" at="0.5"/>
  <partial from="Z" to="Y" chains="thumb middle" via="1" at="0.5"/>
  <skip from="Z" to="Z"/>
</release-table>
