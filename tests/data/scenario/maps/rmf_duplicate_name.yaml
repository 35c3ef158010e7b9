levels:
  L1:
    lanes:
    - [0, 1, {}]
    vertices:
    - [0.0, 0.0, {name: a}]
    - [4.0, 0.0, {name: a}]
