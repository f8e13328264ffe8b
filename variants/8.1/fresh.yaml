# Fresh data per student (dynagrade generate --fresh): which numbers of a row change, and how.
# A varied cell is drawn within ±spread of the book value and rounded (step in the unit of the
# column; for a multiple of m or G in units of the book denominator; or figures = significant
# figures).  Null, zero and non-numeric cells stay as printed, and so does a cell the variant
# sheet text quotes (quoted).  A candidate is kept only if every check of the task passes on it.
# Every column of the rows is either varied or fixed, with why.  Schema: dynagrade/fresh.py.
# Task 8.1 keeps its numbers in the variant file's given (value and unit), not in a table.
task: "8.1"
tries: 60
vary:
  alpha: {kind: angle, spread: 0.25, step: "5"}
  beta: {kind: angle, spread: 0.25, step: "5"}
  v_A: {kind: speed, spread: 0.2, step: "0.5"}
  v_B: {kind: speed, spread: 0.2, step: "0.5"}
  l: {kind: length, spread: 0.2, figures: 2}
  d: {kind: length, spread: 0.2, figures: 2}
  h: {kind: length, spread: 0.2, figures: 2}
  tau: {kind: time, spread: 0.2, figures: 2}
  f: {kind: coefficient, spread: 0.3, step: "0.05"}
  P: {kind: force, spread: 0.2, step: "0.1"}
  M: {kind: mass, spread: 0.2, figures: 2}
fixed: {}
hold: {}
