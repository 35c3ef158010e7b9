building_name: demo
levels:
  L1:
    lanes:
    - [0, 1, {}]
    - [1, 9, {}]
    vertices:
    - [0.0, 0.0, {name: a}]
    - [4.0, 0.0, {name: b}]
