# Task 8.2, variant 26: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "26"
title: "Hanging load 1 over pulley 5 turns pulley 2, the crank of connecting rod 3 and slider 4"
picture: >-
  Two equal pulleys 2 and 5 (radius R2, radius of gyration i2) turn about fixed axles at the same
  height, pulley 5 on the left. Load 1 hangs from a thread that runs up the left side of pulley 5,
  over it, horizontally to the top of pulley 2 and is wound on pulley 2. A crank pin A on pulley 2,
  at r = R2/4 from its axle, carries the connecting rod 3 (a thin homogeneous rod, length
  l = 4 R2) whose end B is the slider 4, moving in a horizontal guide through the axle of pulley 2,
  to the right of it. Initially the pin A is straight above the axle. Load 1 descends; after
  s = 0.6π m pulley 2 has made exactly one turn and the pin is at the top again.
assumptions:
  - "Pulleys 2 and 5 are identical (equal masses and moments of inertia, as the note says, and equal radii R5 = R2)."
  - "The crank pin A is at r = R2/4 from the axle of pulley 2, so that the thread stays taut: the strand between pulleys 5 and 2 has tension m1 (g − a1) − m2 i2² a1/R2², positive only while a1 < 8.03 m/s²; when the crank, rod and slider slow down relative to pulley 2 they drive it ahead of the load. With the pin on the rim the largest a1 on the way is 15.1 m/s², with r = R2/2 9.25, with R2/3 7.97 (too close), with R2/4 7.67 m/s² (least tension 0.44 N)."
  - "The guide of slider 4 is horizontal through the axle of pulley 2; rod 3 has length l = 4 R2; no friction (variant 26 is in neither list)."
reasoning: >-
  The row has no angle, no f, no δ, R2 and i2 only, the note about the equal pulleys 2 and 5 and
  the thin rod 3, and s = 0.6π m = 2π R2: a hanging load 1, a guide pulley 5, pulley 2 as the crank
  of rod 3 with slider 4, turning exactly once. After one turn every body is back where it started
  except load 1, so W = m1 g s (the rod's weight does no net work, the slider moves horizontally).
  With the pin at the top, rod 3 translates for an instant, v_C3 = v_B = v_A = v1 r/R2 = v1/4, so
  A = m1 + 2 m2 i2²/R2² + (m3 + m4)/16 = 1 + 0.44444 + 0.08333 = 1.52778 m and v1 = √(2·9.81·0.6π/
  1.52778) = 4.920 m/s. A varies: at the top dA/ds = −(m3 + 2 m4) r³/(R2³ √(l² − r²)) = −0.021744
  kg/m and the rod's weight has no lever, so a1 = [m1 g − ½ (dA/ds) v1²]/A = (9.81 + 0.2632)/1.52778
  = 6.593 m/s² (the constant-A shortcut g m1/A = 6.42 m/s² misses the dA/ds term). Every mass, R2 and i2
  enter; the rod's moment of inertia m3 l²/12 does not enter at this instant (ω3 = 0), as in the
  worked example; r, R5 and l are assumptions that do not cancel.
assumed:
  R5: {value: "R2", unit: m, why: "pulley 5 equals pulley 2 (note: equal masses and moments of inertia); taken with the same radius; it does NOT cancel (ω5 = v1/R5)", changes_answer: true}
  r: {value: "R2/4", unit: m, why: "radius of the crank pin A on pulley 2, not in the table: R2/4, small enough to keep every strand of the thread taut all the way (R2/3 is marginal, R2/2 and R2 let it go slack); it does NOT cancel", changes_answer: true}
  l: {value: "4*R2", unit: m, why: "length of connecting rod 3, not in the table: 4 R2 like AB = 4 R3 in the worked example; it does NOT cancel (enters dA/ds at the final position)", changes_answer: true}
scene:
  title: "8.2 variant 26"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, R2: m, i2: m, R5: m, r: m, l: m}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R2}
    - {name: "5", mass: m2, shape: gyration, gyration: i2, radius: R5}
    - {name: "3", mass: m3, shape: rod, length: l}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: fixed, body: "5", x: -1.0, y: 0}
    - {kind: slides, body: "1", x: "-1.0 - R5", y: -1.2, angle: 270, coordinate: s1}
    - kind: thread
      name: "1-5-2"
      segments:
        - {a: {body: "1"}, b: {body: "5", radius: R5, side: left}, angle: 90}
        - {a: {body: "5", radius: R5, side: left}, b: {body: "2", radius: R2, side: left}, angle: 0}
    - {kind: crank_slider, crank: "2", pin: r, pin_angle: 90, slider: "4", rod: "3", length: l, x: 0, y: 0, angle: 0, side: 1}
