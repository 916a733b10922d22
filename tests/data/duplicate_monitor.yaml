# A scenario with a second monitor block (issue 16): refused at its line.
name: duplicate-monitor
monitor:
  grid: 0.02
monitor:
  grid: 0.5
