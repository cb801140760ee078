rtgen_cell: 1
tasks: ../../plans/assembly44/tasks.yaml
arms:
  RobotA: { base: { position: [0, 0, 0.67] }, initial_q: [0, 0.78, -2.35, 0, 0.78, 0], gripper: RAgripper }
  RobotB: { base: { position: [0, 0.7, 0.67] }, initial_q: [0, 0.78, -2.35, 0, 0.78, 0], release_at: P }
conveyors:
  BeltA: { from: [-0.5, -0.35], to: [0.47, -0.35], top: 0.66, width: 0.1 }
  BeltB: { from: [1.3, 0.05], to: [0.51, 0.05], top: 0.68, width: 0.06 }
fixtures:
  LeftHand: { position: [0.4, 0.35, 0.75], size: [0.06, 0.06, 0.75] }
places:
  P: { position: [0.3, 1.1, 0.71] }
parts:
  A: { count: 1, belt: BeltA }
  B: { count: 1, belt: BeltB }
  asm: { count: 0, belt: BeltA }
assemblies:
  asm: { base: A, insert: A, fixture: Nowhere, seat: [0, 0] }
sensors:
  BeltA_end_cell:    { kind: photocell, belt: BeltA }
  BeltB_end_cell:    { kind: photocell, belt: BeltB }
  LH_weight:         { kind: weight, fixture: LeftHand }
  LH_insertion_cell: { kind: insertion, assembly: asm, range: -1 }
  LH_assembly_cell:  { kind: assembled, fixture: LeftHand }
  LH_force:          { kind: force, fixture: LeftHand, empty_below: 3 }
  RA_prox:           { kind: proximity, arm: RobotA }
  RB_prox:           { kind: proximity, arm: RobotB }
