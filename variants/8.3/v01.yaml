# Task 8.3, variant 1: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the crank at (0, 0).
task: "8.3"
variant: "1"
title: "Crank OA and connecting rod AB driving a slider B; the crank at right angles to the guide"
picture: >-
  The crank OA turns about the fixed axis O and carries the pin A; the connecting rod AB joins A
  to the slider B, which moves in a horizontal guide through O. A couple of moment M turns the
  crank counter-clockwise; the force P on the slider, along the guide to the right, holds it.
configuration:
  - "the crank OA is vertical, A above O: at right angles to the guide of B"
  - "the guide of B is horizontal through O; the rod AB (2·OA) runs down to the right from A to B"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 1): the weights do no work."
  - "The links are weightless (a horizontal plane); the crank turns on a small hub at O."
  - "The length of AB is not given; 2·OA is drawn (it does not change P: AB is in instantaneous translation)."
reasoning: >-
  The row gives OA and M and asks for P: the simplest mechanism with a couple on a crank and a
  force on a slider. With OA at right angles to the guide, v_A is along the guide like v_B, so the
  instantaneous centre of AB is at infinity (AB translates) and δs_B = δs_A = OA δφ. Then
  M δφ − P OA δφ = 0 gives P = M/OA = 20/0.1 = 200 N; the rod's length cancels.
hand: "M/OA"
assumed:
  AB: {value: "2*OA", why: "not given; any length gives the same P (AB translates instantaneously)", changes_answer: false}
scene:
  title: "8.3 variant 1"
  parameters: {OA: m, AB: m, M: N*m, P: N}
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
    - {kind: force, body: "B", magnitude: P, angle: 0}
