<?xml version="1.0" encoding="utf-8"?>
<rhubarbResult>
  <mouthCues>
    <mouthCue start="0.00" end="0.10">X</mouthCue>
    <mouthCue start="0.20" end="0.30">B</mouthCue>
  </mouthCues>
</rhubarbResult>
