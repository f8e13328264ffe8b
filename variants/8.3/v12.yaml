# Task 8.3, variant 12: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O1 of the rocker at (0, 0).
task: "8.3"
variant: "12"
title: "A slotted-lever mechanism: the crank OA with a sliding block A in the slot of the rocker O1D, P at the rocker's end D"
picture: >-
  The rocker O1D (a slotted lever) turns about the fixed axis O1. The crank OA turns about the
  fixed axis O, up to the left of O1, under a couple of moment M (counter-clockwise); its pin A
  carries a block that slides in the rocker's slot. The force P at the end D of the rocker, at
  right angles to it (horizontal, to the right), holds the mechanism.
configuration:
  - "the rocker O1D is vertical, D above O1; the block A is on it at O1A = √(O1O² + OA²) = 36.06 cm from O1"
  - "the axis O is up to the left of O1, O1O = 30 cm; the crank OA is at right angles to OO1 (up to the right), so the line OO1 is at ψ to the rocker with sin ψ = OA/O1A (ψ = 33.69°)"
  - "P at D is horizontal, to the right (at right angles to the rocker)"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 12): the weights do no work."
  - "The block slides in the slot without friction (the statement neglects resistance)."
  - "The distance O1O = 30 cm between the axes is not given (the figure is lost); it is larger than OA, so the crank turns fully and O1D = 60 cm reaches past A; it changes P."
reasoning: >-
  The row gives the rocker's length O1D, the crank OA and M and asks for P: a crank driving a
  slotted rocker, with P at the rocker's end. With the crank at right angles to OO1, A moves
  δs_A = OA δφ along OO1; its component at right angles to the slot is δs_A sin ψ
  (sin ψ = OA/O1A), the rest is sliding along the slot, so the rocker turns by
  δψ = OA δφ sin ψ/O1A = OA² δφ/O1A² and D moves O1D δψ. Then M δφ − P O1D OA² δφ/O1A² = 0
  gives P = M (O1O² + OA²)/(O1D OA²) = 100·(0.09 + 0.04)/(0.60·0.04) = 541.67 N.
hand: "M*(O1O^2 + OA^2)/(O1D*OA^2)"
assumed:
  O1O: {value: 30, unit: cm, why: "the distance between the axes (the figure is lost); O1O > OA, a crank that turns fully", changes_answer: true}
scene:
  title: "8.3 variant 12"
  parameters: {O1D: m, OA: m, O1O: m, M: N*m, P: N}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "O1", mass: 0, shape: disk, radius: O1D/30}
    - {name: "O1D", mass: 0, shape: rod, length: O1D}
    - {name: "1", mass: 0, shape: disk, radius: OA/8}
    - {name: "A", mass: 0}
  connections:
    - {kind: fixed, body: "O1", x: 0, y: 0}
    - {kind: carried, body: "O1D", carrier: "O1", radius: O1D/2, angle: 90, rigid: true}
    # O = O1O (−sin ψ, cos ψ), sin ψ = OA/O1A, cos ψ = O1O/O1A; A = (0, O1A).
    - {kind: fixed, body: "1", x: -O1O*OA/sqrt(O1O^2 + OA^2), y: O1O^2/sqrt(O1O^2 + OA^2)}
    # q: the crank's rotation (rad, counter-clockwise).
    - {kind: turn, body: "1", coordinate: q}
    # The block A slides in the rocker's slot and is hinged to the crank pin A.
    - {kind: slides, body: "A", carrier: "O1D", x: 0, y: sqrt(O1O^2 + OA^2), angle: 90}
    - {kind: pin, body: "A", to: "1", x: 0, y: sqrt(O1O^2 + OA^2)}
  forces:
    - {kind: couple, body: "1", moment: M}
    # D is O1D/2 above the rocker's centre; P at right angles to the rocker.
    - {kind: force, body: "O1D", magnitude: P, angle: 0, radius: O1D/2, at: 90}
