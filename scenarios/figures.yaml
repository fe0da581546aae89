# The thesis' figures, reproduced: what `impnav figures` runs, draws and checks (docs/report.md).
#
# Every run is a scenario file in the folder `scenarios` names (relative to this file),
# scenarios/thesis/<run>.yaml, and the name of its run folder. The manifest sits outside that
# folder, so `impnav run scenarios/thesis/*.yaml` runs every thesis scenario. Checks compare a field of the run's summary.json (docs/outputs.md) with a value or
# with a field of another run. The thresholds turn the thesis' words (docs/thesis-results.md)
# into numbers; the thesis' times depend on start and target points it did not
# print, so they are sanity ranges, not exact bars.
title: "impnav: the thesis' figures, reproduced"
scenarios: thesis
figures:
  # ------------------------------------------------------------------ chapter 3: impedance control
  - id: fig3_1_1
    figures: "3.1.1–3.1.2"
    title: "Impedance control, 2-DOF arm: a straight line"
    caption: "planar2; K = 4 N/m, B = 4 N/(m/s), Kc = 0, Ko = 0"
    claim: "Straight-line path from I to D, no overshoot or oscillation, the target reached within about 3.5 s."
    runs: [fig3_1_1]
    checks:
      - {metric: reached, op: "==", value: true}
      - {metric: time_to_reach, op: "<=", value: 6.0, note: "about 3.5 s in the thesis"}
      - {metric: max_path_deviation, op: "<", value: 0.001, note: "straight line"}
      - {metric: overshoot, op: "<", value: 0.0005, note: "no overshoot"}
      - {metric: torque_limit_exceeded, op: "==", value: false}

  - id: fig3_1_3
    figures: "3.1.3–3.1.4"
    title: "Impedance control, 3-DOF arm: a straight line in space"
    caption: "elbow3; K = 4 N/m, B = 4 N/(m/s), W = 0, Kq = 10 N/(rad/s)"
    claim: "A straight line in 3-D (and straight projections), the target reached within about 3.5 s, no oscillation."
    runs: [fig3_1_3]
    checks:
      - {metric: reached, op: "==", value: true}
      - {metric: time_to_reach, op: "<=", value: 6.0, note: "about 3.5 s in the thesis"}
      - {metric: max_path_deviation, op: "<", value: 0.001, note: "straight line"}
      - {metric: overshoot, op: "<", value: 0.0005, note: "no oscillation"}

  - id: fig3_1_5
    figures: "3.1.5–3.1.6"
    title: "Joint-space PD control, 2-DOF arm: a curved path"
    caption: "planar2; joint-space PD, Kp = 4, Kv = 4; target joints from inverse kinematics; same start and target as 3.1.1"
    claim: "Reaches the target, but each joint moves on its own: a visibly curved path; torques somewhat higher than with impedance control (3.1.1)."
    runs:
      - {run: fig3_1_5, label: "joint PD (3.1.5)"}
      - {run: fig3_1_1, label: "impedance (3.1.1)"}
    overlay: true
    checks:
      - {run: fig3_1_5, metric: reached, op: "==", value: true}
      - {run: fig3_1_5, metric: max_path_deviation, op: ">", value: 0.005, note: "visibly curved"}
      - run: fig3_1_5
        metric: max(max_abs_torque)
        op: ">"
        value: {run: fig3_1_1, metric: max(max_abs_torque)}
        note: "torques higher than with impedance control"

  - id: fig3_4_1
    figures: "3.4.1–3.4.2"
    title: "Torque limits: (a) no scheme, (b) Cartesian Rescaling"
    caption: "planar2; impedance, torque limits 3.0 and 1.4 N m; (a) saturation: none (the actuators clip), (b) saturation: rescale"
    claim: "(a) A limit is hit and the path bends; (b) the torques stay within their limits and the path stays straight."
    runs:
      - {run: fig3_4_1a, label: "(a) no scheme"}
      - {run: fig3_4_1b, label: "(b) Cartesian Rescaling"}
    overlay: true
    checks:
      - {run: fig3_4_1a, metric: flags_count.saturated, op: ">", value: 0, note: "(a) an actuator saturates"}
      - {run: fig3_4_1a, metric: max_path_deviation, op: ">", value: 0.002, note: "(a) the path bends"}
      - {run: fig3_4_1b, metric: torque_limit_exceeded, op: "==", value: false, note: "(b) within the limits"}
      - {run: fig3_4_1b, metric: flags_count.rescaled, op: ">", value: 0, note: "(b) the rescaling acted"}
      - {run: fig3_4_1b, metric: max_path_deviation, op: "<", value: 0.001, note: "(b) straight"}
      - {run: fig3_4_1b, metric: reached, op: "==", value: true}

  - id: fig3_5_1
    figures: "3.5.1"
    title: "A target moving on a straight line"
    caption: "K = 4 N/m, B = 4 N/(m/s); target moving at constant velocity from D0"
    claim: "The target is intercepted (at D1)."
    runs: [fig3_5_1]
    checks:
      - {metric: reached, op: "==", value: true, note: "intercepted"}
      - {metric: max_tracking_error_last_period, op: "<", value: 0.002}

  - id: fig3_5_2
    figures: "3.5.2"
    title: "A target on a circle, slowly (ω = 0.3 rad/s)"
    caption: "K = 4 N/m, B = 4 N/(m/s), circle of radius 0.04 m, ω = 0.3 rad/s"
    claim: "Intercepted: the tracking error falls to about a millimetre."
    runs: [fig3_5_2]
    checks:
      - {metric: max_tracking_error_last_period, op: "<", value: 0.002, note: "about a millimetre"}
      - {metric: reached, op: "==", value: true, note: "intercepted: within the 2 mm tolerance to the end"}
      - {metric: max_tracking_error_last_period, op: ">", value: 0.000836, note: "r ω²/|K − ω² + iBω| = 0.88 mm, −5 %"}
      - {metric: max_tracking_error_last_period, op: "<", value: 0.000924, note: "r ω²/|K − ω² + iBω| = 0.88 mm, +5 %"}

  - id: fig3_5_3
    figures: "3.5.3"
    title: "A target on a circle, fast (ω = 3 rad/s)"
    caption: "K = 4 N/m, B = 4 N/(m/s), circle of radius 0.04 m, ω = 3 rad/s"
    claim: "Never intercepted: ω is above the 2 rad/s natural frequency of K = 4, M = 1."
    runs: [fig3_5_3]
    checks:
      - {metric: reached, op: "==", value: false}
      - {metric: max_tracking_error_last_period, op: ">", value: 0.01, note: "lags by centimetres"}
      - {metric: max_tracking_error_last_period, op: ">", value: 0.02635, note: "r ω²/|K − ω² + iBω| = 27.7 mm, −5 %"}
      - {metric: max_tracking_error_last_period, op: "<", value: 0.02913, note: "r ω²/|K − ω² + iBω| = 27.7 mm, +5 %"}

  # ---------------------------------------------------------------- chapter 4: obstacle avoidance
  - id: fig4_2_2
    figures: "4.2.2–4.2.3"
    title: "2-DOF arm goes around a circular obstacle"
    caption: "planar2; K = 4 N/m, B = 4 N/(m/s), R = 0.1 m, Ko = 500 N/m, Bo = 20 N/(m/s), Kc = 0, Kq = 0"
    claim: "Goes around the obstacle without touching it and reaches the target (about 11 s); joints within their limits."
    runs: [fig4_2_2]
    checks:
      - {metric: reached, op: "==", value: true}
      - {metric: min_clearance, op: ">", value: 0.0, note: "never touches it"}
      - {metric: max_joint_limit_excursion, op: "==", value: 0.0, note: "joints within their limits"}
      - {metric: time_to_reach, op: "<=", value: 20.0, note: "about 11 s in the thesis"}

  - id: fig4_2_4
    figures: "4.2.4–4.2.5"
    title: "3-DOF arm goes around a sphere"
    caption: "elbow3; K = 4 N/m, B = 4 N/(m/s), R = 0.05 m, W = 0, Ko = 5000 N/m, Bo = 0, Kq = 10; sphere (0.4, 0, 0.25), radius 0.05 m"
    claim: "Avoids the sphere and reaches the target (about 8 s); minor oscillation just before the avoidance; joints within their limits."
    runs: [fig4_2_4]
    checks:
      - {metric: reached, op: "==", value: true}
      - {metric: min_clearance, op: ">", value: 0.0}
      - {metric: max_joint_limit_excursion, op: "==", value: 0.0}
      - {metric: time_to_reach, op: "<=", value: 15.0, note: "about 8 s in the thesis"}

  - id: fig4_3_1
    figures: "4.3.1"
    title: "A trap between two obstacles, no repulsive damping"
    caption: "planar2; obstacles at (0.38, 0.04) and (0.48, 0.04), radius 0.05 m each; R = 0.1 m, Ko = 500 N/m, Bo = 0"
    claim: "Trapped: oscillates and settles at a local equilibrium E, never reaches the target."
    runs: [fig4_3_1]
    checks:
      - {metric: reached, op: "==", value: false}
      - {metric: final_error, op: ">", value: 0.1, note: "stays at E, far from the target (Kc = 0: no navigation, so trap_detected stays false)"}
      - {metric: min_clearance, op: ">", value: 0.0}

  - id: fig4_3_2
    figures: "4.3.2–4.3.3"
    title: "The same trap with repulsive damping, compared"
    caption: "as 4.3.1 with Bo = 20 N/(m/s); 4.3.3 compares x(t) of 4.3.1 (curve a) and 4.3.2 (curve b)"
    claim: "Settles at E without overshoot; the damped run is the calmer of the two."
    runs:
      - {run: fig4_3_1, label: "(a) Bo = 0"}
      - {run: fig4_3_2, label: "(b) Bo = 20"}
    overlay: true
    checks:
      - {run: fig4_3_2, metric: reached, op: "==", value: false}
      - {run: fig4_3_2, metric: final_error, op: ">", value: 0.1, note: "stays at E, far from the target"}
      - {run: fig4_3_2, metric: min_clearance, op: ">", value: 0.0}
      - run: fig4_3_2
        metric: min_clearance
        op: ">"
        value: {run: fig4_3_1, metric: min_clearance, scale: 2.0}
        note: "without damping the tool overshoots E toward the obstacles; with Bo = 20 it does not"
      - run: fig4_3_2
        metric: final_error
        op: "<"
        value: {run: fig4_3_1, metric: final_error, scale: 1.01}
        note: "both settle at the same equilibrium E"
      - run: fig4_3_2
        metric: final_error
        op: ">"
        value: {run: fig4_3_1, metric: final_error, scale: 0.99}
        note: "both settle at the same equilibrium E"
      - run: fig4_3_1
        metric: path_length
        op: ">"
        value: {run: fig4_3_2, metric: path_length}
        note: "the undamped run oscillates: a longer path to the same equilibrium"

  - id: fig4_3_4
    figures: "4.3.4–4.3.5"
    title: "3-DOF arm and a sphere, with repulsive damping"
    caption: "elbow3; K = 4 N/m, B = 4 N/(m/s), R = 0.05 m, W = 0, Kq = 10, Ko = 5000 N/m, Bo = 10 N/(m/s); sphere (0.4, 0, 0.25), radius 0.05 m"
    claim: "Avoids the sphere and reaches the target (about 15 s) with no oscillation."
    runs: [fig4_3_4]
    checks:
      - {metric: reached, op: "==", value: true}
      - {metric: min_clearance, op: ">", value: 0.0}
      - {metric: time_to_reach, op: "<=", value: 25.0, note: "about 15 s in the thesis"}

  - id: fig4_4_1
    figures: "4.4.1–4.4.2"
    title: "3-DOF arm within torque limits: Cartesian Rescaling"
    caption: "elbow3; torque limits 14 N m on each joint, saturation: rescale, Kq = 10"
    claim: "A straight line (about 4 s); one joint (joint 3 in the thesis) saturates, the others are recomputed, none exceeds its limit."
    runs: [fig4_4_1]
    checks:
      - {metric: reached, op: "==", value: true}
      - {metric: max_path_deviation, op: "<", value: 0.002, note: "straight line"}
      - {metric: flags_count.rescaled, op: ">", value: 0, note: "a joint reached its limit"}
      - {metric: torque_limit_exceeded, op: "==", value: false, note: "none exceeds its limit"}
      - {metric: max(max_abs_torque), op: "<=", value: 14.0}
      - {metric: time_to_reach, op: "<=", value: 8.0, note: "about 4 s in the thesis"}

  - id: fig4_5_2
    figures: "4.5.2–4.5.3"
    title: "Coastal Navigation Scheme leaves the trap"
    caption: "planar2; as 4.3.2 with the Coastal Navigation Scheme, Kc = 4 N/m"
    claim: "Leaves the trap and reaches the target (about 8 s)."
    runs: [fig4_5_2]
    checks:
      - {metric: trap_detected, op: "==", value: true}
      - {metric: navigation_time, op: ">", value: 0.0}
      - {metric: reached, op: "==", value: true}
      - {metric: min_clearance, op: ">", value: 0.0}

  - id: fig4_5_5
    figures: "4.5.5–4.5.6"
    title: "Surface Navigation Scheme, a first example"
    caption: "elbow3; sphere (0.4, 0, 0.25), radius 0.08 m; R = 0.05 m, Ko = 5000 N/m, Bo = 10 N/(m/s), Ks = 1"
    claim: "Leaves the trap and reaches the target."
    runs: [fig4_5_5]
    checks:
      - {metric: trap_detected, op: "==", value: true}
      - {metric: navigation_time, op: ">", value: 0.0}
      - {metric: reached, op: "==", value: true}
      - {metric: min_clearance, op: ">", value: 0.0}

  - id: fig4_5_7
    figures: "4.5.7–4.5.8"
    title: "Surface Navigation Scheme around two spheres"
    caption: "elbow3; spheres (0.4, 0, 0.33) and (0.4, 0, 0.27), radius 0.05 m; SNS Ks = 1, Kq = 10"
    claim: "Bypasses both spheres and reaches the target."
    runs: [fig4_5_7]
    checks:
      - {metric: reached, op: "==", value: true}
      - {metric: min_clearance, op: ">", value: 0.0}

  - id: fig4_6_1
    figures: "4.6.1–4.6.2"
    title: "Joint-limit dampers keep the arm in its work volume"
    caption: "planar2; as 4.5.2 with joint-limit dampers Kq = 2 N/(rad/s) and joint limits the undamped path would break; compared with the same scene without dampers"
    claim: "Reaches the target without leaving the work volume; the undamped run of the same scene leaves it."
    runs:
      - {run: fig4_6_1, label: "with dampers (Kq = 2)"}
      - {run: fig4_6_1a, label: "without dampers"}
    overlay: true
    checks:
      - {run: fig4_6_1, metric: reached, op: "==", value: true}
      - {run: fig4_6_1a, metric: max_joint_limit_excursion, op: ">", value: 0.01, note: "the undamped arm leaves the work volume"}
      - run: fig4_6_1
        metric: max_joint_limit_excursion
        op: "<"
        value: {run: fig4_6_1a, metric: max_joint_limit_excursion, scale: 0.5}
        note: "the dampers hold the joints near their limits"
      - {run: fig4_6_1, metric: max_joint_limit_excursion, op: "<", value: 0.1, note: "within a few degrees of the work volume (the damper acts only past a limit)"}
      - {run: fig4_6_1a, metric: reached, op: "==", value: true}

  # ----------------------------------------------------------- chapter 5: robustness of the model
  - id: fig5_0_1
    figures: "5.0.1–5.0.4"
    title: "Controller inertia at 50 % and 150 % of the true one"
    caption: "elbow3; K = 4 N/m, B = 4 N/(m/s), W = 0; compensation.inertia 0.5 (5.0.1) and 1.5 (5.0.3)"
    claim: "50 %: slight overshoot, then stops at the target on a quasi-straight path. 150 %: no overshoot, quasi-straight."
    runs:
      - {run: fig5_0_1, label: "Mx at 50 % (5.0.1)"}
      - {run: fig5_0_3, label: "Mx at 150 % (5.0.3)"}
    overlay: true
    checks:
      - {run: fig5_0_1, metric: reached, op: "==", value: true}
      - {run: fig5_0_1, metric: overshoot, op: ">", value: 0.0, note: "slight overshoot"}
      - {run: fig5_0_1, metric: max_path_deviation, op: "<", value: {run: fig5_0_1, metric: path_length, scale: 0.1}, note: "quasi-straight: within 10 % of the move's length"}
      - {run: fig5_0_3, metric: reached, op: "==", value: true}
      - {run: fig5_0_3, metric: overshoot, op: "<", value: 0.0005, note: "no overshoot"}
      - {run: fig5_0_3, metric: max_path_deviation, op: "<", value: {run: fig5_0_3, metric: path_length, scale: 0.1}, note: "quasi-straight: within 10 % of the move's length"}
      - run: fig5_0_1
        metric: overshoot
        op: ">"
        value: {run: fig5_0_3, metric: overshoot}

  - id: fig5_0_5
    figures: "5.0.5–5.0.6"
    title: "No centrifugal and Coriolis compensation"
    caption: "elbow3; K = 4 N/m, B = 4 N/(m/s), W = 0, Kq = 5; compensation.coriolis false"
    claim: "Reaches the target, not on a straight line."
    runs: [fig5_0_5]
    checks:
      - {metric: reached, op: "==", value: true}
      - {metric: max_path_deviation, op: ">", value: 0.001, note: "not a straight line"}
      - metric: max_path_deviation
        op: ">"
        value: {run: fig3_1_3, metric: max_path_deviation, scale: 10.0}
        note: "ten times the deviation of the fully compensated run on the same points (3.1.3)"

  - id: fig5_0_7
    figures: "5.0.7–5.0.8"
    title: "No gravity compensation"
    caption: "elbow3; K = 4 N/m, B = 4 N/(m/s), Kq = 5, W = 0; caption points P = (0.5, 0.3, 0.35) m (start; out of reach by 4.6 mm, so pulled 1 cm toward the shoulder: (0.492, 0.295, 0.347)) and H = (0.3, 0.2, 0.25) m (target); compensation.gravity false"
    claim: "Never reaches the target."
    runs: [fig5_0_7]
    checks:
      - {metric: reached, op: "==", value: false}
      - {metric: final_error, op: ">", value: 0.01, note: "sags away from the target"}

  - id: fig5_0_9
    figures: "5.0.9–5.0.10"
    title: "Friction in the arm, not compensated"
    caption: "elbow3; K = 4 N/m, B = 4 N/(m/s), W = 0, friction v = 0.1, c = 0, Kq = 5; compensation.friction false"
    claim: "Reaches the target, not on a straight line."
    runs: [fig5_0_9]
    checks:
      - {metric: reached, op: "==", value: true}
      - {metric: max_path_deviation, op: ">", value: 0.001, note: "not a straight line"}
      - metric: max_path_deviation
        op: ">"
        value: {run: fig3_1_3, metric: max_path_deviation, scale: 10.0}
        note: "ten times the deviation of the fully compensated run on the same points (3.1.3)"

  - id: fig5_0_11
    figures: "5.0.11–5.0.12"
    title: "Avoiding a sphere with uncompensated friction"
    caption: "elbow3; as 4.3.4 plus friction c = 0.05 N m, v = 0.05 N m/(rad/s), not compensated"
    claim: "Avoids the obstacle and reaches the target, less smoothly."
    runs:
      - {run: fig5_0_11, label: "friction not compensated (5.0.11)"}
      - {run: fig4_3_4, label: "no friction (4.3.4)"}
    overlay: true
    checks:
      - {run: fig5_0_11, metric: reached, op: "==", value: true}
      - {run: fig5_0_11, metric: min_clearance, op: ">", value: 0.0}

  - id: conclusions_dt
    figures: "6.0 (conclusions)"
    title: "A shorter sampling time gives a straighter path"
    caption: "the 5.0.5 case (no Coriolis compensation) at dt = 1 ms, 4 ms and 16 ms"
    claim: "When some terms are not compensated, a shorter sampling time gives a straighter path."
    runs:
      - {run: fig5_0_5_dt0_001, label: "dt = 1 ms"}
      - {run: fig5_0_5, label: "dt = 4 ms"}
      - {run: fig5_0_5_dt0_016, label: "dt = 16 ms"}
    overlay: true
    checks:
      - {run: fig5_0_5_dt0_001, metric: reached, op: "==", value: true}
      - {run: fig5_0_5_dt0_016, metric: reached, op: "==", value: true}
      - run: fig5_0_5_dt0_001
        metric: max_path_deviation
        op: "<="
        value: {run: fig5_0_5, metric: max_path_deviation}
      - run: fig5_0_5
        metric: max_path_deviation
        op: "<="
        value: {run: fig5_0_5_dt0_016, metric: max_path_deviation}
