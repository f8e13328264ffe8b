# Task 8.3, variant 29: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O1 of the rocker at (0, 0), the axis O of the crank above it.
task: "8.3"
variant: "29"
title: "A slotted-lever (rocker) mechanism: the crank AO drives the rocker O1B through a stone A in its slot; a spring at B holds it"
picture: >-
  The crank AO turns about the fixed axis O under a couple of moment M (counter-clockwise). Its
  pin A carries a stone that slides in the slot of the rocker O1B, which turns about the fixed
  axis O1 below O. In the drawn position the stone is at the midpoint D of the rocker
  (O1D = DB). A spring attached at the end B of the rocker, at right angles to it, runs to a fixed
  support below and to the right of B; it is stretched by h and holds the mechanism.
configuration:
  - "the axis O is OO1 = 40 cm vertically above O1; the crank AO is horizontal, pointing to the right of O (at right angles to OO1)"
  - "the rocker O1B passes through A: it points up to the right at ψ = atan(OO1/AO) = 53.13° to the horizontal, O1A = O1D = 50 cm, DB = O1D"
  - "the spring at B is at right angles to the rocker, its support on the side of B that the rocker's clockwise turn goes to"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 29): the weights do no work."
  - "The distance OO1 = 40 cm between the axes is not given (the figure is lost); it fixes the drawn position and enters h."
  - "In the drawn position the stone A is at the point D of the rocker, so O1D = O1A = sqrt(AO² + OO1²) = 50 cm; the row's BD = O1D then makes O1B = 2·O1A."
  - "The table does not say whether the spring is compressed or stretched: it is drawn stretched."
  - "The stone slides in the slot without friction (the statement neglects resistance); the links are weightless."
reasoning: >-
  The row gives AO, BD = O1D, M and c and asks for h: a crank, a slotted rocker (the kulisa of
  the Yablonsky figures) and a spring at the rocker's end, so that AO and BD both enter. A turn
  δφ of the crank (counter-clockwise) moves A up by AO δφ; the part of it at right angles to the
  rocker, AO cos ψ δφ with cos ψ = AO/O1A, turns the rocker by δψ = AO² δφ/O1A² (the part along
  the slot is the stone's sliding). The end B moves (O1D + BD) δψ at right angles to the rocker,
  stretching the spring further. Then M δφ − c h (O1D + BD) AO² δφ/O1A² = 0 gives
  h = M O1A²/(c AO² (O1D + BD)) = 120·0.25/(10000·0.09·1.0) m = 0.03333 m = 3.333 cm.
hand: "M*(AO**2 + OO1**2)/(c*AO**2*(O1D + BD))"
assumed:
  OO1: {value: 40, unit: cm, why: "the distance between the axes O and O1 (the figure is lost); it fixes the drawn position", changes_answer: true}
  O1D: {value: "sqrt(AO^2 + OO1^2)", why: "the stone A is at D in the drawn position (O1D = O1A)", changes_answer: true}
  psi: {value: "atan(OO1/AO)*180/pi", unit: deg, why: "the rocker's drawn inclination, through A", changes_answer: true}
scene:
  title: "8.3 variant 29"
  parameters: {AO: m, OO1: m, O1D: m, BD: m, psi: deg, M: N*m, c: N/m, h: m}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "O", mass: 0, shape: disk, radius: AO/8}
    - {name: "AO", mass: 0, shape: rod, length: AO}
    - {name: "O1", mass: 0, shape: disk, radius: AO/8}
    - {name: "O1B", mass: 0, shape: rod, length: O1D + BD}
    - {name: "A", mass: 0}
  connections:
    - {kind: fixed, body: "O", x: 0, y: OO1}
    # q: the crank's rotation (rad, counter-clockwise).
    - {kind: turn, body: "O", coordinate: q}
    - {kind: carried, body: "AO", carrier: "O", radius: AO/2, angle: 0, rigid: true}
    - {kind: fixed, body: "O1", x: 0, y: 0}
    - {kind: carried, body: "O1B", carrier: "O1", radius: (O1D + BD)/2, angle: psi, rigid: true}
    # The stone A on the crank pin (it turns freely on it) ...
    - {kind: carried, body: "A", carrier: "O", radius: AO, angle: 0}
    # ... and in the rocker's slot (it turns with the rocker; its travel along the slot is free).
    - {kind: slides, body: "A", carrier: "O1B", x: AO, y: OO1, angle: psi}
  forces:
    - {kind: couple, body: "O", moment: M}
    # The spring at B (half the rocker from its centre, along ψ); the direction from its support
    # to B is ψ + 90°: stretched, it pulls B towards ψ − 90° (against the counter-clockwise turn).
    - {kind: spring, name: "B", body: "O1B", radius: (O1D + BD)/2, at: psi, c: c, angle: psi + 90, static_extension: h}
