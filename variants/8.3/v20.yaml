# Task 8.3, variant 20: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the crank at (0, 0).
task: "8.3"
variant: "20"
title: "A crank OA with two connecting rods AB and AC driving two sliders in perpendicular guides"
picture: >-
  The crank OA turns about the fixed axis O under a couple of moment M (counter-clockwise). Two
  connecting rods are hinged at the crank pin A: AB to the slider B in a horizontal guide through
  O (to the right of O), AC to the slider C in a vertical guide through O (above O). The force P
  on B acts along its guide away from O (to the right); the force Q on C acts along its guide
  towards O (downwards).
configuration:
  - "the crank OA points up to the right at φ = 30° above the guide of B"
  - "OA = AB: AB runs down to the right at 30° to B (OB = 2·OA·cos φ); OA = AC: AC runs up to the left at 30° above the horizontal to C (OC = 2·OA·sin φ)"
  - "AB and AC are in one line (A is the midpoint of BC, since OA = AB = AC), but they are two rods hinged at A"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 20): the weights do no work; Q is a force."
  - "The guides of B and C are at right angles and both pass through O; φ = 30° is not given (the figure is lost)."
reasoning: >-
  The row gives OA = AB = AC, the forces Q and P and asks for M: a crank with two rods from its
  pin to two sliders. With AB = OA, x_B = 2 OA cos φ, δx_B = −2 OA sin φ δφ (B comes towards O);
  with AC = OA, y_C = 2 OA sin φ, δy_C = 2 OA cos φ δφ (C goes away from O). The works:
  M δφ − P·2 OA sin φ δφ − Q·2 OA cos φ δφ = 0, so
  M = 2 OA (P sin φ + Q cos φ) = 2·0.5·(100·0.5 + 50·0.8660) = 50 + 43.30 = 93.30 N·m.
  Every length enters: with OA fixed, a longer AB (or AC) tilts that rod and changes the ratio
  of the slider's displacement to A's. (With OA = AB = AC this is the motion of the Scott Russell
  mechanism, B, A, C in one line; two rods hinged at A rather than one rigid rod BC keep the
  constraints independent.)
hand: "2*OA*(P*sin(phi*pi/180) + Q*cos(phi*pi/180))"
assumed:
  phi: {value: 30, unit: deg, why: "the drawn inclination of the crank to the guide of B (the figure is lost)", changes_answer: true}
scene:
  title: "8.3 variant 20"
  parameters: {OA: m, AB: m, AC: m, phi: deg, Q: N, P: N, M: N*m}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "1", mass: 0, shape: disk, radius: OA/10}
    - {name: "B", mass: 0}
    - {name: "AB", mass: 0, shape: rod, length: AB}
    - {name: "C", mass: 0}
    - {name: "AC", mass: 0, shape: rod, length: AC}
  connections:
    - {kind: fixed, body: "1", x: 0, y: 0}
    # q: the crank's rotation (rad, counter-clockwise).
    - {kind: turn, body: "1", coordinate: q}
    - {kind: crank_slider, crank: "1", pin: OA, pin_angle: phi, slider: "B", rod: "AB", length: AB, x: 0, y: 0, angle: 0, side: 1}
    - {kind: crank_slider, crank: "1", pin: OA, pin_angle: phi, slider: "C", rod: "AC", length: AC, x: 0, y: 0, angle: 90, side: 1}
  forces:
    - {kind: couple, body: "1", moment: M}
    - {kind: force, body: "B", magnitude: P, angle: 0}
    - {kind: force, body: "C", magnitude: Q, angle: 270}
