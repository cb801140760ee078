# Task spec of the contour following application of report RR-1441 section 4.5
# (appendix D for the control law), shared by contour.tf and contour_fatal.tf.
# Robot R1 is a PUMA 560 with a wrist force sensor (RE.SE.FI.RO, object R1.force).
rtgen: 1
robots: [ ../robots/puma560.yaml ]

resources:
  R1: { kind: manipulator, robot: puma560 }

conditions:
  CONTACT_DETECTION:                # contact with the object: the initial contact point
    kind: expensive
    procedure: SENSOR_CONTACT_DETECTION
    sensor: R1_force
  JACOBIAN:                         # |det(de/dq)| below epsilon (OBS.MOD.MON R1.contour.sing)
    kind: computed
  JOINT_LIMIT:                      # a joint is within its threshold of a limit (OBS.VAR)
    kind: computed
  BACK_TO_INITIAL:                  # back at x_d(0): the whole contour has been followed
    kind: computed
  WATCHDOG:                         # elapsed time above maxtime = 10 s (OBS.TF R1.contour.wdog)
    kind: computed
  R1ForceHigh:                      # contact force above a safe bound
    kind: computed
  R1Retracted:
    kind: computed

tasks:
  Approach:                         # guarded move towards the contour until contact
    resource: R1
    post: [ CONTACT_DETECTION ]
    observers:
      - { condition: R1ForceHigh, type: 3 }
    control:
      force_sensor: R1_force        # the wrist force sensor, for the force_threshold monitor
      task_function:
        kind: se3_tracking
        pose: { position: [0.50, 0.00, 0.05], rotation: [1, 0, 0, 3.141592653589793] }
      trajectory: { kind: quintic, duration: 4.0 }
      law:
        kind: newton
        k: 1.0
        mu: 1.0
        G: [100, 100, 100, 100, 100, 100]
        D: [20, 20, 20, 20, 20, 20]
        mass_model: constant
        nonlinear_model: gravity
        model_period: 1
      monitors:
        - { kind: force_threshold, max: 50.0, raises: R1ForceHigh }

  FollowContour:                    # the robot-task object of section 4.5
    resource: R1
    pre: [ CONTACT_DETECTION ]
    post: [ BACK_TO_INITIAL ]
    observers:
      - { condition: JACOBIAN, type: 1, handler: JACOBIAN_PROCESSING }
      - { condition: JOINT_LIMIT, type: 2 }
      - { condition: R1ForceHigh, type: 3 }
    errors: [ WATCHDOG ]
    procedure: CONT_NEW_R1_contour
    control:
      period: 1                     # force control: the fast rate
      force_sensor: R1_force        # sensor S_1: f, base frame (RE.SE.FI.RO R1.force)
      task_function:                # TF.RT.WS.SPE R1.Contour, equations (11)-(30)
        kind: contour_following
        force: 10.0                 # f_d, N
        velocity: 0.02              # v_d, m/s
        direction: [0, 1, 0]        # contouring direction (base frame), projected on the contact plane
        normal_gain: 1.0            # force row of e1: normal_gain (f_n - f_d) / stiffness
        stiffness: 5000.0           # lambda of eq. 13, N/m (estimate)
        normal_filter: 0.1          # s, low-pass of N_c (eqs. 17-19)
        min_force: 1.0              # N: no contact below, N_c held; also CONTACT_DETECTION's threshold
        orientation: hold           # the attitude at the contact point (replaces eqs. 26-30)
      law:                          # CONT.NEW R1.contour, equation (31)
        kind: newton
        k: 1.0
        mu: 1.0
        G: [100, 100, 100, 100, 100, 100]
        D: [20, 20, 20, 20, 20, 20]
        mass_model: diagonal        # M^ = diag(M) ...
        nonlinear_model: none       # l^ = 0
        model_period: 10            # ... with a slow sampling rate
      monitors:
        - { kind: watchdog, max_time: 10.0, raises: WATCHDOG }
        - { kind: singularity, epsilon: 0.001, raises: JACOBIAN }
        - { kind: joint_limits, margin: 0.05, raises: JOINT_LIMIT }
        - { kind: back_to_initial, radius: 0.01, raises: BACK_TO_INITIAL }
        - { kind: force_threshold, max: 50.0, raises: R1ForceHigh }

  Retract:                          # leave the contour, back to a safe pose above it
    resource: R1
    post: [ R1Retracted ]
    control:
      task_function:
        kind: se3_tracking
        pose: { position: [0.50, 0.00, 0.30], rotation: [1, 0, 0, 3.141592653589793] }
      trajectory: { kind: quintic, duration: 3.0 }
      law:
        kind: newton
        k: 1.0
        mu: 1.0
        G: [100, 100, 100, 100, 100, 100]
        D: [20, 20, 20, 20, 20, 20]
        mass_model: constant
        nonlinear_model: gravity
        model_period: 1
      monitors:
        - { kind: target_reached, tolerance: 0.001, raises: R1Retracted }
