building_name: demo
level:
  L1:
    vertices:
    - [0.0, 0.0, {name: a}]
