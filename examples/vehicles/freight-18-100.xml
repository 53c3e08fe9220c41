<?xml version="1.0"?>
<!-- Gondola wagon of the 12-132 class on two 18-100 three-piece bogies (1520 mm gauge).
     From ../shared/reference/physics-and-data.md §5b: bogie centres 8.65 m, wheelbase 1.85 m,
     wheel radius 0.475 m, spring sets 2.036 m apart, side bearers 1.524 m apart, centre bowl
     806 mm high and 300 mm across, wedge relative friction 0.08-0.12 loaded (0.10-0.16 empty),
     car body 84.5 t loaded / 14 t empty. The spring-set stiffness is derived from the 54.2 mm
     static deflection at gross load. ASSUMED (no public data): the inertias (from the body's
     dimensions), the centre-of-mass heights, the masses of wheelset (1.3 t), side frame (0.4 t)
     and bolster (0.6 t) from the literature, the bearing-adapter, lateral and longitudinal
     spring-set, centre-bowl and side-bearer stiffnesses, the side-bearer clearance and all
     friction coefficients but the wedges'. The wheel profile stands for GOST 10791-2011 with the
     construction details assumed in StandardProfiles.h.
     Numerical: spin-inertia-factor="4" slows the wheelsets' spin to the pace of their lateral
     creep (SpinInertiaScaling.h; railwear modes shows both): half the integrator steps, with
     roll, yaw and the gyroscopic moments those of the true wheelset. Remove it for the true
     spin inertia. -->
<railwear-vehicle name="Gondola 12-132 on 18-100 bogies">
  <identifier name="mc" value="84.5 t" meaning="car body mass: 84.5 t loaded, 14 t empty"/>
  <identifier name="Jc" value="1.3e5 1.42e6 1.43e6 kg*m^2" meaning="car body inertia (loaded; ASSUMED)"/>
  <identifier name="hc" value="2.0 m" meaning="car body centre of mass above the rails (loaded; ASSUMED)"/>
  <identifier name="phi" value="0.1" meaning="relative friction of the wedges: 0.08-0.12 loaded, 0.10-0.16 empty"/>
  <identifier name="wheel" value="GOST10791" meaning="wheel profile: a standard name or a profile file"/>
  <track gauge="1520 mm" gauge-depth="13 mm" inclination="1:20" rail="R65" friction="0.3"/>
  <wheelset mass="1.3 t" inertia="700 90 700 kg*m^2" radius="0.475 m" back-to-back="1440 mm" profile="$wheel"
            spin-inertia-factor="4"/>
  <car-body mass="$mc" inertia="$Jc" height="$hc"/>
  <three-piece-bogie centre-distance="8.65 m" wheelbase="1.85 m">
    <side-frame mass="400 kg" inertia="20 130 140 kg*m^2" height="0.48 m"/>
    <bolster mass="600 kg" inertia="320 30 320 kg*m^2" height="0.6 m"/>
    <bearing-adapter stiffness="20 20 200 MN/m" damping="20 20 20 kN*s/m" lateral-spacing="2.036 m"/>
    <!-- rotational stiffness, ASSUMED: the spring nest (about 0.3 m across) resisting the tilt of
         the side frame relative to the bolster, 3.88 MN/m × (0.15 m)², and the warp (yaw)
         stiffness of nest and wedges in stick, 3 MN·m/rad, typical of standard three-piece bogies -->
    <spring-set stiffness="10 1.9 3.88 MN/m" damping="10 2 2 kN*s/m" lateral-spacing="2.036 m" height="0.45 m"
                rotational-stiffness="87 87 3000 kN*m/rad"/>
    <wedges friction="$phi" stick-stiffness="20 MN/m"/>
    <!-- rotational stiffness: the 300 mm bowl resisting rocking, 500 MN/m × (0.15 m)²/4, ASSUMED -->
    <centre-bowl stiffness="50 50 500 MN/m" damping="50 50 50 kN*s/m" height="806 mm" friction="0.2" radius="150 mm"
                 rotational-stiffness="2.8 2.8 0 MN*m/rad"/>
    <side-bearers stiffness="5 MN/m" lateral-spacing="1524 mm" height="0.85 m" clearance="5 mm" friction="0.3"/>
  </three-piece-bogie>
</railwear-vehicle>
