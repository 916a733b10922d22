sweepwatch_cell: 1
# A viewer on a port that does not exist: `watch` refuses the cell (exit 2), naming the line and field.
robot:
  model: ur5
  margin: 0.05
  tasks:
    - hold: [0, 0, 0, 0, 0, 0]
      duration: 2
cameras:
  - id: 0
    rate: 30
outputs: [udp://127.0.0.1:17543]
input: udp://127.0.0.1:17542
viewer:
  host: 127.0.0.1
  port: 70000
