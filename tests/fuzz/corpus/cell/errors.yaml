rtgen_cell: 1
tasks: ../../plans/cell43/tasks.yaml
physics: { step: "0.001", erp: 2.0, inertia: magic }
arms:
  RobotA: { base: { position: [0, 0] }, initial_q: [9, 9, 9, 9, 9, 9], gripper: BeltA, release_at: Nowhere }
  RobotC: { base: { position: [0, 0, 0] }, initial_q: [] }
conveyors:
  BeltA: { from: [0, 0], to: [0.01, 0], top: -1, width: 0 }
parts: { count: 99, belt: BeltZ, spacing: 0.001 }
sensors:
  BeltA_end_cell: { kind: laser, belt: BeltA }
  Weight_sensor: { kind: weight, arm: RobotA }
