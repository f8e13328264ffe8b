# Task 8.2, variant 28: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "28"
title: "Load 1 slides down a 60° plane and turns pulley 2, the crank of connecting rod 3 (slider B massless)"
picture: >-
  Load 1 lies on a plane inclined at α = 60° that descends to the left. Its thread, parallel to
  the plane, runs up to pulley 2 (radius R2, radius of gyration i2, fixed axle O), over its top and
  is wound on it. A pin A on the rim of pulley 2 carries the connecting rod 3 (a thin homogeneous
  rod, length l = 4 R2); its end B is a massless slider in a horizontal guide through O, to the
  right of O. Initially the pin A is at the left end of the horizontal diameter (rod 3 lies along
  the guide: inner dead centre). Load 1 slides down, pulley 2 turns counter-clockwise, and after
  s = 0.1π m (a quarter turn) the pin is at the bottom of the pulley, where rod 3 translates for
  an instant.
assumptions:
  - "The crank pin A is on the rim of pulley 2 (radius R2), where the thread is wound; the guide of slider B is horizontal through O."
  - "Slider B is massless (the row gives no m4); rod 3 has length l = 4 R2 (as AB = 4 R3 in the worked example); l cancels in v1 but not in a1."
  - "Sliding friction acts on load 1 (f = 0.10); no rolling friction (variant 28 is not in that list)."
  - "The pin starts on the guide line and descends: had it risen, the rod's weight would stop the system; had it started at the top and ended on the guide line, the falling rod would outrun load 1 (a1 > g (sin α − f cos α), slack thread)."
reasoning: >-
  The row gives α and f (load 1 slides on a rough plane), R2 with i2, the rod note and s = 0.1π m
  = (π/2) R2: load 1 turns pulley 2 a quarter turn, and pulley 2 is the crank of rod 3. Rod 3's
  centre is at half the pin's height whatever l, so over the quarter turn from the guide line down
  to the bottom it falls by R2/2 and the heavy rod (3 m) helps: W = m1 g s (sin α − f cos α) +
  m3 g R2/2 = (0.25636 + 0.3) m g = 0.55636 m g. At the bottom the rod translates, v_C3 = v_A = v1,
  so A = m1 + m2 i2²/R2² + m3 = 1 + 0.98 + 3 = 4.98 m and v1 = √(2·0.55636·9.81/4.98) = 1.4805 m/s.
  A varies: at the bottom dA/ds = m3/√(l² − R2²) = 3.8730 kg/m and the rod's weight has no lever,
  so a1 = [m1 g (sin α − f cos α) − ½ (dA/ds) v1²]/A = (8.0052 − 4.2446)/4.98 = 0.7551 m/s² (the
  constant-A shortcut would give 3.49 m/s²). The rod's moment of inertia m3 l²/12 works in between
  (at the start T3 = m3 v1²/6) but not at the final instant (ω3 = 0, as in the worked example);
  every given enters, l only in a1.
assumed:
  l: {value: "4*R2", unit: m, why: "length of rod 3, not in the table: 4 R2 like AB = 4 R3 in the worked example; it cancels in v1 but NOT in a1 (enters dA/ds at the final position)", changes_answer: true}
scene:
  title: "8.2 variant 28"
  parameters: {m1: kg, m2: kg, m3: kg, R2: m, i2: m, l: m, alpha: deg, f: ""}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R2}
    - {name: "3", mass: m3, shape: rod, length: l}
    - {name: B, mass: 0}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: -0.67, y: -0.77, angle: "180 + alpha", coordinate: s1}
    - kind: thread
      name: "1-2"
      segments:
        - {a: {body: "1"}, b: {body: "2", radius: R2, side: left}, angle: alpha}
    - {kind: crank_slider, crank: "2", pin: R2, pin_angle: 180, slider: B, rod: "3", length: l, x: 0, y: 0, angle: 0, side: 1}
  forces:
    - {kind: friction, body: "1", f: f}
