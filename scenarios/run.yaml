# Running (patent claim 10) on the LIPM: 0.2 s stances joined by 0.15 s flights at 2 m/s
# (0.7 m strides). Each lift-off is mechanically timed: the robot leaves the ground when
# the CP predicted at the end of the flight reaches the threshold (the next footstep plus
# the orbit's touchdown offset); the touchdown is ballistic. A run starts on its periodic
# orbit (no start from standing), on the LIPM simulator only.
description: Run at 2 m/s, 0.2 s stances, 0.15 s flights, 40 strides
duration_s: 14.0
gait:
  speed_mps: 2.0
  swing_period_s: 0.2
  flight_s: 0.15
  step_width_m: 0.2
simulator:
  backend: lipm
