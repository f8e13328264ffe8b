# One row of an author's own 8.3 problem (schema: variants/8.3/README.md): a screw press whose
# load is large and whose screw moves very little per turn of the handle, so that the travels of
# the scene differ by 8 orders of magnitude (the check must be free of scale).
task: "8.3"
rows:
  - variant: "press"
    dimensions: {r: "25"}
    relations: {}
    angles: {}
    quantities: {p: "6.283185307e-9 m"}
    Q: "10000"
    P: null
    M: null
    c: null
    h: null
    determine: P
    vertical: false
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: "a handle of length r turns a screw of lead p (2π·1e-9 m per turn) that presses with Q"
