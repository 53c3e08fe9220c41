<?xml version="1.0"?>
<!-- The reference manual's sample wheel-wear project (16.1.2): the 12-132 gondola on 18-100
     bogies (loaded) with GOST 10791-2011 wheels on R65 rails at 1:20, 1520 mm track, good (ERRI
     low) irregularities, three configurations: tangent, a 650 m and a 350 m
     curve, the outer rail of the curves worn (a synthetic worn R65: no measured one is at hand),
     Archard with k = 1.83e-13 m^3/J, both symmetries on, Kik-Piotrowski with the manual's
     parameters. The curves of the manual turn so that the left rail is outer: to the right here.
     One deviation from the manual: rigid rails instead of its inertial rails (model="inertial"
     works, but the light rail masses on the stiff contact cut the explicit integrator's step to
     about 0.2 ms, four times slower).
     Full setting: 10 iterations x 2000 wear steps x 10 km = 200,000 km. The quick setting (the
     default of railwear wheel-wear) runs one iteration of 6 steps of 500 km on the first
     40 m of each wear section: about a minute, the same model (steps of 500 km keep the
     largest depth of a step near 0.1 mm). The contact tables are rebuilt once the wheels have
     worn 20 um since their last build and carry the wear in between (table-tolerance, README). -->
<railwear-wheel-wear name="18-100 wheel wear (manual 16.1.2)">
  <vehicle file="../vehicles/freight-18-100.xml"/>
  <contact youngs-modulus="2.1e11 Pa" poisson-ratio="0.27" strip-width="5 mm" min-strips="20" elements="20"
           interpenetration-factor="0.55" damping-ratio="0.001 s"/>
  <configuration name="Tangent" length="820 m" wear-start="30 m" weight="0.8">
    <track rail-left="R65" rail-right="R65" gauge="1520 mm" gauge-depth="13 mm" inclination="1:20" friction="0.3"/>
    <irregularities spectrum="good" seed="1"/>
    <speed value="40 km/h" weight="0.294"/>
    <speed value="60 km/h" weight="0.54"/>
    <speed value="80 km/h" weight="0.166"/>
  </configuration>
  <configuration name="Curve R650" length="410 m" wear-start="60 m" weight="0.15">
    <track rail-left="R65-worn" rail-right="R65" gauge="1520 mm" gauge-depth="13 mm" inclination="1:20" friction="0.3"/>
    <curve L1="10 m" P11="50 m" S1="300 m" R1="-650 m" H1="0.1 m" R12="50 m" dY1="0 mm" smoothing="8 m"/>
    <irregularities spectrum="good" seed="2"/>
    <speed value="40 km/h" weight="0.294"/>
    <speed value="60 km/h" weight="0.54"/>
    <speed value="80 km/h" weight="0.166"/>
  </configuration>
  <configuration name="Curve R350" length="410 m" wear-start="60 m" weight="0.05">
    <track rail-left="R65-worn" rail-right="R65" gauge="1520 mm" gauge-depth="13 mm" inclination="1:20" friction="0.3"/>
    <curve L1="10 m" P11="50 m" S1="300 m" R1="-350 m" H1="0.1 m" R12="50 m" dY1="10 mm" smoothing="8 m"/>
    <irregularities spectrum="good" seed="3"/>
    <speed value="50 km/h" weight="1"/>
  </configuration>
  <wear iterations="10" steps="2000" mileage="10 km" interval="1 mm" symmetric-wheelsets="true"
        symmetric-wheels="true" interrupt-on-degeneration="false" table-tolerance="0.02 mm" model="archard">
    <parameter name="k-V" value="1.83e-13"/>
  </wear>
  <quick iterations="1" steps="6" mileage="500 km" wear-length="40 m" save-every="1"/>
  <finish parameter="Sd" below="25 mm"/>
  <finish parameter="qR" below="6.5 mm"/>
  <!-- Full setting: results every 100 steps (1000 km); the quick setting saves every step. -->
  <results save-every="100" wear-depth="true"/>
</railwear-wheel-wear>
