building_name: office
doors:
  lab_door:
    endpoints:
    - [9.5, 4.0]
    - [10.5, 4.0]
    map: L1
levels:
  L1:
    lanes:
    - [0, 1, {is_bidirectional: true}]
    - [1, 2, {is_bidirectional: true}]
    - [2, 3, {door_name: lab_door, is_bidirectional: true}]
    - [3, 4, {is_bidirectional: true}]
    - [1, 5, {}]
    - [5, 6, {}]
    - [6, 2, {}]
    - [4, 7, {is_bidirectional: true, speed_limit: 0.5}]
    - [0, 8, {is_bidirectional: true}]
    vertices:
    - [0.0, 0.0, {is_charger: true, is_parking_spot: true, name: charger_1}]
    - [5.0, 0.0, {name: hall_w}]
    - [10.0, 0.0, {name: hall_e}]
    - [10.0, 6.0, {name: lab}]
    - [14.0, 6.0, {name: lab_bench, pickup_dispenser: sample_dispenser}]
    - [5.0, 3.0, {is_holding_point: true, name: ''}]
    - [8.0, 3.0, {name: ''}]
    - [14.0, 9.0, {lift: Lift1, name: lift_l1}]
    - [0.0, 4.0, {dropoff_ingestor: sample_ingestor, name: reception}]
lifts:
  Lift1:
    dims: [2.0, 2.0]
    position: [14.0, 9.0, 0.0]
