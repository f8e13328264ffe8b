# Task 8.6: the statement printed on every sheet (the book's text, lightly edited for clarity).
task: "8.6"
title: "Lagrange's equations of a mechanical system with two degrees of freedom"
statement: >-
  The mechanical system shown moves under the action of the constant forces P and couples M
  given, or under gravity alone. Make up its differential equations of motion in the
  generalized coordinates q1, q2 given (x and φ are absolute coordinates, ξ is a relative one)
  by Lagrange's equations of the second kind and, where they integrate in closed form, find the
  laws q1(t), q2(t) for the initial conditions given. Neglect the masses of the threads,
  rolling friction and resistance in the bearings; wheels roll without slipping. Wheels whose
  radius of gyration is not given are solid homogeneous disks; cages (cranks) are thin
  homogeneous rods. The viscous resistance R = -b v acts on the relative velocity v of bodies
  1 and 2. Masses are multiples of m; keep every letter (m, r, g, P, M, f, b …) as a letter.
answer_help: >-
  Write the equations as text, one per line (or separated by `;`), in the coordinates of the sheet
  with primes for derivatives: `{q1}'` is the velocity, `{q1}''` the acceleration. Any equivalent
  system is right (scaled, combined, solved for the accelerations). Write a law as an expression
  in t (seconds) and the letters, in metres or radians; the initial values are written as the
  sheet names them.
# One example per answer name (a pattern such as a* matches every name it fits); the sheet
# prints those of the answers it asks for. {name} is the answer's name, {q1}, {q2} the coordinates.
answer_examples:
  "equations": >-
    `equations: 3*m*{q1}'' + 2*m*{q2}'' = 0; m*{q1}'' + m*{q2}'' = m*g`
  "*_t": >-
    `{name}: g*t^2/6`
