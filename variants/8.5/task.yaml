# Task 8.5: the statement printed on every sheet (the book's text, lightly edited for clarity).
task: "8.5"
title: "Free small vibrations of a mechanical system with one degree of freedom"
statement: >-
  Determine the circular frequency k and the period of small free vibrations of the mechanical
  system shown, neglecting resistance and the masses of the threads, and the amplitude of the
  vibrations of load 1. Derive the law of motion y = y(t) of load 1, taking the origin at its
  rest position (the static elongation of the springs); y is measured DOWNWARD. The system is
  drawn at rest. y0 is the initial deflection of load 1 (cm) and ẏ0 its initial velocity along
  the vertical (cm/s). Take g = 9.81 m/s².
answer_help: >-
  Write each answer after its name; k in 1/s (or rad/s), the law as an expression in t (seconds)
  giving y in cm; any equivalent form of the law is right (a*sin(k*t + b), a*cos(k*t - c)). Give at
  least three significant figures; answers within 1 % of the reference count as correct.
# One example per answer name (a pattern such as a* matches every name it fits); the sheet
# prints those of the answers it asks for. {name} is the answer's name, {q1}, {q2} the coordinates.
answer_examples:
  "k": >-
    `k: 27.1 1/s`
  "T": >-
    `T: 0.232 s`
  "a": >-
    `a: 0.357 cm`
  "y_t": >-
    `y_t: 0.2*cos(27.1*t) + 0.295*sin(27.1*t)`
