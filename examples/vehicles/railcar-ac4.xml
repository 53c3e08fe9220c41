<?xml version="1.0"?>
<!-- An AC4-type railcar. No public data exist for the AC4 (AS4) service motor car (the one
     vehicle of that name has single-axle bogies); this is a PLAUSIBLE four-axle railcar of
     that class, every value ASSUMED from typical Russian railcars of 1520 mm gauge: a 30 t car
     body on two 3 t motor bogies 13 m apart, 2.4 m wheelbase, coil-spring primary and
     secondary suspension with about 70 mm total static deflection, an anti-roll bar, GOST
     wagon wheels standing in for its (unknown) locomotive profile.
     Numerical: spin-inertia-factor="2" slows the wheelsets' spin, the fastest mode (almost pure
     spin: the primary suspension holds the axle), towards the pace of the wheelsets' vertical
     modes on the rails (SpinInertiaScaling.h; railwear modes shows both): Merson's stable step
     1.5 -> 2.4 ms at 60 km/h. Remove it for the true spin inertia. -->
<railwear-vehicle name="AC4-type railcar (assumed data)">
  <identifier name="mc" value="30 t" meaning="car body mass, with equipment and crew"/>
  <track gauge="1520 mm" gauge-depth="13 mm" inclination="1:20" rail="R65" friction="0.3"/>
  <wheelset mass="1.6 t" inertia="900 120 900 kg*m^2" radius="0.475 m" back-to-back="1440 mm" profile="GOST10791"
            spin-inertia-factor="2"/>
  <car-body mass="$mc" inertia="6.0e4 5.0e5 5.0e5 kg*m^2" height="1.7 m"/>
  <two-axle-bogie centre-distance="13 m" wheelbase="2.4 m">
    <frame mass="3 t" inertia="2000 2500 4000 kg*m^2" height="0.65 m"/>
    <primary stiffness="15 5 2.2 MN/m" damping="10 5 8 kN*s/m" lateral-spacing="2.036 m"/>
    <secondary stiffness="0.2 0.2 1.3 MN/m" damping="0 25 25 kN*s/m" lateral-spacing="2.0 m" height="0.95 m"/>
    <anti-roll-bar stiffness="1 MN*m/rad"/>
    <lateral-stop clearance="30 mm" stiffness="2 MN/m"/>
  </two-axle-bogie>
</railwear-vehicle>
