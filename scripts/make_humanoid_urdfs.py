#!/usr/bin/env python3
"""Write PAB's URDFs of NASA Valkyrie and Boston Dynamics Atlas (DRC v3, no head).

The numbers are the kinematic-tree and link tables of
shared/reference/robot-models.md (sections 2.1, 2.2, 3.1, 3.2), transcribed
below row for row, so a reviewer can diff each row against the reference. No
file of the original release is read or copied. Units: m, rad, kg, kg m^2,
N m, rad/s.

Choices the tables leave open (each said in the URDF header too):
- Meshes are not available: a "mesh" collision is left out, and no <visual>
  is written. Only the feet's boxes are kept (Valkyrie; the contact geometry).
  Atlas's feet are meshes in the release, so each gets a sole box chosen here
  (ATLAS_SOLE_BOX below).
  Valkyrie's head box/hokuyo cylinder collisions are left out as well: PAB's
  simulator takes boxes as contact geometry, and only the feet touch the ground.
- Placeholder links the tables give only a mass for (Valkyrie's sensor frames
  1e-07 kg, LED/camera frames 1e-05 kg) get the inertia of a solid 1 cm cube
  of that mass (m s^2 / 6): negligible, positive definite, as PAB's loader asks.
- Links "with no inertial" (Atlas's optical frames) get none.
- Valkyrie's <controller_gains> and <transmission> tags are not written (no
  PAB consumer); Atlas's <safety_controller> tags are (k 100, soft limits the
  hard limits widened by 10 rad, as 3.1 says).

Usage: scripts/make_humanoid_urdfs.py   (writes robots/valkyrie/valkyrie.urdf
and robots/atlas/atlas.urdf next to this script's parent directory)
"""

from pathlib import Path

# robot-models.md 2.1, rows 1-75, verbatim.
VALKYRIE_JOINTS = """
| 1 | leftHipYaw | revolute | pelvis → leftHipYawLink | 0.0 0.1016 -0.1853 | 0.0 0.0 0.0 | 0 0 1 | -0.4141 | 1.1 | 190 | 5.89 | 0.1 | 0.0 | 6 |
| 2 | leftHipRoll | revolute | leftHipYawLink → leftHipRollLink | 0.0 0.0 0.0 | 0.0 0.0 0.0 | 1 0 0 | -0.467 | 0.5515 | 350 | 7 | 0.1 | 0.0 | 7 |
| 3 | leftHipPitch | revolute | leftHipRollLink → leftHipPitchLink | 0.0 0.0 -0.0609 | 0.0 0.0 0.0 | 0 1 0 | -2.42 | 1.619 | 350 | 6.11 | 0.1 | 0.0 | 8 |
| 4 | leftKneePitch | revolute | leftHipPitchLink → leftKneePitchLink | 0.000112225 0.0361046 -0.430959 | 0.0 0.0 0.0 | 0 1 0 | -0.083 | 2.057 | 350 | 6.11 | 0.1 | 0.0 | 9 |
| 5 | leftAnklePitch | revolute | leftKneePitchLink → leftAnklePitchLink | -0.0102381 0.0 -0.40627 | 0.0 0.0 0.0 | 0 1 0 | -0.8644 | 0.875 | 205 | 11 | 0.1 | 0.0 | 10 |
| 6 | leftAnkleRoll | revolute | leftAnklePitchLink → leftFoot | 0.0 0.0 0.0 | 0.0 0.0 0.0 | 1 0 0 | -0.349 | 0.348 | 205 | 11 | 0.3 | 0.0 | 11 |
| 7 | leftCOP_Offset | fixed | leftFoot → leftCOP_Frame | 0.0189 0.0 -0.0783 | 0.0 0.0 0.0 | 0 0 1 | — | — | — | — | — | — | — |
| 8 | pelvisMiddleImu_Offset | fixed | pelvis → pelvisMiddleImu_Frame | 0.0 0.0 -0.10819638 | 3.14159 0.0 0.0 | 0 0 1 | — | — | — | — | — | — | — |
| 9 | pelvisRearImu_Offset | fixed | pelvis → pelvisRearImu_Frame | -0.075844901 0.0 -0.111056426 | -3.14159 0.476467 -3.14159 | 0 0 1 | — | — | — | — | — | — | — |
| 10 | rightHipYaw | revolute | pelvis → rightHipYawLink | 0.0 -0.1016 -0.1853 | 0.0 0.0 0.0 | 0 0 1 | -1.1 | 0.4141 | 190 | 5.89 | 0.1 | 0.0 | 12 |
| 11 | rightHipRoll | revolute | rightHipYawLink → rightHipRollLink | 0.0 0.0 0.0 | 0.0 0.0 0.0 | 1 0 0 | -0.5515 | 0.467 | 350 | 7 | 0.1 | 0.0 | 13 |
| 12 | rightHipPitch | revolute | rightHipRollLink → rightHipPitchLink | 0.0 0.0 -0.0609 | 0.0 0.0 0.0 | 0 1 0 | -2.42 | 1.619 | 350 | 6.11 | 0.1 | 0.0 | 14 |
| 13 | rightKneePitch | revolute | rightHipPitchLink → rightKneePitchLink | 0.000112225 -0.0361046 -0.430959 | 0.0 0.0 0.0 | 0 1 0 | -0.083 | 2.057 | 350 | 6.11 | 0.1 | 0.0 | 15 |
| 14 | rightAnklePitch | revolute | rightKneePitchLink → rightAnklePitchLink | -0.0102381 0.0 -0.40627 | 0.0 0.0 0.0 | 0 1 0 | -0.8644 | 0.875 | 205 | 11 | 0.1 | 0.0 | 16 |
| 15 | rightAnkleRoll | revolute | rightAnklePitchLink → rightFoot | 0.0 0.0 0.0 | 0.0 0.0 0.0 | 1 0 0 | -0.349 | 0.348 | 205 | 11 | 0.3 | 0.0 | 17 |
| 16 | rightCOP_Offset | fixed | rightFoot → rightCOP_Frame | 0.0189 0.0 -0.0783 | 0.0 0.0 0.0 | 0 0 1 | — | — | — | — | — | — | — |
| 17 | torsoYaw | revolute | pelvis → torsoYawLink | 0.0 0.0 0.0 | 0.0 0.0 0.0 | 0 0 1 | -1.329 | 1.181 | 190 | 5.89 | 0.1 | 0.0 | 18 |
| 18 | torsoPitch | revolute | torsoYawLink → torsoPitchLink | 0.04191 0.0 0.0 | 0.0 0.0 0.0 | 0 1 0 | -0.13 | 0.666 | 150 | 9 | 0.1 | 0.0 | 19 |
| 19 | torsoRoll | revolute | torsoPitchLink → torso | 0.0 0.0 0.0203 | 0.0 0.0 0.0 | 1 0 0 | -0.23 | 0.255 | 150 | 9 | 0.1 | 0.0 | 20 |
| 20 | leftHazardCamera_Offset | fixed | torso → leftHazardCamera_Frame | 0.0345 0.0406 0.1135 | 1.57 0.0 1.57 | 0 0 1 | — | — | — | — | — | — | — |
| 21 | leftShoulderPitch | revolute | torso → leftShoulderPitchLink | -0.0316 0.0 0.2984 | 0.0 0.0 0.0 | 0 1 0 | -2.85 | 2.0 | 190 | 5.89 | 0.1 | 0.0 | 21 |
| 22 | leftShoulderRoll | revolute | leftShoulderPitchLink → leftShoulderRollLink | 0.0 0.2499 0.0 | 0.0 0.0 0.0 | 1 0 0 | -1.519 | 1.266 | 190 | 5.89 | 0.1 | 0.0 | 22 |
| 23 | leftShoulderYaw | revolute | leftShoulderRollLink → leftShoulderYawLink | 0.0 0.0 0.0 | 0.0 0.0 0.0 | 0 1 0 | -3.1 | 2.18 | 65 | 11.5 | 0.1 | 0.0 | 23 |
| 24 | leftElbowPitch | revolute | leftShoulderYawLink → leftElbowPitchLink | 0.0254 0.33 0.0 | 0.0 0.0 0.0 | 0 0 1 | -2.174 | 0.12 | 65 | 11.5 | 0.1 | 0.0 | 24 |
| 25 | leftForearmYaw | revolute | leftElbowPitchLink → leftForearmLink | -0.0254 0 0 | 0.0 0.0 0.0 | 0 1 0 | -2.019 | 3.14 | 26 | 5 | 0.1 | 0.0 | 25 |
| 26 | leftWristRoll | fixed | leftForearmLink → leftWristRollLink | 0.0 0.2871 0.0 | 0.0 0.0 0.0 | 1 0 0 | -0.62 | 0.625 | 14 | 1 | 0.1 | 0.0 | — |
| 27 | leftWristPitch | fixed | leftWristRollLink → leftPalm | 0.0 0.0 0.0 | 0.0 0.0 0.0 | 0 0 1 | -0.36 | 0.49 | 14 | 1 | 0.1 | 0.0 | — |
| 28 | leftIndexFingerPitch1 | fixed | leftPalm → leftIndexFingerPitch1Link | 0.0022 0.0976 0.0235 | 0.1745 0.0 0.0 | 0 0 1 | -1.57 | -0.0 | 10 | 1 | 1.0 | 0.0 | — |
| 29 | leftIndexFingerPitch2 | fixed | leftIndexFingerPitch1Link → leftIndexFingerPitch2Link | 0.0 0.0381 0.0 | 0.0 0.0 0.0 | 0 0 1 | -1.658 | -0.0 | 10 | 1 | 1.0 | 0.0 | — |
| 30 | leftIndexFingerPitch3 | fixed | leftIndexFingerPitch2Link → leftIndexFingerPitch3Link | 0.0 0.0229 0 | 0.0 0.0 0.0 | 0 0 1 | -1.92 | -0.0 | 10 | 1 | 1.0 | 0.0 | — |
| 31 | leftMiddleFingerPitch1 | fixed | leftPalm → leftMiddleFingerPitch1Link | 0.0022 0.097 -0.0119 | -0.1222 0.0 0.0 | 0 0 1 | -1.658 | -0.0 | 10 | 1 | 1.0 | 0.0 | — |
| 32 | leftMiddleFingerPitch2 | fixed | leftMiddleFingerPitch1Link → leftMiddleFingerPitch2Link | 0.0 0.0381 0.0 | 0.0 0.0 0.0 | 0 0 1 | -1.92 | -0.0 | 10 | 1 | 1.0 | 0.0 | — |
| 33 | leftMiddleFingerPitch3 | fixed | leftMiddleFingerPitch2Link → leftMiddleFingerPitch3Link | 0.0 0.0229 0.0 | 0.0 0.0 0.0 | 0 0 1 | -1.57 | -0.0 | 10 | 1 | 1.0 | 0.0 | — |
| 34 | leftPinkyPitch1 | fixed | leftPalm → leftPinkyPitch1Link | 0.0022 0.0838 -0.041 | -0.1222 0.0 0.0 | 0 0 1 | -1.57 | -0.0 | 10 | 1 | 1.0 | 0.0 | — |
| 35 | leftPinkyPitch2 | fixed | leftPinkyPitch1Link → leftPinkyPitch2Link | 0.0 0.0381 0.0 | 0.0 0.0 0.0 | 0 0 1 | -1.658 | -0.0 | 10 | 1 | 1.0 | 0.0 | — |
| 36 | leftPinkyPitch3 | fixed | leftPinkyPitch2Link → leftPinkyPitch3Link | 0.0 0.0229 0.0 | 0.0 0.0 0.0 | 0 0 1 | -1.92 | -0.0 | 10 | 1 | 1.0 | 0.0 | — |
| 37 | leftThumbRoll | fixed | leftPalm → leftThumbRollLink | 0.0049 0.0351 0.0228 | -0.3491 0.0 0.0 | 0 1 0 | 0.0 | 2.356 | 10 | 1 | 1.0 | 0.0 | — |
| 38 | leftThumbPitch1 | fixed | leftThumbRollLink → leftThumbPitch1Link | 0.0 0.0 0.0229 | 0.3491 0.0 0.0 | 1 0 0 | -1.658 | -0.0 | 10 | 1 | 1.0 | 0.0 | — |
| 39 | leftThumbPitch2 | fixed | leftThumbPitch1Link → leftThumbPitch2Link | 0.0 0.0066 0.0375 | 0.0 0.0 0.0 | 1 0 0 | -1.92 | -0.0 | 10 | 1 | 1.0 | 0.0 | — |
| 40 | leftThumbPitch3 | fixed | leftThumbPitch2Link → leftThumbPitch3Link | 0.0 0.0049 0.0275 | 0.0 0.0 0.0 | 1 0 0 | -1.57 | -0.0 | 10 | 1 | 1.0 | 0.0 | — |
| 41 | leftTorsoImu_Offset | fixed | torso → leftTorsoImu_Frame | -0.0627634 0.134239 0.3630676 | -1.5707 0.0 0.0 | 0 0 1 | — | — | — | — | — | — | — |
| 42 | lowerNeckPitch | revolute | torso → lowerNeckPitchLink | 0.0203518 0.0 0.33845 | 0.0 0.0 0.0 | 0 1 0 | 0 | 1.162 | 26 | 5 | 0.1 | 0.0 | 26 |
| 43 | neckYaw | revolute | lowerNeckPitchLink → neckYawLink | -0.051924 0.0 0.0 | 0.0 0.0 0.0 | 0 0 1 | -1.04719755 | 1.04719755 | 26 | 5 | 0.1 | 0.0 | 27 |
| 44 | upperNeckPitch | revolute | neckYawLink → upperNeckPitchLink | -0.06 0 0.195997 | 0.0 0.0 0.0 | 0 1 0 | -0.872 | 0.0 | 26 | 5 | 0.1 | 0.0 | 28 |
| 45 | multisense_head_root_joint | fixed | upperNeckPitchLink → head | 0.183585961 0.0 0.075353826 | -3.14159 0.130899694 0.0 | 0 0 1 | — | — | — | — | — | — | — |
| 46 | center_bottom_led_frame_joint | fixed | head → center_bottom_led_frame | 0.01125 0.0 -0.0155 | — | — | — | — | — | — | — | — | — |
| 47 | center_top_led_frame_joint | fixed | head → center_top_led_frame | 0.01125 0.0 0.0105 | — | — | — | — | — | — | — | — | — |
| 48 | head_imu_joint | fixed | head → head_imu_link | -0.0475 0.035 0.0 | 0 0 0 | — | — | — | — | — | — | — | — |
| 49 | hokuyo_joint | fixed | head → hokuyo_link | -0.0446 0 0.0880 | 0 0 0 | 1 0 0 | — | — | — | — | 0.01 | 0 | — |
| 50 | head_hokuyo_joint | fixed | hokuyo_link → head_hokuyo_frame | 0.03 0 0.015 | 0 0 0 | 0 1 0 | — | — | — | — | — | — | — |
| 51 | left_camera_frame_joint | fixed | head → left_camera_frame | 0.0 0.035 -0.002 | — | — | — | — | — | — | — | — | — |
| 52 | left_led_frame_joint | fixed | head → left_led_frame | -0.01443 0.07452 0.050346 | 0 -0.15 0.53 | — | — | — | — | — | — | — | — |
| 53 | right_camera_frame_joint | fixed | head → right_camera_frame | 0.0 -0.035 -0.002 | — | — | — | — | — | — | — | — | — |
| 54 | right_led_frame_joint | fixed | head → right_led_frame | -0.01443 -0.07452 0.050346 | 0 -0.15 -0.53 | — | — | — | — | — | — | — | — |
| 55 | rightHazardCamera_Offset | fixed | torso → rightHazardCamera_Frame | 0.0345 -0.0406 0.1135 | 1.57 0.0 1.57 | 0 0 1 | — | — | — | — | — | — | — |
| 56 | rightShoulderPitch | revolute | torso → rightShoulderPitchLink | -0.0316 0.0 0.2984 | 0.0 0.0 0.0 | 0 1 0 | -2.85 | 2.0 | 190 | 5.89 | 0.1 | 0.0 | 29 |
| 57 | rightShoulderRoll | revolute | rightShoulderPitchLink → rightShoulderRollLink | 0.0 -0.2499 0.0 | 0.0 0.0 0.0 | 1 0 0 | -1.266 | 1.519 | 190 | 5.89 | 0.1 | 0.0 | 30 |
| 58 | rightShoulderYaw | revolute | rightShoulderRollLink → rightShoulderYawLink | 0.0 0.0 0.0 | 0.0 0.0 0.0 | 0 1 0 | -3.1 | 2.18 | 65 | 11.5 | 0.1 | 0.0 | 31 |
| 59 | rightElbowPitch | revolute | rightShoulderYawLink → rightElbowPitchLink | 0.0254 -0.33 0.0 | 0.0 0.0 0.0 | 0 0 1 | -0.12 | 2.174 | 65 | 11.5 | 0.1 | 0.0 | 32 |
| 60 | rightForearmYaw | revolute | rightElbowPitchLink → rightForearmLink | -0.0254 0 0 | 0.0 0.0 0.0 | 0 1 0 | -2.019 | 3.14 | 26 | 5 | 0.1 | 0.0 | 33 |
| 61 | rightWristRoll | fixed | rightForearmLink → rightWristRollLink | 0.0 -0.2871 0.0 | 0.0 0.0 0.0 | 1 0 0 | -0.625 | 0.62 | 14 | 1 | 0.1 | 0.0 | — |
| 62 | rightWristPitch | fixed | rightWristRollLink → rightPalm | 0.0 0.0 0.0 | 0.0 0.0 0.0 | 0 0 1 | -0.49 | 0.36 | 14 | 1 | 0.1 | 0.0 | — |
| 63 | rightIndexFingerPitch1 | fixed | rightPalm → rightIndexFingerPitch1Link | 0.0022 -0.0976 0.0235 | -0.1745 0.0 0.0 | 0 0 1 | 0.0 | 1.57 | 10 | 1 | 1.0 | 0.0 | — |
| 64 | rightIndexFingerPitch2 | fixed | rightIndexFingerPitch1Link → rightIndexFingerPitch2Link | 0.0 -0.0381 0.0 | 0.0 0.0 0.0 | 0 0 1 | 0.0 | 1.658 | 10 | 1 | 1.0 | 0.0 | — |
| 65 | rightIndexFingerPitch3 | fixed | rightIndexFingerPitch2Link → rightIndexFingerPitch3Link | 0.0 -0.0229 0 | 0.0 0.0 0.0 | 0 0 1 | 0.0 | 1.92 | 10 | 1 | 1.0 | 0.0 | — |
| 66 | rightMiddleFingerPitch1 | fixed | rightPalm → rightMiddleFingerPitch1Link | 0.0022 -0.097 -0.0119 | 0.1222 0.0 0.0 | 0 0 1 | 0.0 | 1.658 | 10 | 1 | 1.0 | 0.0 | — |
| 67 | rightMiddleFingerPitch2 | fixed | rightMiddleFingerPitch1Link → rightMiddleFingerPitch2Link | 0.0 -0.0381 0.0 | 0.0 0.0 0.0 | 0 0 1 | 0.0 | 1.92 | 10 | 1 | 1.0 | 0.0 | — |
| 68 | rightMiddleFingerPitch3 | fixed | rightMiddleFingerPitch2Link → rightMiddleFingerPitch3Link | 0.0 -0.0229 0.0 | 0.0 0.0 0.0 | 0 0 1 | 0.0 | 1.57 | 10 | 1 | 1.0 | 0.0 | — |
| 69 | rightPinkyPitch1 | fixed | rightPalm → rightPinkyPitch1Link | 0.0022 -0.0838 -0.041 | 0.1222 0.0 0.0 | 0 0 1 | 0.0 | 1.57 | 10 | 1 | 1.0 | 0.0 | — |
| 70 | rightPinkyPitch2 | fixed | rightPinkyPitch1Link → rightPinkyPitch2Link | 0.0 -0.0381 0.0 | 0.0 0.0 0.0 | 0 0 1 | 0.0 | 1.658 | 10 | 1 | 1.0 | 0.0 | — |
| 71 | rightPinkyPitch3 | fixed | rightPinkyPitch2Link → rightPinkyPitch3Link | 0.0 -0.0229 0.0 | 0.0 0.0 0.0 | 0 0 1 | 0.0 | 1.92 | 10 | 1 | 1.0 | 0.0 | — |
| 72 | rightThumbRoll | fixed | rightPalm → rightThumbRollLink | 0.0049 -0.0351 0.0228 | 0.3491 0.0 0.0 | 0 1 0 | 0.0 | 2.356 | 10 | 1 | 1.0 | 0.0 | — |
| 73 | rightThumbPitch1 | fixed | rightThumbRollLink → rightThumbPitch1Link | 0.0 0.0 0.0229 | -0.3491 0.0 0.0 | 1 0 0 | 0.0 | 1.658 | 10 | 1 | 1.0 | 0.0 | — |
| 74 | rightThumbPitch2 | fixed | rightThumbPitch1Link → rightThumbPitch2Link | 0.0 -0.0066 0.0375 | 0.0 0.0 0.0 | 1 0 0 | 0.0 | 1.92 | 10 | 1 | 1.0 | 0.0 | — |
| 75 | rightThumbPitch3 | fixed | rightThumbPitch2Link → rightThumbPitch3Link | 0.0 -0.0049 0.0275 | 0.0 0.0 0.0 | 1 0 0 | 0.0 | 1.57 | 10 | 1 | 1.0 | 0.0 | — |
"""

# robot-models.md 2.2, every tabulated row, verbatim.
VALKYRIE_LINKS = """
| pelvis | 8.22 | -0.00532 -0.003512 -0.0036 |  | 0.11866378 | -0.000143482 | 0.003271293 | 0.097963425 | 0.002159545 | 0.083854638 | mesh |
| leftHipYawLink | 2.39 | 0.02176 -0.00131 0.03867 |  | 0.017260978 | 0.0 | 0.0 | 0.014866198 | 0.0 | 0.011238178 | mesh |
| leftHipRollLink | 3.665 | 0.012959 0.00755 -0.015950 |  | 0.005978962 | -0.000234823 | 0.000553962 | 0.009372646 | 0.000778956 | 0.008193117 | mesh |
| leftHipPitchLink | 10.2 | 0.016691 0.091397 -0.207875 |  | 0.24083413 | 3.5915e-05 | 0.003699383 | 0.25689705 | -0.001333005 | 0.023276352 | mesh |
| leftKneePitchLink | 6.2 | -0.022183 0.001703 -0.189418 |  | 0.086935683 | 9.929e-05 | 0.000573207 | 0.091584066 | 0.000313745 | 0.014017272 | mesh |
| leftAnklePitchLink | 0.03 | 0.0 0.0 0.0 |  | 4.377e-06 | 0.0 | 0.0 | 4.322e-06 | 0.0 | 7.015e-06 | mesh |
| leftFoot | 2.27 | 0.037702 0.005161 -0.047634 |  | 0.00623936 | 0.000217174 | 0.001340587 | 0.017786991 | -0.000187749 | 0.020774433 | box size=0.27 0.16 0.064 @xyz(0.066 0.0 -0.056) rpy(0.0 0.0 0.0) |
| leftCOP_Frame | 0.1 | 0 0 0 |  | 8.33333333333e-05 | 0.0 | 0.0 | 8.33333333333e-05 | 0.0 | 0.000125 | — |
| rightHipYawLink | 2.39 | 0.02176 0.00131 0.03867 |  | 0.017260978 | 0.0 | 0.0 | 0.014866198 | 0.0 | 0.011238178 | mesh |
| rightHipRollLink | 3.665 | 0.012959 -0.00755 -0.015950 |  | 0.005978962 | 0.000234823 | 0.000553962 | 0.009372646 | -0.000778956 | 0.008193117 | mesh |
| rightHipPitchLink | 10.2 | 0.016691 -0.091397 -0.207875 |  | 0.24083413 | -3.5915e-05 | 0.003699383 | 0.25689705 | 0.001333005 | 0.023276352 | mesh |
| rightKneePitchLink | 6.2 | -0.022183 0.001703 -0.189418 |  | 0.086935683 | 9.929e-05 | 0.000573207 | 0.091584066 | 0.000313745 | 0.014017272 | mesh |
| rightAnklePitchLink | 0.03 | 0.0 0.0 0.0 |  | 4.377e-06 | 0.0 | 0.0 | 4.322e-06 | 0.0 | 7.015e-06 | mesh |
| rightFoot | 2.27 | 0.037702 0.005161 -0.047634 |  | 0.00623936 | 0.000217174 | 0.001340587 | 0.017786991 | -0.000187749 | 0.020774433 | box size=0.27 0.16 0.064 @xyz(0.066 0.0 -0.056) rpy(0.0 0.0 0.0) |
| rightCOP_Frame | 0.1 | 0 0 0 |  | 8.33333333333e-05 | 0.0 | 0.0 | 8.33333333333e-05 | 0.0 | 0.000125 | — |
| torsoYawLink | 0.5 | 0.000000 0.000000 -0.010000 |  | 0.000608427 | -1.172e-06 | 1.647e-06 | 0.000620328 | -2.33e-07 | 0.001078108 | mesh |
| torsoPitchLink | 0.1 | 0.000000 0.000000 0.005000 |  | 3.032e-05 | 0.0 | -1.145e-06 | 2.1274e-05 | 0.0 | 2.8285e-05 | mesh |
| torso | 39.47 | -0.095548 -0.003337 0.243098 |  | 0.87326933 | 9.9563e-05 | 0.061345211 | 1.0108485 | 0.00181849 | 0.77839801 | mesh |
| leftShoulderPitchLink | 2.65 | -0.012 0.251 0.000000 |  | 0.013718167 | 0.0 | 0.0 | 0.010502833 | 0.0 | 0.014806433 | mesh |
| leftShoulderRollLink | 3.97 | -0.008513 0.02068 -0.001088 |  | 0.014598842 | -0.00066764 | -3.629e-05 | 0.006452136 | -8.283e-05 | 0.016848319 | mesh |
| leftShoulderYawLink | 3.085 | -0.004304 0.209832 0.007295 |  | 0.039355177 | -0.007827077 | -0.000753947 | 0.004905765 | 0.002723873 | 0.041879481 | mesh |
| leftElbowPitchLink | 1.83 | -0.020344 0.014722 0.0223 |  | 0.003314516 | 0.000535099 | 0.000728077 | 0.003505669 | -0.000423865 | 0.003011283 | mesh |
| leftForearmLink | 2.476 | 0.015000 0.13 0.019564 |  | 0.01175543 | 0.001300853 | -0.000727141 | 0.005071567 | 0.001695416 | 0.011365657 | mesh |
| leftWristRollLink | 0.14 | 0 0.0 0 |  | 3.0251e-05 | 1.25e-07 | 3.6e-08 | 3.772e-05 | 0.0 | 9.395e-06 | mesh |
| leftPalm | 0.712 | 0.002954 0.052034 -0.000236 |  | 0.000943493 | 3.4393e-05 | 3.8828e-05 | 0.000711024 | -2.3429e-05 | 0.000610199 | mesh |
| leftIndexFingerPitch1Link | 0.02 | 0 0.02 0 |  | 4.232e-06 | 6e-08 | 8e-09 | 1.215e-06 | -7e-09 | 3.892e-06 | mesh |
| leftIndexFingerPitch2Link | 0.018 | 0 0.013 0 |  | 1.562e-06 | 1.7e-08 | 1.3e-08 | 7.22e-07 | 3.1e-08 | 1.255e-06 | mesh |
| leftIndexFingerPitch3Link | 0.01 | 0 0.01 0 |  | 6.02e-07 | 2.4e-08 | -0.0 | 2.09e-07 | 1.7e-08 | 5.02e-07 | mesh |
| leftMiddleFingerPitch1Link | 0.02 | 0 0.02 0 |  | 5.148e-06 | 4.2e-08 | 1.1e-08 | 1.322e-06 | -4e-09 | 4.592e-06 | mesh |
| leftMiddleFingerPitch2Link | 0.011 | 0 0.013 0 |  | 1.97e-06 | -3.4e-08 | 1.1e-08 | 5.54e-07 | -7.8e-08 | 2.272e-06 | mesh |
| leftMiddleFingerPitch3Link | 0.006 | 0 0.01 0 |  | 3.96e-07 | 9e-09 | 1e-09 | 1.6e-07 | 1.6e-08 | 3.03e-07 | mesh |
| leftPinkyPitch1Link | 0.02 | 0 0.02 0 |  | 5.148e-06 | 4.2e-08 | 1.1e-08 | 1.322e-06 | -4e-09 | 4.592e-06 | mesh |
| leftPinkyPitch2Link | 0.011 | 0 0.013 0 |  | 1.97e-06 | -3.4e-08 | 1.1e-08 | 5.54e-07 | -7.8e-08 | 2.272e-06 | mesh |
| leftPinkyPitch3Link | 0.006 | 0 0.01 0 |  | 3.96e-07 | 9e-09 | 1e-09 | 1.6e-07 | 1.6e-08 | 3.03e-07 | mesh |
| leftThumbRollLink | 0.017 | 0 0.0 0.01 |  | 2.7778767e-06 | 5.6718533e-09 | 9.5523207e-08 | 3.5462642e-06 | -3.663718e-08 | 1.3553297e-06 | mesh |
| leftThumbPitch1Link | 0.02 | 0.0 0.005 0.02 |  | 4.239e-06 | 0.0 | 0.0 | 4.582e-06 | -0.0 | 1.47e-06 | mesh |
| leftThumbPitch2Link | 0.013 | 0 0.004 0.017 |  | 1.266e-06 | 0.0 | 0.0 | 1.503e-06 | 0.0 | 6.99e-07 | mesh |
| leftThumbPitch3Link | 0.006 | 0 0.004 0.01 |  | 3.22e-07 | 0.0 | 0.0 | 4.06e-07 | 0.0 | 2.1e-07 | mesh |
| lowerNeckPitchLink | 1.05 | -0.020000 0.000000 0.040000 |  | 0.001470716 | -0.000126021 | 0.000632521 | 0.001851919 | 0.000243012 | 0.000832117 | mesh |
| neckYawLink | 1.4 | -0.030000 -0.010000 0.150000 |  | 0.001997698 | -0.000180062 | 0.000723677 | 0.002919928 | 0.000246467 | 0.002119751 | mesh |
| upperNeckPitchLink | 3.89 | 0.100912 0.005783 0.034787 |  | 0.039847525 | -0.000470418 | -0.002829842 | 0.041418564 | -0.000782564 | 0.036841236 | mesh |
| head | 1.41984 | -0.075493 3.3383E-05 0.02774 |  | 0.0039688 | -1.5797E-06 | -0.00089293 | 0.0041178 | -6.8415E-07 | 0.0035243 | box size=0.1311 0.12 0.0591 @xyz(-0.0503 0 -0.00195) rpy(0 0 0); box size=0.0468 0.12 0.1184 @xyz(-0.093 0 0.0868) rpy(0 0 0) |
| hokuyo_link | 0.057654 | 0.032428 0.0004084 -0.0041835 |  | 3.7174E-05 | 4.9927E-08 | 1.1015E-05 | 4.2412E-05 | -9.8165E-09 | 4.167E-05 | box size=0.08 0.06 0.04238 @xyz(0.01885 0 -0.02119) rpy(0 0 0); cylinder length=0.047 radius=0.024425 @xyz(0.03 0 0.0235) rpy(0 0 0) |
| rightShoulderPitchLink | 2.65 | 0.012 -0.251 0.000000 |  | 0.013718167 | 0.0 | 0.0 | 0.010502833 | 0.0 | 0.014806433 | mesh |
| rightShoulderRollLink | 3.97 | 0.008513 -0.02068 -0.001088 |  | 0.014598842 | -0.00066764 | 3.629e-05 | 0.006452136 | 8.283e-05 | 0.016848319 | mesh |
| rightShoulderYawLink | 3.085 | -0.004304 -0.209832 -0.007295 |  | 0.039355177 | 0.007827077 | 0.000753947 | 0.004905765 | -0.002723873 | 0.041879481 | mesh |
| rightElbowPitchLink | 1.83 | -0.020344 -0.014722 -0.0223 |  | 0.003314516 | -0.000535099 | -0.000728077 | 0.003505669 | -0.000423865 | 0.003011283 | mesh |
| rightForearmLink | 2.476 | 0.015000 -0.13 0.019564 |  | 0.01175543 | -0.001300853 | -0.000727141 | 0.005071567 | -0.001695416 | 0.011365657 | mesh |
| rightWristRollLink | 0.14 | 0 -0.0 0 |  | 3.0251e-05 | -1.25e-07 | -3.6e-08 | 3.772e-05 | 0.0 | 9.395e-06 | mesh |
| rightPalm | 0.712 | 0.002954 -0.052034 -0.000236 |  | 0.000943493 | 3.4393e-05 | -3.8828e-05 | 0.000711024 | 2.3429e-05 | 0.000610199 | mesh |
| rightIndexFingerPitch1Link | 0.02 | 0 -0.02 0 |  | 4.232e-06 | -6e-08 | -8e-09 | 1.215e-06 | -7e-09 | 3.892e-06 | mesh |
| rightIndexFingerPitch2Link | 0.018 | 0 -0.013 0 |  | 1.562e-06 | -1.7e-08 | -1.3e-08 | 7.22e-07 | 3.1e-08 | 1.255e-06 | mesh |
| rightIndexFingerPitch3Link | 0.01 | 0 -0.01 0 |  | 6.02e-07 | -2.4e-08 | 0.0 | 2.09e-07 | 1.7e-08 | 5.02e-07 | mesh |
| rightMiddleFingerPitch1Link | 0.02 | 0 -0.02 0 |  | 5.148e-06 | -4.2e-08 | -1.1e-08 | 1.322e-06 | -4e-09 | 4.592e-06 | mesh |
| rightMiddleFingerPitch2Link | 0.011 | 0 -0.013 0 |  | 1.97e-06 | 3.4e-08 | -1.1e-08 | 5.54e-07 | -7.8e-08 | 2.272e-06 | mesh |
| rightMiddleFingerPitch3Link | 0.006 | 0 -0.01 0 |  | 3.96e-07 | -9e-09 | -1e-09 | 1.6e-07 | 1.6e-08 | 3.03e-07 | mesh |
| rightPinkyPitch1Link | 0.02 | 0 -0.02 0 |  | 5.148e-06 | -4.2e-08 | -1.1e-08 | 1.322e-06 | -4e-09 | 4.592e-06 | mesh |
| rightPinkyPitch2Link | 0.011 | 0 -0.013 0 |  | 1.97e-06 | 3.4e-08 | -1.1e-08 | 5.54e-07 | -7.8e-08 | 2.272e-06 | mesh |
| rightPinkyPitch3Link | 0.006 | 0 -0.01 0 |  | 3.96e-07 | -9e-09 | -1e-09 | 1.6e-07 | 1.6e-08 | 3.03e-07 | mesh |
| rightThumbRollLink | 0.017 | 0 -0.0 0.01 |  | 2.7778767e-06 | 5.6718533e-09 | -9.5523207e-08 | 3.5462642e-06 | 3.663718e-08 | 1.3553297e-06 | mesh |
| rightThumbPitch1Link | 0.02 | 0.0 -0.005 0.02 |  | 4.239e-06 | 0.0 | -0.0 | 4.582e-06 | 0.0 | 1.47e-06 | mesh |
| rightThumbPitch2Link | 0.013 | 0 -0.004 0.017 |  | 1.266e-06 | 0.0 | -0.0 | 1.503e-06 | -0.0 | 6.99e-07 | mesh |
| rightThumbPitch3Link | 0.006 | 0 -0.004 0.01 |  | 3.22e-07 | 0.0 | 0.0 | 4.06e-07 | 0.0 | 2.1e-07 | mesh |
"""

# robot-models.md 3.1, rows 1-33, verbatim.
ATLAS_JOINTS = """
| 1 | back_bkz | revolute | pelvis → ltorso | -0.0125 0 0 | 0 -0 0 | 0 0 1 | -0.663225 | 0.663225 | 124.016 | 12 | 0.1 | 0 | 6 |
| 2 | back_bky | revolute | ltorso → mtorso | 0 0 0.16197 | 0 -0 0 | 0 1 0 | -0.610691 | 0.438427 | 206.843 | 12 | 0.1 | 0 | 7 |
| 3 | back_bkx | revolute | mtorso → utorso | 0 0 0.05 | 0 -0 0 | 1 0 0 | -0.698132 | 0.698132 | 200 | 12 | 0.1 | 0 | 8 |
| 4 | l_arm_shy | revolute | utorso → l_clav | 0.06441 0.13866 0.10718 | 0 -0 0 | 0 0.5 0.866025 | -1.5708 | 0.785398 | 212 | 12 | 0.1 | 0 | 9 |
| 5 | l_arm_shx | revolute | l_clav → l_scap | 0 0.14035 0.19609 | 0 -0 0 | 1 0 0 | -1.5708 | 1.5708 | 170 | 12 | 0.1 | 0 | 10 |
| 6 | l_arm_ely | revolute | l_scap → l_uarm | 0 0.187 0.016 | 0 -0 0 | 0 1 0 | 0 | 3.14159 | 114 | 12 | 0.1 | 0 | 11 |
| 7 | l_arm_elx | revolute | l_uarm → l_larm | 0 0.119 0.00921 | 0 -0 0 | 1 0 0 | 0 | 2.35619 | 114 | 12 | 0.1 | 0 | 12 |
| 8 | l_arm_wry | revolute | l_larm → l_farm | 0 0.187 -0.00921 | 0 -0 0 | 0 1 0 | 0 | 3.14159 | 114 | 12 | 0.1 | 0 | 13 |
| 9 | l_arm_wrx | revolute | l_farm → l_hand | 0 0.119 0.00921 | 0 -0 0 | 1 0 0 | -1.1781 | 1.1781 | 60 | 12 | 0.1 | 0 | 14 |
| 10 | l_situational_awareness_camera_joint | fixed | utorso → l_situational_awareness_camera_link | 0.216409 0.121799 0.406759 | -1.57079633 0 1.30899694 | — | — | — | — | — | — | — | — |
| 11 | l_situational_awareness_camera_optical_frame_joint | fixed | l_situational_awareness_camera_link → l_situational_awareness_camera_optical_frame | 0 0 0 | -1.5708 0.0 -1.5708 | — | — | — | — | — | — | — | — |
| 12 | r_arm_shy | revolute | utorso → r_clav | 0.06441 -0.13866 0.10718 | 0 -0 0 | 0 0.5 -0.866025 | -1.5708 | 0.785398 | 212 | 12 | 0.1 | 0 | 15 |
| 13 | r_arm_shx | revolute | r_clav → r_scap | 0 -0.14035 0.19609 | 0 -0 0 | 1 0 0 | -1.5708 | 1.5708 | 170 | 12 | 0.1 | 0 | 16 |
| 14 | r_arm_ely | revolute | r_scap → r_uarm | 0 -0.187 0.016 | 0 -0 0 | 0 1 0 | 0 | 3.14159 | 114 | 12 | 0.1 | 0 | 17 |
| 15 | r_arm_elx | revolute | r_uarm → r_larm | 0 -0.119 0.00921 | 0 -0 0 | 1 0 0 | -2.35619 | 0 | 114 | 12 | 0.1 | 0 | 18 |
| 16 | r_arm_wry | revolute | r_larm → r_farm | 0 -0.187 -0.00921 | 0 -0 0 | 0 1 0 | 0 | 3.14159 | 114 | 12 | 0.1 | 0 | 19 |
| 17 | r_arm_wrx | revolute | r_farm → r_hand | 0 -0.119 0.00921 | 0 -0 0 | 1 0 0 | -1.1781 | 1.1781 | 60 | 12 | 0.1 | 0 | 20 |
| 18 | r_situational_awareness_camera_joint | fixed | utorso → r_situational_awareness_camera_link | 0.216409 -0.121799 0.406759 | 1.57079633 0 -1.30899694 | — | — | — | — | — | — | — | — |
| 19 | r_situational_awareness_camera_optical_frame_joint | fixed | r_situational_awareness_camera_link → r_situational_awareness_camera_optical_frame | 0 0 0 | -1.5708 0.0 -1.5708 | — | — | — | — | — | — | — | — |
| 20 | rear_situational_awareness_camera_joint | fixed | utorso → rear_situational_awareness_camera_link | -0.0026 0.0264 0.6649 | 0 0 3.14159 | — | — | — | — | — | — | — | — |
| 21 | rear_situational_awareness_camera_optical_frame_joint | fixed | rear_situational_awareness_camera_link → rear_situational_awareness_camera_optical_frame | 0 0 0 | -1.5708 0.0 -1.5708 | — | — | — | — | — | — | — | — |
| 22 | l_leg_hpz | revolute | pelvis → l_uglut | 0 0.089 0 | 0 -0 0 | 0 0 1 | -0.174533 | 1.22173 | 110 | 12 | 0.1 | 0 | 21 |
| 23 | l_leg_hpx | revolute | l_uglut → l_lglut | 0 0 0 | 0 -0 0 | 1 0 0 | -0.523599 | 0.523599 | 180 | 12 | 0.1 | 0 | 22 |
| 24 | l_leg_hpy | revolute | l_lglut → l_uleg | 0.05 0 -0.05 | 0 -0 0 | 0 1 0 | -1.72072 | 0.524821 | 260 | 12 | 0.1 | 0 | 23 |
| 25 | l_leg_kny | revolute | l_uleg → l_lleg | -0.05 0 -0.374 | 0 -0 0 | 0 1 0 | 0 | 2.38569 | 220 | 12 | 0.1 | 0 | 24 |
| 26 | l_leg_aky | revolute | l_lleg → l_talus | 0 0 -0.422 | 0 -0 0 | 0 1 0 | -1 | 0.7 | 700 | 12 | 0.1 | 0 | 25 |
| 27 | l_leg_akx | revolute | l_talus → l_foot | 0 0 0 | 0 -0 0 | 1 0 0 | -0.8 | 0.8 | 90 | 12 | 0.1 | 0 | 26 |
| 28 | r_leg_hpz | revolute | pelvis → r_uglut | 0 -0.089 0 | 0 -0 0 | 0 0 1 | -1.22173 | 0.174533 | 110 | 12 | 0.1 | 0 | 27 |
| 29 | r_leg_hpx | revolute | r_uglut → r_lglut | 0 0 0 | 0 -0 0 | 1 0 0 | -0.523599 | 0.523599 | 180 | 12 | 0.1 | 0 | 28 |
| 30 | r_leg_hpy | revolute | r_lglut → r_uleg | 0.05 0 -0.05 | 0 -0 0 | 0 1 0 | -1.72072 | 0.524821 | 260 | 12 | 0.1 | 0 | 29 |
| 31 | r_leg_kny | revolute | r_uleg → r_lleg | -0.05 0 -0.374 | 0 -0 0 | 0 1 0 | 0 | 2.38569 | 220 | 12 | 0.1 | 0 | 30 |
| 32 | r_leg_aky | revolute | r_lleg → r_talus | 0 0 -0.422 | 0 -0 0 | 0 1 0 | -1 | 0.7 | 700 | 12 | 0.1 | 0 | 31 |
| 33 | r_leg_akx | revolute | r_talus → r_foot | 0 0 0 | 0 -0 0 | 1 0 0 | -0.8 | 0.8 | 90 | 12 | 0.1 | 0 | 32 |"""

# robot-models.md 3.2, every tabulated row, verbatim.
ATLAS_LINKS = """
| pelvis | 17.882 | 0.0111 0 0.0271 |  | 0.1244 | 0.0008 | -0.0007 | 0.0958 | -0.0005 | 0.1167 | mesh |
| ltorso | 2.409 | -0.0112984 -3.15366e-06 0.0746835 |  | 0.0039092 | -5.04491e-08 | -0.000342157 | 0.00341694 | 4.87119e-07 | 0.00174492 | mesh |
| mtorso | 0.69 | -0.00816266 -0.0131245 0.0305974 |  | 0.000454181 | -6.10764e-05 | 3.94009e-05 | 0.000483282 | 5.27463e-05 | 0.000444215 | mesh |
| utorso | 52.007 | -0.0923 0 0.3 |  | 1.466 | 0.00362 | 0.336 | 1.51 | 0.001 | 1.3 | mesh; mesh |
| l_clav | 3.45 | 0 0.048 0.084 |  | 0.011 | 0 | 0 | 0.009 | -0.004 | 0.004 | mesh |
| l_scap | 3.012 | 0 0 0 |  | 0.00319 | 0 | 0 | 0.00583 | 0 | 0.00583 | mesh |
| l_uarm | 3.388 | 0 -0.065 0 |  | 0.00656 | 0 | 0 | 0.00358 | 0 | 0.00656 | mesh |
| l_larm | 2.509 | 0 0 0 |  | 0.00265 | 0 | 0 | 0.00446 | 0 | 0.00446 | mesh |
| l_farm | 3.388 | 0 -0.065 0 |  | 0.00656 | 0 | 0 | 0.00358 | 0 | 0.00656 | mesh |
| l_hand | 2.509 | 0 0 0 |  | 0.00265 | 0 | 0 | 0.00446 | 0 | 0.00446 | mesh |
| l_situational_awareness_camera_link | 0.1 | 0 0 0 |  | 0.00001 | 0 | 0 | 0.00001 | 0 | 0.00001 | — |
| r_clav | 3.45 | 0 -0.048 0.084 |  | 0.011 | 0 | 0 | 0.009 | 0.004 | 0.004 | mesh |
| r_scap | 3.012 | 0 0 0 |  | 0.00319 | 0 | 0 | 0.00583 | 0 | 0.00583 | mesh |
| r_uarm | 3.388 | 0 0.065 0 |  | 0.00656 | 0 | 0 | 0.00358 | 0 | 0.00656 | mesh |
| r_larm | 2.509 | 0 0 0 |  | 0.00265 | 0 | 0 | 0.00446 | 0 | 0.00446 | mesh |
| r_farm | 3.388 | 0 0.065 0 |  | 0.00656 | 0 | 0 | 0.00358 | 0 | 0.00656 | mesh |
| r_hand | 2.509 | 0 0 0 |  | 0.00265 | 0 | 0 | 0.00446 | 0 | 0.00446 | mesh |
| r_situational_awareness_camera_link | 0.1 | 0 0 0 |  | 0.00001 | 0 | 0 | 0.00001 | 0 | 0.00001 | — |
| rear_situational_awareness_camera_link | 0.1 | 0 0 0 |  | 0.00001 | 0 | 0 | 0.00001 | 0 | 0.00001 | — |
| l_uglut | 0.648 | 0.00529262 -0.00344732 0.00313046 |  | 0.00074276 | -3.79607e-08 | -2.79549e-05 | 0.000688179 | -3.2735e-08 | 0.00041242 | mesh |
| l_lglut | 0.866 | 0.0133341 0.0170484 -0.0312052 |  | 0.000691326 | -2.24344e-05 | 2.50508e-06 | 0.00126856 | 0.000137862 | 0.00106487 | mesh |
| l_uleg | 9.209 | 0 0 -0.21 |  | 0.09 | 0 | 0 | 0.09 | 0 | 0.02 | mesh |
| l_lleg | 5.479 | 0.001 0 -0.187 |  | 0.077 | 0 | -0.003 | 0.076 | 0 | 0.01 | mesh |
| l_talus | 0.125 | 0 0 0 |  | 1.01674e-05 | 0 | 0 | 8.42775e-06 | 0 | 1.30101e-05 | mesh |
| l_foot | 2.05 | 0.027 0 -0.067 |  | 0.002 | 0 | 0 | 0.007 | 0 | 0.008 | mesh |
| r_uglut | 0.648 | 0.00529262 0.00344732 0.00313046 |  | 0.00074276 | 3.79607e-08 | -2.79549e-05 | 0.000688179 | 3.2735e-08 | 0.00041242 | mesh |
| r_lglut | 0.866 | 0.0133341 -0.0170484 -0.0312052 |  | 0.000691326 | 2.24344e-05 | 2.50508e-06 | 0.00126856 | -0.000137862 | 0.00106487 | mesh |
| r_uleg | 9.209 | 0 0 -0.21 |  | 0.09 | 0 | 0 | 0.09 | 0 | 0.02 | mesh |
| r_lleg | 5.479 | 0.001 0 -0.187 |  | 0.077 | -0 | -0.003 | 0.076 | -0 | 0.01 | mesh |
| r_talus | 0.125 | 0 0 0 |  | 1.01674e-05 | 0 | 0 | 8.42775e-06 | 0 | 1.30101e-05 | mesh |
| r_foot | 2.05 | 0.027 0 -0.067 |  | 0.002 | 0 | 0 | 0.007 | 0 | 0.008 | mesh |"""

# Massless / placeholder links of Valkyrie (2.2, below the table): name -> mass.
VALKYRIE_PLACEHOLDERS = {
    **{name: 1e-07 for name in ["pelvisMiddleImu_Frame", "pelvisRearImu_Frame", "leftHazardCamera_Frame",
                                "leftTorsoImu_Frame", "rightHazardCamera_Frame"]},
    **{name: 1e-05 for name in ["center_bottom_led_frame", "center_top_led_frame", "head_imu_link",
                                "head_hokuyo_frame", "left_camera_frame", "left_led_frame",
                                "right_camera_frame", "right_led_frame"]},
}
# Placeholder links of Atlas without an <inertial> (3.2, below the table).
ATLAS_PLACEHOLDERS = {
    "l_situational_awareness_camera_optical_frame": None,
    "r_situational_awareness_camera_optical_frame": None,
    "rear_situational_awareness_camera_optical_frame": None,
}
# Atlas's sole box (its release feet are meshes; PAB's simulator takes boxes).
# Chosen, m:
# - 0.16 x 0.10 footprint: the facts file's foot half-sizes 0.08 (x) and 0.05 (y)
#   of the controller's wrench cone, so the simulated sole is the rectangle the
#   controller assumes it may push on.
# - Centred under the ankle (x = y = 0 in the foot frame, the akx joint), as the
#   release's simulator centred its Atlas foot box (robot-models.md 3.3,
#   Atlas.cpp); the wrench cone's rectangle then lies under the ankle. (The SDF
#   soft-feet box, 0.275 long, sits 0.05 forward: it spans x -0.0875..0.1875,
#   which holds this one.)
# - Sole 0.0975 below the ankle, the bottom of that SDF soft-feet box (the only
#   Atlas sole of the release: pelvis 0.9435 above it at q = 0, robot-models.md
#   3.3), with that box's 0.075 thickness: centre 0.06 below the ankle.
ATLAS_SOLE_BOX = "box size=0.16 0.1 0.075 @xyz(0 0 -0.06) rpy(0 0 0)"
ATLAS_SOLE_BOXES = {"l_foot": ATLAS_SOLE_BOX, "r_foot": ATLAS_SOLE_BOX}
# Collision boxes written (all other collisions are meshes, or not simulated).
COLLISION_LINKS = {"leftFoot", "rightFoot", *ATLAS_SOLE_BOXES}
PLACEHOLDER_CUBE_EDGE = 0.01  # m, see the module docstring

ABSENT = "—"


def rows(table):
    """Cells of each markdown table row, outer pipes dropped."""
    return [[cell.strip() for cell in line.strip().strip("|").split("|")]
            for line in table.strip().splitlines()]


def parse_joints(table):
    joints = []
    for cells in rows(table):
        _, name, kind, parent_child, xyz, rpy, axis, lower, upper, effort, velocity, damping, friction, _ = cells
        parent, child = (s.strip() for s in parent_child.split("→"))
        joints.append(dict(name=name, type=kind, parent=parent, child=child, xyz=xyz, rpy=rpy, axis=axis,
                           lower=lower, upper=upper, effort=effort, velocity=velocity,
                           damping=damping, friction=friction))
    return joints


def parse_box(text):
    """'box size=a b c @xyz(x y z) rpy(r p y)' -> (size, xyz, rpy)."""
    size = text.split("size=")[1].split("@")[0].strip()
    xyz = text.split("@xyz(")[1].split(")")[0]
    rpy = text.split("rpy(")[1].split(")")[0]
    return size, xyz, rpy


def parse_links(table):
    links = []
    for cells in rows(table):
        name, mass, com, com_rpy, ixx, ixy, ixz, iyy, iyz, izz, collision = cells
        links.append(dict(name=name, mass=mass, com=com, com_rpy=com_rpy,
                          inertia=dict(ixx=ixx, ixy=ixy, ixz=ixz, iyy=iyy, iyz=iyz, izz=izz),
                          collision=collision))
    return links


def placeholder_link(name, mass):
    if mass is None:
        return dict(name=name, mass=None, collision="")
    moment = repr(mass * PLACEHOLDER_CUBE_EDGE ** 2 / 6.0)
    return dict(name=name, mass=repr(mass), com="0 0 0", com_rpy="",
                inertia=dict(ixx=moment, ixy="0", ixz="0", iyy=moment, iyz="0", izz=moment), collision="")


def link_xml(link):
    if link["mass"] is None:
        return f'  <link name="{link["name"]}"/>\n'
    origin = f'xyz="{link["com"]}"' + (f' rpy="{link["com_rpy"]}"' if link["com_rpy"] else "")
    inertia = " ".join(f'{k}="{v}"' for k, v in link["inertia"].items())
    out = [f'  <link name="{link["name"]}">',
           f'    <inertial><origin {origin}/><mass value="{link["mass"]}"/>',
           f'      <inertia {inertia}/></inertial>']
    if link["name"] in COLLISION_LINKS:
        size, xyz, rpy = parse_box(link["collision"])
        out.append(f'    <collision><origin xyz="{xyz}" rpy="{rpy}"/>'
                   f'<geometry><box size="{size}"/></geometry></collision>')
    out.append("  </link>")
    return "\n".join(out) + "\n"


def fmt(value):
    return f"{value:.10g}"


def joint_xml(joint, safety_controller):
    present = lambda key: joint[key] != ABSENT
    origin = f'xyz="{joint["xyz"]}"' + (f' rpy="{joint["rpy"]}"' if present("rpy") else "")
    out = [f'  <joint name="{joint["name"]}" type="{joint["type"]}">',
           f'    <parent link="{joint["parent"]}"/><child link="{joint["child"]}"/><origin {origin}/>']
    if present("axis"):
        out.append(f'    <axis xyz="{joint["axis"]}"/>')
    limit = [f'{k}="{joint[k]}"' for k in ("lower", "upper", "effort", "velocity") if present(k)]
    if limit:
        out.append(f'    <limit {" ".join(limit)}/>')
    dynamics = [f'{k}="{joint[k]}"' for k in ("damping", "friction") if present(k)]
    if dynamics:
        out.append(f'    <dynamics {" ".join(dynamics)}/>')
    if safety_controller and joint["type"] == "revolute":
        out.append(f'    <safety_controller k_position="100" k_velocity="100" '
                   f'soft_lower_limit="{fmt(float(joint["lower"]) - 10)}" '
                   f'soft_upper_limit="{fmt(float(joint["upper"]) + 10)}"/>')
    out.append("  </joint>")
    return "\n".join(out) + "\n"


def urdf(robot, header, joint_table, link_table, placeholders, safety_controller, sole_boxes):
    joints = parse_joints(joint_table)
    links = parse_links(link_table) + [placeholder_link(n, m) for n, m in placeholders.items()]
    for link in links:
        if link["name"] in sole_boxes:
            link["collision"] = sole_boxes[link["name"]]
    by_name = {link["name"]: link for link in links}
    assert len(by_name) == len(links), "duplicate link"
    children = {j["child"] for j in joints}
    roots = [name for name in by_name if name not in children]
    assert roots == ["pelvis"], roots
    for j in joints:
        assert j["parent"] in by_name and j["child"] in by_name, j["name"]
    # Links in the order the tree is walked (each before the joint to its children).
    text = ['<?xml version="1.0"?>\n', header, f'<robot name="{robot}">\n', link_xml(by_name["pelvis"])]
    for j in joints:
        text.append(link_xml(by_name[j["child"]]))
        text.append(joint_xml(j, safety_controller))
    text.append("</robot>\n")
    counts = (len(links), len(joints), sum(j["type"] == "revolute" for j in joints))
    return "".join(text), counts


VALKYRIE_HEADER = """<!-- NASA Valkyrie, the 'simple' model of the Humanoid_2018 release (28
     revolute joints; wrists and fingers fixed). Written for PAB by
     scripts/make_humanoid_urdfs.py from the tables of
     shared/reference/robot-models.md section 2 (joint origins, axes, limits,
     effort, velocity, damping; link masses, CoMs, inertias, foot boxes).
     Left out: meshes (no <visual>, no mesh <collision>), the head box and
     hokuyo cylinder collisions (only the feet's boxes are contact geometry),
     <controller_gains> and <transmission>. Placeholder frames listed only by
     mass (1e-07 / 1e-05 kg) carry the inertia of a solid 1 cm cube of that
     mass. Units: m, rad, kg, kg m^2, N m, rad/s. -->
"""

ATLAS_HEADER = """<!-- Boston Dynamics Atlas (DRC v3, no head), the model of the Humanoid_2018
     release (robot name there: drc_skeleton; 27 revolute joints). Written for
     PAB by scripts/make_humanoid_urdfs.py from the tables of
     shared/reference/robot-models.md section 3 (joint origins, axes, limits,
     effort, velocity, damping, safety controllers; link masses, CoMs,
     inertias). Meshes are not available: no <visual>, and no mesh
     <collision>. The release's feet are meshes too, so each foot gets a sole
     box chosen for PAB: 0.16 x 0.10 m (the controller's foot half-sizes 0.08
     and 0.05), centred under the ankle as the release simulator's foot box,
     its bottom 0.0975 below the ankle and 0.075 thick as the SDF soft-feet
     box (robot-models.md 3.3; pelvis 0.9435 above the sole at q = 0). The
     optical frames have no inertial, as in the release. Units: m, rad, kg,
     kg m^2, N m, rad/s. -->
"""


def main():
    root = Path(__file__).resolve().parent.parent
    for robot, header, joints, links, placeholders, safety, soles, path, expected in [
        ("valkyrie", VALKYRIE_HEADER, VALKYRIE_JOINTS, VALKYRIE_LINKS, VALKYRIE_PLACEHOLDERS, False, {},
         "robots/valkyrie/valkyrie.urdf", (76, 75, 28)),
        ("atlas", ATLAS_HEADER, ATLAS_JOINTS, ATLAS_LINKS, ATLAS_PLACEHOLDERS, True, ATLAS_SOLE_BOXES,
         "robots/atlas/atlas.urdf", (34, 33, 27)),
    ]:
        text, counts = urdf(robot, header, joints, links, placeholders, safety, soles)
        # Links, joints, revolute joints as robot-models.md 2 / 3 state them.
        assert counts == expected, (robot, counts)
        out = root / path
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(text)
        print(f"{path}: {counts[0]} links, {counts[1]} joints, {counts[2]} revolute")


if __name__ == "__main__":
    main()
