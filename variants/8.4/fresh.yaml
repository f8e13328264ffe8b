# Fresh data per student (dynagrade generate --fresh): which numbers of a Table 3 row change.
# A varied cell is drawn within ±spread of the book's value and rounded to step (in the column's
# unit); null, zero and non-numeric cells are kept as printed.  A candidate is kept only if every
# check of 8.4 passes on it.  Schema: dynagrade/fresh.py (Rules).
task: "8.4"
tries: 60
vary:
  G1: {kind: multiple, spread: 0.3, step: "1/2"}
  G2: {kind: multiple, spread: 0.3, step: "1/2"}
  G3: {kind: multiple, spread: 0.3, step: "1/2"}
  G4: {kind: multiple, spread: 0.3, step: "1/2"}
  P: {kind: multiple, spread: 0.3, step: "1/2"}
  f: {kind: coefficient, spread: 0.3, step: "0.05"}
fixed:
  variant: "the variant's id: the figure and the scene it names"
  R_over_r: "the drum ratio is drawn and quoted by the variant's picture (R = 3r)"
  i2x: "a radius of gyration as an expression in r: part of the drawn body"
  i3x: "a radius of gyration as an expression in r: part of the drawn body"
  supplementary: "the row's text, as printed"
  notes: "the row's text, as printed"
  supplementary_parsed: "the supplementary data read as relations between the drawn radii"
  corrections: "transcription notes, not data"
  doubts: "transcription notes, not data"
hold:
  "24": {G2: "the assumptions quote the row's note: G2 = G3 = G", G3: "the assumptions quote the row's note: G2 = G3 = G"}
