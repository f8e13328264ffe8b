# Task 8.1: the statement printed on every sheet (the book's text, lightly edited for clarity).
task: "8.1"
title: "Integration of the differential equations of motion of a particle under constant forces"
statement: >-
  A body moves from the point A along a plane AB of length l during τ s. Its initial velocity is
  v_A; the coefficient of sliding friction is f. At the point B the body leaves the plane with a
  velocity v_B and, moving in the air for T s, falls with a velocity v_C at the point C.
  Determine the specified quantities. Consider the body as a material particle and neglect the
  resistance of the air. Take g = 9.81 m/s².
answer_help: >-
  Write each answer after its name as a number and a unit; a number without a unit is read in
  the unit the sheet gives. A comma works as the decimal point (3,5 is 3.5). Give at least three significant figures;
  answers within 1 % of the reference count as correct.
# One example per answer name (a pattern such as a* matches every name it fits); the sheet
# prints those of the answers it asks for. {name} is the answer's name, {q1}, {q2} the coordinates.
answer_examples:
  "tau": >-
    `tau: 2.50 s`
  "T": >-
    `T: 0.84 s`
  "alpha": >-
    `alpha: 30 deg`
  "beta": >-
    `beta: 45 deg`
  "f": >-
    `f: 0.15`
  "l": >-
    `l: 12.4 m`
  "h": >-
    `h: 3.2 m`
  "d": >-
    `d: 5.8 m`
  "b": >-
    `b: 1.9 m`
  "v_*": >-
    `{name}: 7.53 m/s`
  "P": >-
    `P: 2.05 kN`
  "M": >-
    `M: 350 kg`
  "path_BC": >-
    `path_BC: 0.27*x + 0.18*x^2`: the path on BC as an expression in x, with x and y
    in metres measured from B, x to the right and y downward (as in the book)
