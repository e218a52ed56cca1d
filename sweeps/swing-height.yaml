# Case 2's sensitivity to the swing height (the facts' 0.1 m; the paper gives
# none): 20 seeds at each height. docs/case1-case2.md "The swing height"
# (2026-12-21: 20 of 20 balance from 6 to 10 cm, the typical four steps
# falling from 0.102 to 0.072 m/s in the mean, the largest landing errors from
# 0.082 to 0.026 m; at 5 cm 4 of 20 balance).
description: "Mercury sim, case 2 over seeds 1-20 at swing heights 5-10 cm"
experiment: case2
vary:
  seed: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
vary_robot:
  controller.swing_targets.swing_height: [0.05, 0.06, 0.07, 0.08, 0.09, 0.1]   # [m]
metrics: [min_steps_completed, typical_window_abs_ydot, max_abs_ydot, median_landing_error, max_landing_error,
          rms_y_error_unfinished_swing, rms_y_error_base_prediction, rms_y_error_joint_tracking]
