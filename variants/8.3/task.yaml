# Task 8.3: the statement printed on every sheet (the book's text, lightly edited for clarity).
task: "8.3"
title: "Application of the principle of virtual work to problems of statics"
statement: >-
  The mechanism shown is in equilibrium in the configuration drawn (the configuration is stated
  below the figure: the book's figures are lost, so the angles are part of the data). Using the
  principle of virtual work (the sum of the elementary works of the active forces on any virtual
  displacement is zero; the constraints are ideal), determine the quantity asked for. Neglect the
  forces of resistance. The mechanism lies in a vertical plane (the weights do work) or in a
  horizontal plane (they do not), as the sheet says. A spring's deflection h is measured from
  its unstressed length, as compression or extension as stated; its force is c·h.
answer_help: >-
  Write the answer after its name as a number and a unit (kN, N/m, mm ... are converted). Forces
  and moments are magnitudes, acting in the sense drawn; h is the magnitude of the compression or
  extension stated on the sheet. Give at least three significant figures; answers within 1 % of
  the reference count as correct.
# One example per answer name (a pattern such as a* matches every name it fits); the sheet
# prints those of the answers it asks for. {name} is the answer's name, {q1}, {q2} the coordinates.
answer_examples:
  "P": >-
    `P: 346.4 N`
  "M": >-
    `M: 40 N*m`
  "Q": >-
    `Q: 375 N`
  "c": >-
    `c: 62.5 N/cm`
  "h": >-
    `h: 1.732 cm`
