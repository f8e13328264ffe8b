# Task 8.2, variant 24: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "24"
title: "Hanging load 1 turns pulley 2; crank pin A, rod AB, slider B and link BC drag roller 3 along the floor"
picture: >-
  Load 1 hangs from a thread wound on pulley 2 (radius R2, radius of gyration i2, fixed axle O).
  A pin A on the rim of pulley 2 (radius R2) carries the massless connecting rod AB (length
  l = 4 R2); its massless slider B moves in a horizontal guide through O, to the right of O. The
  massless horizontal link BC ties B to the axle C of the homogeneous roller 3, which rolls without
  slipping on the horizontal floor. In the initial position the pin A is at 18° above the guide
  (OA at 18° from OB); load 1 descends, pulley 2 turns counter-clockwise, and after s = 0.08π m
  (a 72° turn) the pin is at the top of the pulley, where rod AB translates for an instant.
assumptions:
  - "Roller 3 is a homogeneous solid cylinder (no i3 in the table), rolls without slipping; rolling friction δ acts on it only."
  - "The thread of load 1 is wound on pulley 2 at R2, and the crank pin A is on the same rim (radius R2): no smaller radius is given."
  - "The guide of slider B and the link BC are horizontal and pass through the axle O; AB = l = 4 R2 (as AB = 4 R3 in the worked example)."
  - "Initial pin angle 18° above the guide, chosen so that the 72° turn (s/R2 = 0.4π) ends with OA vertical, the position in which AB has ω = 0 and v_B = v_A, as in the worked example."
reasoning: >-
  The row gives no angle and no f, only δ for body 3, R2 with i2, R3 and the note on the massless
  slider B and links AB, BC: so, as in the worked example, a hanging load 1 turns a pulley 2 whose
  crank pin drives a slider B dragging roller 3 (R3 enters through δ/R3). At the end OA is
  vertical, so v_B = v_A = ω2 R2 = v1 and v_C3 = v1: A = m1 + m2 i2²/R2² + 3 m3/2 = 1 + 2.43 + 30 =
  33.43 m. Work: m1 g s − (δ/R3) m3 g Δx_C with Δx_C = R2 cos 18° + √(l² − R2² sin² 18°) − √(l² −
  R2²) = 0.21322 m (B moves monotonically towards O), so W = (0.25133 − 0.08529) m g = 0.16604 m g
  and v1 = √(2·0.16604·9.81/33.43) = 0.3122 m/s. A varies along the way (dA/ds = 3 m3 k dk/ds with
  k = v_C/v1 = 1, dk/ds = −1/√(l² − R2²) = −1.291 1/m at the end), so a1 = [m1 g − (δ/R3) m3 g −
  ½ (dA/ds) v1²]/A = (5.886 + 3.774)/33.43 = 0.2890 m/s² (the constant-A shortcut v1²/(2s) = 0.194
  would be wrong here). Every mass, R2, i2, R3 and δ enter; l and the initial pin angle are
  assumptions that do not cancel (they fix Δx_C and dA/ds).
assumed:
  l: {value: "4*R2", unit: m, why: "length of the massless rod AB, not in the table: taken as 4 R2 like AB = 4 R3 in the worked example; it does NOT cancel (enters Δx_C and dA/ds)", changes_answer: true}
scene:
  title: "8.2 variant 24"
  parameters: {m1: kg, m2: kg, m3: kg, R2: m, i2: m, R3: m, delta: m, l: m}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R2}
    - {name: B, mass: 0}
    - {name: "3", mass: m3, shape: disk, radius: R3}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: "-R2", y: -1.0, angle: 270, coordinate: s1}
    - kind: thread
      name: "1-2"
      segments:
        - {a: {body: "1"}, b: {body: "2", radius: R2, side: left}, angle: 90}
    - {kind: crank_slider, crank: "2", pin: R2, pin_angle: 18, slider: B, length: l, x: 0, y: 0, angle: 0, side: 1}
    - {kind: rolls, body: "3", x: 1.6, y: 0, angle: 0, radius: R3}
    - kind: thread
      name: "B-3 (link BC)"
      segments:
        - {a: {body: B}, b: {body: "3"}, angle: 0}
  forces:
    - {kind: rolling_friction, body: "3", delta: delta}
