# Task 8.3, variant 26: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the crank at (0, 0).
task: "8.3"
variant: "26"
title: "Crank OA and connecting rod AB; the slider B is pushed by P and held by a stretched spring"
picture: >-
  The crank OA turns about the fixed axis O under a couple of moment M (counter-clockwise) and
  carries the pin A; the connecting rod AB joins A to the slider B, which moves in a horizontal
  guide through O. The force P pushes the slider along the guide towards O (to the left); a
  horizontal spring between B and a fixed support to the right of B, stretched by h, holds the
  mechanism.
configuration:
  - "the crank OA is vertical, A above O: at right angles to the guide of B"
  - "the guide of B is horizontal through O; the rod AB (2·OA) runs down to the right from A to B; the spring is to the right of B, along the guide"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 26): the weights do no work."
  - "The links are weightless (a horizontal plane); the crank turns on a small hub at O."
  - "The senses of M and P are not given (the figure is lost): both tend to move B towards O, the stretched spring (the table's note) resists."
  - "The length of AB is not given; 2·OA is drawn (it does not change c: AB is in instantaneous translation)."
reasoning: >-
  The row gives OA, P, M and h and asks for c: a crank with a couple and a slider with a force
  and a spring. With OA at right angles to the guide, v_A is along the guide like v_B, so AB
  translates instantaneously and δs_B = δs_A = OA δφ (a counter-clockwise turn moves A and B to
  the left). Then M δφ + P OA δφ − c h OA δφ = 0 gives c = (M + P OA)/(h OA)
  = (120 + 500·0.25)/(0.02·0.25) N/m = 49000 N/m = 490 N/cm; the rod's length cancels.
hand: "(M + P*OA)/(h*OA)"
assumed:
  AB: {value: "2*OA", why: "not given; any length gives the same c (AB translates instantaneously)", changes_answer: false}
scene:
  title: "8.3 variant 26"
  parameters: {OA: m, AB: m, M: N*m, P: N, c: N/m, h: m}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "1", mass: 0, shape: disk, radius: OA/8}
    - {name: "B", mass: 0}
    - {name: "AB", mass: 0, shape: rod, length: AB}
  connections:
    - {kind: fixed, body: "1", x: 0, y: 0}
    # q: the crank's rotation (rad, counter-clockwise).
    - {kind: turn, body: "1", coordinate: q}
    - {kind: crank_slider, crank: "1", pin: OA, pin_angle: 90, slider: "B", rod: "AB", length: AB, x: 0, y: 0, angle: 0, side: 1}
  forces:
    - {kind: couple, body: "1", moment: M}
    - {kind: force, body: "B", magnitude: P, angle: 180}
    # The spring's support is to the right of B: the direction from it to B is 180°.
    - {kind: spring, name: "B", body: "B", c: c, angle: 180, static_extension: h}
