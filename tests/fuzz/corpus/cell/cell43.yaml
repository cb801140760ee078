# Layout of the assembly cell of report RR-1441 sections 4.2.3 / 4.3 for the SIL
# bench (docs/sil-cell.md). The task spec below is the one the firmware is
# generated from: this file only says where things are. World frame: z up, the
# floor at z = 0, metres and radians.
#
# The numbers follow from the task poses of tasks.yaml, which are in each arm's own
# base frame and put the wrist centre (DH frame 6) at the part's centre (tool: 0,
# see below):
#   - both PUMA 560 stand on their 0.67183 m pedestal (frame 0 is at the shoulder),
#     RobotB 0.70 m beside RobotA, both facing +x: then RobotA's LeftHand pose
#     [0.40, 0.35, 0.15] and RobotB's grip pose [0.40, -0.35, 0.12] are above the
#     same point, world (0.40, 0.35);
#   - RobotA grasps at [0.45, -0.35, 0.02]: a 0.02 m high part's centre is there
#     when the belt's surface is 0.01 above the shoulder, and its discharge end
#     stop at x = 0.47 puts a 0.04 m long part's centre at x = 0.45; the belt runs
#     along +x, so RAmoveToLH (-x, +y, up) carries the part away from the end stop;
#   - the LeftHand's top is at 0.11 in RobotB's frame: a part resting on it has its
#     centre at RobotB's grip height 0.12; RobotA lets it go from 0.15, 3 cm
#     higher. That 3 cm is also all the room RobotA has when it waits over the
#     LeftHand with the next part while the previous one is still there
#     (RAmoveToLH, then WHEN(LHempty, RAputOnLH)): the parts must be flatter than
#     that, hence 0.02 m (a 0.04 m cube would push the waiting part off the hand);
#   - RobotB's insertion pose [0.30, 0.40, 0.04] is world (0.30, 1.10, 0.71183):
#     the place that takes the part from RobotB, which has no gripper resource.
# Initial configurations: on the arms' "forward" branch (shoulder in front, elbow
# q3 near -pi), through which every motion of the cycle stays inside the joint
# limits. (The branch q = [2.147, 2.013, 0.342, 0, 0.804, 0] also reaches the belt
# with the tool down, but RAmoveToLH would then need joint 1 beyond its 160 deg
# stop.) RobotA starts at RAmoveToBeltA's goal, above the belt's end, RobotB at
# RBmoveToInsertPlace's goal.
rtgen_cell: 1
tasks: ../../plans/cell43/tasks.yaml

physics:
  step: 0.001              # s, dWorldStep
  erp: 0.02                # joint drift correction: 0.2 (ODE's default) bends the arm's
                           # accelerations by ~0.6 % (docs/sil-cell.md, "Dynamics agreement")
  cfm: 1.0e-10
  min_link_mass: 0.1       # kg for PUMA link 1 (published mass 0; its COM is on joint 1's axis)
  inertia: physical        # repair inertias that break the triangle inequality (link 3)

arms:
  RobotA:
    base: { position: [0.0, 0.0, 0.67183], yaw: 0.0 }
    initial_q: [-0.394700, 1.047744, -3.258289, 0.0, -0.931047, 2.746892]   # wrist at [0.45, -0.35, 0.10], tool down
    # The grasps are position-only redundant tasks on the wrist centre (the PUMA's
    # wrist joints do not move it, and the secondary cost turns them): a tool
    # offset would move the tool point where the firmware does not look.
    tool: [0.0, 0.0, 0.0]
    grasp_tolerance: 0.01    # the gripper closes at the end of the approach: within 1 cm ...
    grasp_speed: 0.01        # ... and slower than 1 cm/s
    link_radius: 0.04
    gripper: RAgripper
  RobotB:
    base: { position: [0.0, 0.70, 0.67183], yaw: 0.0 }
    initial_q: [1.232093, 1.179074, -3.467010, 0.0, -0.853657, -1.909500]   # wrist at [0.30, 0.40, 0.10], tool down
    tool: [0.0, 0.0, 0.0]
    grasp_tolerance: 0.01
    grasp_speed: 0.01
    link_radius: 0.04
    release_at: InsertPlace

conveyors:
  BeltA:
    from: [-0.55, -0.35]
    to: [0.47, -0.35]        # discharge end: the end stop's face
    top: 0.68183
    width: 0.10
    thickness: 0.05
    max_speed: 0.5           # m/s
    speed_scale: 1.0         # BeltAcontrol's 0.1 m/s is the surface speed
    end_stop_height: 0.015

fixtures:
  # Top face centre; a 6 cm square column standing on the floor (small: RobotB's
  # RBmoveToInsertPlace starts level with the hand's top and goes down, dragging
  # the part over the edge).
  LeftHand: { position: [0.40, 0.35, 0.78183], size: [0.06, 0.06, 0.78183] }

places:
  InsertPlace: { position: [0.30, 1.10, 0.71183], tolerance: 0.005 }

parts:
  count: 4
  size: [0.04, 0.04, 0.02]   # along the belt, across, height
  mass: 0.04                 # kg: a plastic block (a heavier payload sags the gravity-only laws)
  belt: BeltA
  first: 0.25                # part1's centre 0.25 m before the end: 2.28 s at 0.1 m/s to the beam
  spacing: 0.18
  friction: 0.8

sensors:
  BeltA_end_cell: { kind: photocell, belt: BeltA, from_end: 0.002, height: 0.01 }
  Weight_sensor:  { kind: weight, fixture: LeftHand, empty_below: 0.2, filter: 0.01 }   # a part weighs 0.39 N
  RA_prox:        { kind: proximity, arm: RobotA }
  RB_prox:        { kind: proximity, arm: RobotB }
