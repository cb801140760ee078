# Task spec of the two-robot assembly cell of report RR-1441 section 4.4 (shared by
# cascade.tf and par.tf).
#
# Resources: two PUMA 560 arms, RobotA's gripper, two conveyors, and the LeftHand
# (the report's force-controlled parallel platform; modelled as a lockable fixture
# whose cooperative insertion motion is run by its HAL).
# Arm tasks drive their arm; within one compound task they are in sequence, so no
# resource is driven by two parallel branches. RAinsertInLH (RobotA) and LHinserting
# (LeftHand) run at the same time, as the report intends (4.4.3), on two resources.
#
# Motions are SE(3) tracking tasks with a quintic trajectory and a Newton-type control
# with a constant inertia model and computed gravity (as RT.RA.Motion1, report 4.2.4);
# the post-condition is the target neighbourhood, raised by a target_reached monitor;
# a tracking error beyond its threshold stops the application (type 3). Grasps and
# insertions are sensor-based redundant tasks; a grasp's procedure closes the gripper
# at the end of its approach and the task ends when the proximity sensor sees the
# part; an insertion backs off and retries on a high force (type 1, report 4.4.3) and
# releases the part when done.
rtgen: 1
robots: [ ../robots/puma560.yaml ]

resources:
  RobotA:    { kind: manipulator, robot: puma560 }
  RobotB:    { kind: manipulator, robot: puma560 }
  RAgripper: { kind: gripper }
  BeltA:     { kind: conveyor }
  BeltB:     { kind: conveyor }
  LeftHand:  { kind: fixture }

conditions:
  # sensed by the cell (report 4.4.2)
  BeltAFree:
    kind: cheap
    sensor: BeltA_end_cell          # photoelectric cell at the end of BeltA
  BeltBFree:
    kind: cheap
    sensor: BeltB_end_cell          # photoelectric cell at the end of BeltB
  LHEmpty:
    kind: expensive                 # the LeftHand's force sensor must weigh its load
    procedure: WeighLeftHand
    sensor: LH_weight
  InPlaceForInsertion:
    kind: cheap
    sensor: LH_insertion_cell       # both parts present for the assembly to begin
  AssemblyReady:
    kind: cheap                     # an assembled, unlocked part lies on the LeftHand
    sensor: LH_assembly_cell        # (interlock for RBgripOnLH, see README.md)
  LHForceHigh:
    kind: cheap
    sensor: LH_force                # RE.SE.FI.RO.LH.Force
  RAholding:
    kind: cheap
    sensor: RA_prox                 # RE.SE.FI.RO.RA.Prox: a part is in RobotA's gripper
  RBholding:
    kind: cheap
    sensor: RB_prox                 # RE.SE.FI.RO.RB.Prox
  # computed by the control laws' monitors
  RAatHome:         { kind: computed }
  RAatBeltA:        { kind: computed }
  RAatBeltB:        { kind: computed }
  RAatLH:           { kind: computed }
  RAinserted:       { kind: computed }
  RAforceHigh:      { kind: computed }
  RAtrackingError:  { kind: computed }
  RBatHome:         { kind: computed }
  RBatLH:           { kind: computed }
  RBatInsertPlace:  { kind: computed }
  RBinserted:       { kind: computed }
  RBforceHigh:      { kind: computed }
  RBtrackingError:  { kind: computed }

tasks:
  # ---- BeltA, BeltB -------------------------------------------------------------
  BeltAinit:                        # trivial: the HAL initialises the belt drive
    resource: BeltA

  BeltAcontrol:                     # move the belt ahead until a part reaches its end
    resource: BeltA
    post: [ NOT BeltAFree ]
    control:
      task_function: { kind: conveyor, speed: 0.1 }

  BeltBinit:
    resource: BeltB

  BeltBcontrol:
    resource: BeltB
    post: [ NOT BeltBFree ]
    control:
      task_function: { kind: conveyor, speed: 0.1 }

  # ---- LeftHand -----------------------------------------------------------------
  LHinit:                           # trivial: the HAL re-initialises the platform
    resource: LeftHand

  LHlocking:                        # lock the first part on the platform
    resource: LeftHand
    control:
      task_function: { kind: fixture, action: lock }

  LHinserting:                      # cooperative, compliant insertion with RobotA (HAL)
    resource: LeftHand
    observers:
      - { condition: LHForceHigh, type: 1, handler: LHcomplianceAdjust }

  LHunlocking:
    resource: LeftHand
    control:
      task_function: { kind: fixture, action: unlock }

  # ---- RobotA -------------------------------------------------------------------
  RAinit:                           # go to the home posture: tool down, on the branch every motion of the
                                    # cycle reaches inside the joint limits (q = 0.7854 wrist poses drove
                                    # joint 4 onto its stop on the way to the tool-down poses: SIL run)
    resource: RobotA
    post: [ RAatHome ]
    observers:
      - { condition: RAtrackingError, type: 3 }
    control:
      task_function:
        kind: joint_tracking
        goal: [-0.3947, 1.047744, -3.258289, 0.0, -0.931047, 2.746892]   # tool down above BeltA's end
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
        - { kind: target_reached, tolerance: 0.001, raises: RAatHome }
        - { kind: tracking_error, max: 0.05, raises: RAtrackingError }

  RAmoveToBeltA:
    resource: RobotA
    post: [ RAatBeltA ]
    observers:
      - { condition: RAtrackingError, type: 3 }
    control:
      task_function:
        kind: se3_tracking
        pose: { position: [0.45, -0.35, 0.10], rotation: [1, 0, 0, 3.141592653589793] }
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
        - { kind: target_reached, tolerance: 0.001, raises: RAatBeltA }
        - { kind: tracking_error, max: 0.05, raises: RAtrackingError }

  RAgripOnBeltA:                    # sensor-based grasp of the first part
    resource: RobotA
    pre: [ NOT BeltAFree ]
    post: [ RAholding ]
    observers:
      - { condition: RAtrackingError, type: 3 }
    control:
      task_function:
        kind: redundant
        pose: { position: [0.45, -0.35, 0.02], rotation: [1, 0, 0, 3.141592653589793] }
        alpha: 0.1
        cost: joint_limits
      trajectory: { kind: quintic, duration: 1.5 }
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
        - { kind: tracking_error, max: 0.05, raises: RAtrackingError }

  RAmoveToLH:                       # used twice: with the first part, then with the second
    resource: RobotA
    pre: [ RAholding ]
    post: [ RAatLH ]
    observers:
      - { condition: RAtrackingError, type: 3 }
    control:
      task_function:
        kind: se3_tracking
        pose: { position: [0.40, 0.35, 0.15], rotation: [1, 0, 0, 3.141592653589793] }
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
        - { kind: target_reached, tolerance: 0.001, raises: RAatLH }
        - { kind: tracking_error, max: 0.05, raises: RAtrackingError }

  RAputOnLH:                        # open the gripper over the LeftHand
    resource: RAgripper
    pre: [ LHEmpty ]
    post: [ NOT RAholding ]
    control:
      task_function: { kind: gripper, action: open }

  RAmoveToBeltB:
    resource: RobotA
    pre: [ NOT RAholding ]
    post: [ RAatBeltB ]
    observers:
      - { condition: RAtrackingError, type: 3 }
    control:
      task_function:
        kind: se3_tracking
        pose: { position: [0.50, 0.05, 0.10], rotation: [1, 0, 0, 3.141592653589793] }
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
        - { kind: target_reached, tolerance: 0.001, raises: RAatBeltB }
        - { kind: tracking_error, max: 0.05, raises: RAtrackingError }

  RAgripOnBeltB:                    # sensor-based grasp of the second part
    resource: RobotA
    pre: [ NOT BeltBFree ]
    post: [ RAholding ]
    observers:
      - { condition: RAtrackingError, type: 3 }
    control:
      task_function:
        kind: redundant
        pose: { position: [0.50, 0.05, 0.02], rotation: [1, 0, 0, 3.141592653589793] }
        alpha: 0.1
        cost: joint_limits
      trajectory: { kind: quintic, duration: 1.5 }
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
        - { kind: tracking_error, max: 0.05, raises: RAtrackingError }

  RAinsertInLH:                     # insert the second part into the first, with LHinserting
    resource: RobotA
    post: [ RAinserted ]
    observers:
      - { condition: RAforceHigh, type: 1, handler: RAinsertionBackoff }
      - { condition: RAtrackingError, type: 3 }
    control:
      task_function:
        kind: redundant
        pose: { position: [0.40, 0.35, 0.09], rotation: [1, 0, 0, 3.141592653589793] }
        alpha: 0.1
        cost: joint_limits
      trajectory: { kind: quintic, duration: 2.0 }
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
        - { kind: target_reached, tolerance: 0.0005, raises: RAinserted }
        - { kind: force_threshold, max: 30.0, raises: RAforceHigh }
        - { kind: tracking_error, max: 0.05, raises: RAtrackingError }

  # ---- RobotB -------------------------------------------------------------------
  RBinit:                           # go to the home posture
    resource: RobotB
    post: [ RBatHome ]
    observers:
      - { condition: RBtrackingError, type: 3 }
    control:
      task_function:
        kind: joint_tracking
        goal: [1.232093, 1.179074, -3.46701, 0.0, -0.853657, -1.9095]    # tool down above the insertion place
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
        - { kind: target_reached, tolerance: 0.001, raises: RBatHome }
        - { kind: tracking_error, max: 0.05, raises: RBtrackingError }

  RBmoveToLH:
    resource: RobotB
    post: [ RBatLH ]
    observers:
      - { condition: RBtrackingError, type: 3 }
    control:
      task_function:
        kind: se3_tracking
        pose: { position: [0.40, -0.35, 0.20], rotation: [1, 0, 0, 3.141592653589793] }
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
        - { kind: target_reached, tolerance: 0.001, raises: RBatLH }
        - { kind: tracking_error, max: 0.05, raises: RBtrackingError }

  RBgripOnLH:                       # grasp the assembly once it is done and unlocked
    resource: RobotB
    pre: [ NOT LHEmpty, AssemblyReady ]
    post: [ RBholding ]
    observers:
      - { condition: RBtrackingError, type: 3 }
    control:
      task_function:
        kind: redundant
        pose: { position: [0.40, -0.35, 0.12], rotation: [1, 0, 0, 3.141592653589793] }
        alpha: 0.1
        cost: joint_limits
      trajectory: { kind: quintic, duration: 1.5 }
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
        - { kind: tracking_error, max: 0.05, raises: RBtrackingError }

  RBmoveToInsertPlace:
    resource: RobotB
    pre: [ RBholding ]
    post: [ RBatInsertPlace ]
    observers:
      - { condition: RBtrackingError, type: 3 }
    control:
      task_function:
        kind: se3_tracking
        pose: { position: [0.30, 0.40, 0.10], rotation: [1, 0, 0, 3.141592653589793] }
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
        - { kind: target_reached, tolerance: 0.001, raises: RBatInsertPlace }
        - { kind: tracking_error, max: 0.05, raises: RBtrackingError }

  RBinsertInPlace:                  # put the assembly into the storage unit
    resource: RobotB
    post: [ RBinserted ]
    observers:
      - { condition: RBforceHigh, type: 1, handler: RBinsertionBackoff }
      - { condition: RBtrackingError, type: 3 }
    control:
      task_function:
        kind: redundant
        pose: { position: [0.30, 0.40, 0.04], rotation: [1, 0, 0, 3.141592653589793] }
        alpha: 0.1
        cost: joint_limits
      trajectory: { kind: quintic, duration: 2.0 }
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
        - { kind: target_reached, tolerance: 0.0005, raises: RBinserted }
        - { kind: force_threshold, max: 30.0, raises: RBforceHigh }
        - { kind: tracking_error, max: 0.05, raises: RBtrackingError }
