sweepwatch_cell: 1
# A tolerance whose displacement of the UR5's links (up to 11.2 cm at 0.05 rad, the proven bound) exceeds the 5 cm
# margin: `watch` refuses the cell (the live robot sweep is the plan's, only the margin covers it).
robot:
  model: ur5
  margin: 0.05
  tasks:
    - hold: [0, 0, 0, 0, 0, 0]
      duration: 2
cameras:
  - id: 0
    rate: 30
outputs: [udp://127.0.0.1:17541]
input: udp://127.0.0.1:17540
robot_place: {tolerance: 0.05}
