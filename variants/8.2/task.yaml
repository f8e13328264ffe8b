# Task 8.2: the statement printed on every sheet (the book's text, lightly edited for clarity).
task: "8.2"
title: "The theorem of the change in kinetic energy applied to the motion of a system"
statement: >-
  The mechanical system starts moving from rest under the action of gravity; its initial state is
  shown in the figure. Determine the acceleration of body 1 and its velocity when it has travelled
  the distance s. Take into account the sliding friction and the rolling friction where the data
  give f and δ. Neglect the other resistances and the masses of the threads; the threads are
  inextensible and do not slip; inclined threads are parallel to their planes. Pulleys and blocks
  whose radii of gyration are not given are homogeneous disks. Masses are multiples of m; the
  answers do not depend on m. Take g = 9.81 m/s².
answer_help: >-
  Write each answer after its name as a number and a unit; a number without a unit is read in
  the unit the sheet gives. A comma works as the decimal point (3,5 is 3.5). a1 is the acceleration of body 1 at the
  moment it has travelled s (where the mechanism makes it depend on the position, it is not the
  mean value). Give at least three significant figures; answers within 1 % of the reference count
  as correct.
# One example per answer name (a pattern such as a* matches every name it fits); the sheet
# prints those of the answers it asks for. {name} is the answer's name, {q1}, {q2} the coordinates.
answer_examples:
  "v1": >-
    `v1: 0.754 m/s`
  "a1": >-
    `a1: 0.142 m/s^2`
