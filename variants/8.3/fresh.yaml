# Fresh data per student (dynagrade generate --fresh): which numbers of a row change, and how.
# A varied cell is drawn within ±spread of the book value and rounded (step in the unit of the
# column; for a multiple of m or G in units of the book denominator; or figures = significant
# figures).  Null, zero and non-numeric cells stay as printed, and so does a cell the variant
# sheet text quotes (quoted).  A candidate is kept only if every check of the task passes on it.
# Every column of the rows is either varied or fixed, with why.  Schema: dynagrade/fresh.py.
task: "8.3"
tries: 60
vary:
  dimensions: {kind: length, spread: 0.2, step: "1"}
  Q: {kind: force, spread: 0.2, figures: 2}
  P: {kind: force, spread: 0.2, figures: 2}
  M: {kind: moment, spread: 0.2, figures: 2}
  c: {kind: stiffness, spread: 0.2, figures: 2}
  h: {kind: length, spread: 0.2, step: "0.5"}
fixed:
  variant: "the variant's id: the figure and the scene it names"
  relations: "relations between lengths (OC = 4/5 OA) are the mechanism's shape"
  angles: "the configuration's angles are drawn and stated below the figure"
  determine: "what is asked is the variant's question"
  vertical: "the plane of the mechanism is the statement's"
  spring: "whether the spring is stretched or compressed is the statement's"
  neglect_weight: "which weights are neglected is the statement's"
  P_is_weight: "the statement's reading of P"
  notes: "the row's text, as printed"
  corrections: "transcription notes, not data"
  doubts: "transcription notes, not data"
hold:
  "20": {dimensions: "OA = AB = AC = 50 cm, drawn equal: changed apart they failed the check 'hand computation agrees' in 60 of 60 candidates"}
