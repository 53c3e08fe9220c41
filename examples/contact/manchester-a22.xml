<?xml version="1.0"?>
<!-- Manchester contact benchmark, case A-2.2 (Shackleton & Iwnicki, VSD 46 (2008) 129-149), as
     CONTACT computes it (examples/mbench_a22_left.inp, _right.inp): S1002 on UIC60 canted 1:40,
     gauge 1435 mm at 14 mm, flange backs 1360 mm apart, nominal radius 460 mm, G = 82 GPa,
     nu = 0.28, mu = 0.3, 10 kN per wheel, 2 m/s. The inputs of each position (lateral
     displacement, yaw 2.4 mrad per mm, prescribed roll, pitch rate) are those CONTACT uses.
     CONTACT conventions: y to the right, yaw about z down, pitch about y to the right.
     The benchmark profiles are CONTACT's (Apache-2.0); profile-dir points at the shared copy and
     the command's profile-dir option points elsewhere. The generated profiles stand in with
     wheel="S1002" rail="60E1" and <track inclination="1:40"/>. -->
<railwear-contact>
  <profiles profile-dir="../../../shared/data/contact-profiles"
            wheel="MBench_S1002_v3.prw" rail="MBench_UIC60_v3.prr" flange-back-mm="-70"/>
  <track gauge-mm="1435" gauge-depth-mm="14" inclination="0"/>
  <wheelset back-to-back-mm="1360" nominal-radius-mm="460" datum-mm="70"/>
  <material shear-modulus-GPa="82" poisson-ratio="0.28"/>
  <friction head="0.3" gauge-side="0.3"/>
  <!-- Kik-Piotrowski with Hertz-calibrated interpenetration, CONTACT's blended FASTSIM
       flexibilities and its march start compare with CONTACT's KPEC + FASTSIM rows;
       interpenetration="constant" (the reference manual's model, epsilon = 0.55) widens the
       slender flange patches. -->
  <model normal="kik-piotrowski" interpenetration="hertz-calibrated" flexibility="contact-blend"
         march-start="whole-first-element"
         strip-width-mm="5" min-strips="20" elements="20" interpenetration-factor="0.55"/>
  <case id="1" side="both" y-mm="0.0" yaw-rad="0.0" roll-rad="0.0" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.3481181"/>
  <case id="2" side="both" y-mm="0.5" yaw-rad="0.0012" roll-rad="-2.304e-05" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.3474134"/>
  <case id="3" side="both" y-mm="1.0" yaw-rad="0.0024" roll-rad="-5.049e-05" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.3465752"/>
  <case id="4" side="both" y-mm="1.5" yaw-rad="0.0036" roll-rad="-8.103e-05" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.346244"/>
  <case id="5" side="both" y-mm="2.0" yaw-rad="0.0048" roll-rad="-0.0001128" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.3459197"/>
  <case id="6" side="both" y-mm="2.5" yaw-rad="0.006" roll-rad="-0.0001457" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.3455627"/>
  <case id="7" side="both" y-mm="3.0" yaw-rad="0.0072" roll-rad="-0.0001803" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.3451503"/>
  <case id="8" side="both" y-mm="3.5" yaw-rad="0.0084" roll-rad="-0.0002168" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.3446688"/>
  <case id="9" side="both" y-mm="4.0" yaw-rad="0.0096" roll-rad="-0.0002557" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.344093"/>
  <case id="10" side="both" y-mm="4.5" yaw-rad="0.0108" roll-rad="-0.0002977" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.3433715"/>
  <case id="11" side="both" y-mm="5.0" yaw-rad="0.012" roll-rad="-0.0003554" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.3353637"/>
  <case id="12" side="both" y-mm="5.5" yaw-rad="0.0132" roll-rad="-0.0004777" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.3318864"/>
  <case id="13" side="both" y-mm="6.0" yaw-rad="0.0144" roll-rad="-0.0006272" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.3293718"/>
  <case id="14" side="both" y-mm="6.5" yaw-rad="0.0156" roll-rad="-0.004376" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.2748834"/>
  <case id="15" side="both" y-mm="7.0" yaw-rad="0.0168" roll-rad="-0.006393" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.2635629"/>
  <case id="16" side="both" y-mm="7.5" yaw-rad="0.018" roll-rad="-0.007642" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.2575747"/>
  <case id="17" side="both" y-mm="8.0" yaw-rad="0.0192" roll-rad="-0.008606" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.2534857"/>
  <case id="18" side="both" y-mm="8.5" yaw-rad="0.0204" roll-rad="-0.009408" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.2503245"/>
  <case id="19" side="both" y-mm="9.0" yaw-rad="0.0216" roll-rad="-0.0101" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.2477561"/>
  <case id="20" side="both" y-mm="9.5" yaw-rad="0.0228" roll-rad="-0.01071" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.2455665"/>
  <case id="21" side="both" y-mm="10.0" yaw-rad="0.024" roll-rad="-0.01126" fz-N="10000" vx-mm-s="2000.0" pitch-rate-rad-s="-4.2436375"/>
</railwear-contact>
