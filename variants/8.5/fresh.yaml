# Fresh data per student (dynagrade generate --fresh): which numbers of a row change, and how.
# A varied cell is drawn within ±spread of the book value and rounded (step in the unit of the
# column; for a multiple of m or G in units of the book denominator; or figures = significant
# figures).  Null, zero and non-numeric cells stay as printed, and so does a cell the variant
# sheet text quotes (quoted).  A candidate is kept only if every check of the task passes on it.
# Every column of the rows is either varied or fixed, with why.  Schema: dynagrade/fresh.py.
task: "8.5"
tries: 60
vary:
  l: {kind: length, spread: 0.2, step: "0.05", quoted: ["l ="]}
  r4: {kind: length, spread: 0.2, step: "0.01", quoted: ["r4 =", "r₄ ="]}
  m1: {kind: mass, spread: 0.3, step: "0.5"}
  m2: {kind: mass, spread: 0.3, step: "0.5"}
  m345: {kind: mass, spread: 0.3, step: "0.5"}
  m6: {kind: mass, spread: 0.3, step: "0.5"}
  c: {kind: stiffness, spread: 0.2, step: "1"}
  y0: {kind: length, spread: 0.3, step: "0.05"}
  ydot0: {kind: speed, spread: 0.3, step: "0.5"}
fixed:
  variant: "the variant's id: the figure and the scene it names"
  ix: "a radius of gyration as an expression in r: part of the drawn body"
  ix_prime: "a radius of gyration as an expression in r: part of the drawn body"
  notes: "the row's text, as printed"
  corrections: "transcription notes, not data"
  doubts: "transcription notes, not data"
hold: {}
