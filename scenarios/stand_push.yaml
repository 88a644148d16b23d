# Standing balance that steps: the robot never walks (stopped from the start) and is
# pushed in 8 directions, 2.5 s apart. The CoP holds what it can; once the CP comes
# within controller.standing_step_margin_m of the feet's edge, the robot takes capture
# steps (the same timing rule and step chooser as walking) and stands again.
# Sized for the 60 kg robots (LIPM and the MuJoCo biped): dv = F dt / m of 0.5 m/s forward,
# 0.4 backward and diagonally, 0.3 sideways. Try --set controller.standing_steps=false:
# the CoP alone loses the forward push.
description: Standing, 0.1 s pushes in 8 directions (0.3-0.5 m/s), caught by capture steps
duration_s: 21.0
gait:
  speed_mps: 0.0
  stop_s: 0.0
pushes:
  - {t_s: 1.0, direction_deg: 0, magnitude_n: 300.0, duration_s: 0.1}
  - {t_s: 3.5, direction_deg: 45, magnitude_n: 240.0, duration_s: 0.1}
  - {t_s: 6.0, direction_deg: 90, magnitude_n: 180.0, duration_s: 0.1}
  - {t_s: 8.5, direction_deg: 135, magnitude_n: 240.0, duration_s: 0.1}
  - {t_s: 11.0, direction_deg: 180, magnitude_n: 240.0, duration_s: 0.1}
  - {t_s: 13.5, direction_deg: 225, magnitude_n: 240.0, duration_s: 0.1}
  - {t_s: 16.0, direction_deg: 270, magnitude_n: 180.0, duration_s: 0.1}
  - {t_s: 18.5, direction_deg: 315, magnitude_n: 240.0, duration_s: 0.1}
