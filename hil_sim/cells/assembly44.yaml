# Layout of the two-robot assembly cell of report RR-1441 section 4.4 for the SIL
# bench (docs/sil-cell.md, "The assembly44 layout"). The task spec below is the one
# the firmware is generated from: this file only says where things are. World
# frame: z up, the floor at z = 0, metres and radians.
#
# The numbers follow from the task poses of tasks.yaml (each arm's base frame, the
# wrist centre at the point the tool takes; heights below are in the arms' frames,
# world z = height + 0.67183):
#   - the arms stand as in cell43 (RobotB 0.70 m beside RobotA, both facing +x):
#     RobotA's LeftHand poses [0.40, 0.35, *] and RobotB's [0.40, -0.35, *] are
#     above the same point, world (0.40, 0.35);
#   - part A (a 5 x 5 x 5.5 cm block with a hole) is taken at its centre on BeltA
#     (0.02: BeltA's surface at -0.0075), let go from 0.15 over the LeftHand and
#     rests there with its centre at 0.1025 (the LeftHand's top at 0.075);
#   - part B (a 2 cm cube) is taken at its centre on BeltB (0.02: BeltB's surface
#     at 0.01), brought to 0.15 (its bottom 1 cm above A's top) and inserted to
#     0.09 (RAinsertInLH): its seat is 1.25 cm below A's centre, its bottom on the
#     hole's 5 mm floor;
#   - RobotB takes the assembly at 0.12 (RBgripOnLH), 1.75 cm above A's centre
#     (1 cm below its top): the assembly's grip point; its insertion pose
#     [0.30, 0.40, 0.04] is the storage place, world (0.30, 1.10, 0.71183).
# BeltB comes from +x (a belt along y = 0.05 from -x would run through RobotA's
# pedestal). Both arms start at RAinit's / RBinit's goal (the spec's home: tool down,
# on the forward branch, as cell43's initial configurations).
rtgen_cell: 1
tasks: ../../plans/assembly44/tasks.yaml

physics:
  step: 0.001
  erp: 0.02                # as cell43 (docs/sil-cell.md, "Integrator")
  cfm: 1.0e-10
  min_link_mass: 0.1
  inertia: physical

arms:
  RobotA:
    base: { position: [0.0, 0.0, 0.67183], yaw: 0.0 }
    initial_q: [-0.3947, 1.047744, -3.258289, 0.0, -0.931047, 2.746892]   # RAinit's goal: tool down above BeltA's end
    tool: [0.0, 0.0, 0.0]
    grasp_tolerance: 0.01
    grasp_speed: 0.01
    link_radius: 0.04
    gripper: RAgripper
  RobotB:
    base: { position: [0.0, 0.70, 0.67183], yaw: 0.0 }
    initial_q: [1.232093, 1.179074, -3.46701, 0.0, -0.853657, -1.9095]    # RBinit's goal: tool down above the insertion place
    tool: [0.0, 0.0, 0.0]
    grasp_tolerance: 0.01
    grasp_speed: 0.01
    link_radius: 0.04
    release_at: InsertPlace

conveyors:
  BeltA:
    from: [-0.55, -0.35]
    to: [0.475, -0.35]       # end stop face: A's centre at x = 0.45
    top: 0.66433
    width: 0.10
    end_stop_height: 0.015
  BeltB:
    from: [1.30, 0.05]
    to: [0.49, 0.05]         # runs along -x; end stop face: B's centre at x = 0.50
    top: 0.68183
    width: 0.06
    end_stop_height: 0.015

fixtures:
  LeftHand: { position: [0.40, 0.35, 0.74683], size: [0.06, 0.06, 0.74683] }

places:
  InsertPlace: { position: [0.30, 1.10, 0.71183], tolerance: 0.005 }

parts:
  A: { count: 3, size: [0.05, 0.05, 0.055], mass: 0.04, belt: BeltA, first: 0.25, spacing: 0.18 }
  B: { count: 3, size: [0.02, 0.02, 0.02], mass: 0.02, belt: BeltB, first: 0.25, spacing: 0.12 }

assemblies:
  asm: { base: A, insert: B, fixture: LeftHand, seat: [0.0, 0.0, -0.0125], grip: [0.0, 0.0, 0.0175], tolerance: 0.004 }

sensors:
  BeltA_end_cell:    { kind: photocell, belt: BeltA, from_end: 0.002, height: 0.01 }
  BeltB_end_cell:    { kind: photocell, belt: BeltB, from_end: 0.002, height: 0.01 }
  LH_weight:         { kind: weight, fixture: LeftHand, empty_below: 0.2, filter: 0.01 }   # A weighs 0.39 N
  LH_insertion_cell: { kind: insertion, assembly: asm, reach: 0.005, range: 0.08 }
  LH_assembly_cell:  { kind: assembled, assembly: asm }
  LH_force:          { kind: force, fixture: LeftHand, high_above: 30.0 }
  RA_prox:           { kind: proximity, arm: RobotA }
  RB_prox:           { kind: proximity, arm: RobotB }
