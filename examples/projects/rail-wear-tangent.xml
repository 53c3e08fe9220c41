<?xml version="1.0"?>
<!-- The reference manual's sample rail-wear project (16.2.2): R65 rails (GOST R 51685-2013) at
     1:20 on a tangent 1520 mm track with bad irregularities, under two
     families: the 12-132 gondola on 18-100 bogies (weight 0.9; loaded/empty, 40/60/80 km/h,
     two friction states, new and worn wheels) and the AC4-type railcar (weight 0.1; speeds,
     friction). Archard 1.6e-13 m^3/J, wear section 50-850 m, 100 iterations of 1 Mt.
     Deviations from the manual, where data are not at hand:
     - empty wagon: the manual's 14.5 t body with the inertia, height and wedge friction of
       ../vehicles/freight-18-100-empty.xml (ASSUMED there);
     - worn wheel: RailWear's own 18-100 evolution after 18,000 km
       (../vehicles/profiles/gost10791-worn-18000km.prf) for the manual's 100,000 km profile;
     - bad irregularities: the ERRI B176 high spectrum for the manual's uic_bad_1000m.tig;
     - rigid rails instead of the manual's inertial rails, and a contact damping ratio of
       0.001 s instead of its 0.01 s: our explicit integrator needs 6x and over 7x the time
       with them (quick iteration: 61 s as here, 355 s with inertial rails, over 400 s with
       0.01 s damping), and the 18-100 on our inertial rails shows flange impacts of Y/Q 1.7
       and 14 mm of lateral motion on good tangent track at 80 km/h (rigid: 0.32, 6.6 mm):
       the contact table carries a rail's own roll only to first order (with rails that hardly
       roll, Y/Q 0.26). model="inertial" and damping-ratio="0.01 s" run when wanted, for
       --full only with <quick track-model="rigid" damping-ratio="0.001 s">.
     `railwear rail-wear rail-wear-tangent.xml --dry-run` lists the 30 numerical experiments. -->
<railwear-rail-wear name="R65 tangent rail wear (manual 16.2.2)">
  <family name="18-100" vehicle="../vehicles/freight-18-100.xml" weight="0.9">
    <group name="Mass">
      <alternative weight="0.5">
        <set identifier="mc" value="84.5 t"/><set identifier="Jc" value="1.3e5 1.42e6 1.43e6 kg*m^2"/>
        <set identifier="hc" value="2.0 m"/><set identifier="phi" value="0.1"/>
      </alternative>
      <alternative weight="0.5">
        <set identifier="mc" value="14.5 t"/><set identifier="Jc" value="2.6e4 2.6e5 2.7e5 kg*m^2"/>
        <set identifier="hc" value="1.5 m"/><set identifier="phi" value="0.13"/>
      </alternative>
    </group>
    <group name="Speed">
      <alternative weight="0.3"><set identifier="speed" value="40 km/h"/></alternative>
      <alternative weight="0.5"><set identifier="speed" value="60 km/h"/></alternative>
      <alternative weight="0.2"><set identifier="speed" value="80 km/h"/></alternative>
    </group>
    <group name="Friction factor">
      <alternative weight="0.5">
        <set identifier="friction-left" value="0.17"/><set identifier="friction-right" value="0.17"/>
        <set identifier="friction-left-side" value="0.17"/><set identifier="friction-right-side" value="0.17"/>
      </alternative>
      <alternative weight="0.5">
        <set identifier="friction-left" value="0.3"/><set identifier="friction-right" value="0.3"/>
        <set identifier="friction-left-side" value="0.25"/><set identifier="friction-right-side" value="0.25"/>
      </alternative>
    </group>
    <group name="Wheel profile">
      <alternative weight="0.2"><set identifier="wheel" value="GOST10791"/></alternative>
      <alternative weight="0.8"><set identifier="wheel" value="profiles/gost10791-worn-18000km.prf"/></alternative>
    </group>
  </family>
  <family name="AC4" vehicle="../vehicles/railcar-ac4.xml" weight="0.1">
    <group name="Speed">
      <alternative weight="0.6"><set identifier="speed" value="40 km/h"/></alternative>
      <alternative weight="0.3"><set identifier="speed" value="60 km/h"/></alternative>
      <alternative weight="0.1"><set identifier="speed" value="80 km/h"/></alternative>
    </group>
    <group name="Friction factor">
      <alternative weight="0.5">
        <set identifier="friction-left" value="0.17"/><set identifier="friction-right" value="0.17"/>
        <set identifier="friction-left-side" value="0.17"/><set identifier="friction-right-side" value="0.17"/>
      </alternative>
      <alternative weight="0.5">
        <set identifier="friction-left" value="0.3"/><set identifier="friction-right" value="0.3"/>
        <set identifier="friction-left-side" value="0.25"/><set identifier="friction-right-side" value="0.25"/>
      </alternative>
    </group>
  </family>
  <track rail-left="R65" rail-right="R65" gauge="1520 mm" gauge-depth="13 mm" inclination="1:20" friction="0.3"/>
  <irregularities spectrum="bad" seed="1"/>
  <contact youngs-modulus="2.1e11 Pa" poisson-ratio="0.27" strip-width="10 mm" min-strips="20" elements="20"
           interpenetration-factor="0.55" damping-ratio="0.001 s"/>
  <wear iterations="100" tonnage="1 Mt" interval="1 mm" section-start="50 m" section-end="850 m"
        interrupt-on-degeneration="true" model="archard">
    <parameter name="k-V" value="1.6e-13"/>
  </wear>
  <!-- The quick setting (the default of railwear rail-wear): one iteration of 10 Mt over the
       first 20 m of the wear section. -->
  <quick iterations="1" tonnage="10 Mt" section-end="70 m"/>
  <!-- Profiles, W1-W4 and wear depth every iteration; the list of variables (time histories of
       every experiment, about 1.5 MB each over 800 m) every 25 iterations and at the last. The
       manual's RCF data sets of 100 rail sections would add 12-24 MB per experiment and rail per
       iteration: add <rcf rail="both" sections="100"/> here when they are wanted. -->
  <results save-every="1" wear-depth="true" variables-every="25" variables-interval="20 ms"/>
</railwear-rail-wear>
