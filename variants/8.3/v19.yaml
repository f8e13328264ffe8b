# Task 8.3, variant 19: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of gear 2 and the crank at (0, 0).
task: "8.3"
variant: "19"
title: "Gear 1 turned by a couple drives gear 2 with the crank OA; the rod AB lifts the slider B in a vertical guide"
picture: >-
  Gear 1 (radius r1) turns about a fixed horizontal axis under a couple of moment M
  (counter-clockwise) and meshes with gear 2 (radius r2) on its right. The crank OA is fixed on
  gear 2; the connecting rod AB joins A to the slider B, which moves in a vertical guide through
  O, above O. The force P on the slider, vertically downwards, holds the mechanism.
configuration:
  - "the crank OA is horizontal, A to the left of O: at right angles to the guide of B"
  - "the axes of the gears are at one level, gear 1 to the left of gear 2; the guide of B is vertical through O, the rod AB (2·OA) runs up to the right from A to B"
assumptions:
  - "The mechanism is in a vertical plane (the statement, variant 19): the weights of the gears do no work (fixed axes); the weight of AB, which would, is neglected (the table's note); the slider's own weight is not given: P is the whole downward force on it (a weight of the slider would be part of P)."
  - "The gears do not slip."
  - "The length of AB is not given; 2·OA is drawn (it does not change P: AB is in instantaneous translation)."
reasoning: >-
  The row gives two radii, the crank OA and M and asks for P: a gear pair driving a
  crank-slider. A turn δφ1 of gear 1 (counter-clockwise) turns gear 2 by δφ2 = r1 δφ1/r2
  clockwise, which lifts A; with OA at right angles to the guide, v_A is along the guide like
  v_B, so AB translates and B rises δs_B = δs_A = OA r1 δφ1/r2. Then M δφ1 − P OA r1 δφ1/r2 = 0
  gives P = M r2/(r1 OA) = 100·0.3/(0.2·0.25) = 600 N; the rod's length cancels.
hand: "M*r2/(r1*OA)"
assumed:
  AB: {value: "2*OA", why: "not given; any length gives the same P (AB translates instantaneously)", changes_answer: false}
scene:
  title: "8.3 variant 19"
  parameters: {r1: m, r2: m, OA: m, AB: m, M: N*m, P: N}
  coordinates: [q]
  vertical: true
  bodies:
    - {name: "1", mass: 0, shape: disk, radius: r1}
    - {name: "2", mass: 0, shape: disk, radius: r2}
    - {name: "B", mass: 0}
    - {name: "AB", mass: 0, shape: rod, length: AB}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: fixed, body: "1", x: -(r1 + r2), y: 0}
    # q: the rotation of gear 1 (rad, counter-clockwise).
    - {kind: turn, body: "1", coordinate: q}
    - {kind: gear, a: "1", ra: r1, b: "2", rb: r2}
    - {kind: crank_slider, crank: "2", pin: OA, pin_angle: 180, slider: "B", rod: "AB", length: AB, x: 0, y: 0, angle: 90, side: 1}
  forces:
    - {kind: couple, body: "1", moment: M}
    - {kind: force, body: "B", magnitude: P, angle: 270}
