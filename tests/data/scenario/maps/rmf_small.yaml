building_name: demo
doors:
  pantry_door:
    endpoints:
    - [3.5, 1.5]
    - [4.5, 1.5]
    map: L1
levels:
  L1:
    lanes:
    - [0, 1, {speed_limit: 0.0}]
    - [1, 0, {speed_limit: 0.0}]
    - [1, 2, {door_name: pantry_door, is_bidirectional: true}]
    - [1, 3, {is_bidirectional: true}]
    - [3, 4, {}]
    - [4, 1, {orientation_constraint: forward}]
    vertices:
    - [0.0, 0.0, {is_charger: true, is_parking_spot: true, name: charger_a}]
    - [4.0, 0.0, {name: hall}]
    - [4.0, 3.0, {name: pantry, pickup_dispenser: coke_dispenser}]
    - [8.0, 0.0, {name: ''}]
    - [8.0, 3.0, {is_holding_point: false, lift: Lift1, name: lift_lobby}]
  L2:
    lanes:
    - [0, 1, {is_bidirectional: true}]
    vertices:
    - [8.0, 3.0, {lift: Lift1, name: lift_l2}]
    - [12.0, 3.0, {name: office}]
lifts:
  Lift1:
    dims: [2.0, 2.0]
    position: [8.0, 3.0, 0.0]
