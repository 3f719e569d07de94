<?xml version="1.0" encoding="utf-8"?>
<rhubarbResult>
  <metadata>
    <soundFile>sentence.wav</soundFile>
    <duration>1.80</duration>
  </metadata>
  <mouthCues>
    <mouthCue start="0.00" end="0.20">X</mouthCue>
    <mouthCue start="0.20" end="0.30">A</mouthCue>
    <mouthCue start="0.30" end="0.45">D</mouthCue>
    <mouthCue start="0.45" end="0.55">A</mouthCue>
    <mouthCue start="0.55" end="0.65">X</mouthCue>
    <mouthCue start="0.65" end="0.75">A</mouthCue>
    <mouthCue start="0.75" end="0.90">C</mouthCue>
    <mouthCue start="0.90" end="1.00">B</mouthCue>
    <mouthCue start="1.00" end="1.10">A</mouthCue>
    <mouthCue start="1.10" end="1.25">D</mouthCue>
    <mouthCue start="1.25" end="1.35">C</mouthCue>
    <mouthCue start="1.35" end="1.45">A</mouthCue>
    <mouthCue start="1.45" end="1.60">D</mouthCue>
    <mouthCue start="1.60" end="1.70">A</mouthCue>
    <mouthCue start="1.70" end="1.80">X</mouthCue>
  </mouthCues>
</rhubarbResult>
