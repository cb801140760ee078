#!/usr/bin/env python3
"""Writes a cell43-like SIL JSONL event log for the tests of the SIL tools.

usage: make_fixture_log.py OUT.jsonl [--variant NAME] [--parts N]

The log is scripted, not simulated: BeltA brings the parts one by one (BeltAcontrol),
RobotA grips each on the belt, moves it to the LeftHand, puts it there (RAputOnLH on
RAgripper, when LHempty) and goes back; RobotB moves to the LeftHand, grips the part,
moves to the insert place and inserts it (part_stored). 1 ms ticks, joints of both
arms every 10 ms. Variants:
  good             every rule kept; the run ends with parts_delivered
  grip_before_put  part 2: RAputOnLH is slow and RobotB reacts to its start, so
                   RBgripOnLH starts before RAputOnLH ends
  overlap_robotA   part 2: RAmoveToLH starts 0.4 s before RAgripOnBeltA ends
  fault            a fault after the 2nd part is stored: error, the drive
                   watchdog stops every resource (drive_watchdog, brake_state),
                   mode aborted, every task killed, run_end "stopped"
Every variant starts as a real run does: both arms braked until the first command
releases them at tick 0 (one brake_state record per arm).
"""

import argparse
import bisect
import json
import sys

VARIANTS = ('good', 'grip_before_put', 'overlap_robotA', 'fault')

TICK_S = 0.001
JOINT_PERIOD = 10          # ticks between joints records
BELT = 2000                # ticks for a part to reach the photocell
GRIP = 1500                # RAgripOnBeltA, RBgripOnLH
MOVE = 3000                # every motion
PUT = 500                  # RAputOnLH
INSERT = 2000              # RBinsertInPlace
SLOW_PUT = 6000            # RAputOnLH of part 2 in grip_before_put
EARLY_MOVE = 400           # RAmoveToLH of part 2 starts this early in overlap_robotA

POSES = {
    'RobotA': {'home': [0.0, -0.6, 0.9, 0.0, 0.7, 0.0],
               'belt': [-0.8, -0.3, 1.1, 0.2, 1.0, 0.4],
               'lh': [0.7, -0.1, 0.6, -0.3, 1.3, -0.5]},
    'RobotB': {'home': [0.0, -0.6, 0.9, 0.0, 0.7, 0.0],
               'lh': [-0.6, -0.2, 0.7, 0.3, 1.2, 0.6],
               'insert': [0.9, -0.4, 1.0, -0.2, 0.8, -0.9]},
}
RESOURCES = ('RobotA', 'RobotB', 'RAgripper', 'BeltA')   # in HAL order
DIP = [0.0, 0.15, -0.12, 0.0, 0.1, 0.0]   # joint offset at mid-approach of a grasp


class LogBuilder:
    """Records keyed by tick; stable order within a tick."""

    def __init__(self):
        self.records = []

    def add(self, tick, src, ev, **fields):
        rec = {'t': round(tick * TICK_S, 6), 'tick': tick, 'src': src, 'ev': ev}
        rec.update(fields)
        self.records.append(rec)

    def fw(self, tick, ev, **fields):
        self.add(tick, 'firmware', ev, **fields)

    def cell(self, tick, ev, **fields):
        self.add(tick, 'cell', ev, **fields)

    def runner(self, tick, ev, **fields):
        self.add(tick, 'runner', ev, **fields)

    def cond(self, tick, name, value):
        self.fw(tick, 'cond', name=name, value=value)

    def task(self, t0, t1, task, resource, end='kill'):
        """One activation; end "done+kill" writes a done then a kill at t1."""
        keys = {'exec': task, 'task': task, 'resource': resource}
        self.fw(t0, 'start', **keys)
        for ev in end.split('+'):
            self.fw(t1, ev, **keys)

    def sorted_records(self):
        return sorted(self.records, key=lambda r: r['tick'])


class Arm:
    """Joint waypoints (tick, q); quintic blend between consecutive waypoints."""

    def __init__(self, name, pose):
        self.name = name
        self.ticks = [0]
        self.qs = [list(POSES[name][pose])]

    def waypoint(self, tick, q):
        tick = max(tick, self.ticks[-1] + 1)
        self.ticks.append(tick)
        self.qs.append(list(q))

    def move(self, t0, t1, pose):
        self.waypoint(t0, self.qs[-1])
        self.waypoint(t1, POSES[self.name][pose])

    def approach(self, t0, t1, depth=1.0):
        base = self.qs[-1]
        self.waypoint(t0, base)
        self.waypoint((t0 + t1) // 2, [q + depth * d for q, d in zip(base, DIP)])
        self.waypoint(t1, base)

    def q(self, tick):
        k = bisect.bisect_right(self.ticks, tick)
        if k >= len(self.ticks):
            return self.qs[-1]
        t0, t1 = self.ticks[k - 1], self.ticks[k]
        u = (tick - t0) / (t1 - t0)
        s = u * u * u * (10 - 15 * u + 6 * u * u)
        return [a + s * (b - a) for a, b in zip(self.qs[k - 1], self.qs[k])]


class Cell43:
    """The scripted run: times of each component as the parts go through."""

    def __init__(self, variant, parts):
        self.variant = variant
        self.parts = parts
        self.log = LogBuilder()
        self.arms = {'RobotA': Arm('RobotA', 'home'), 'RobotB': Arm('RobotB', 'home')}
        self.ra_free = 1           # RobotA can grip on the belt from this tick
        self.rb_free = 1           # RobotB can go to the LeftHand from this tick
        self.lh_empty_at = 0       # LeftHand emptied at this tick
        self.stored_at = []

    def part_name(self, i):
        return 'P%d' % (i + 1)

    def run(self):
        self.log.add(0, 'runner', 'run_start', plan='plans/cell43/par.tf',
                     parts=self.parts, clock='lockstep')
        self.log.fw(0, 'mode', mode='running')
        for arm in sorted(self.arms):
            self.log.cell(0, 'brake_state', where=arm, detail='released')
        self.log.cond(0, 'BeltAFree', True)
        self.log.cond(0, 'LHempty', True)
        spawn = 1
        for i in range(self.parts):
            arrived = self.belt(i, spawn)
            lifted, put_start, put_end = self.robot_a(i, arrived)
            self.robot_b(i, put_start, put_end)
            spawn = lifted + 1
        end = self.stored_at[-1] + 1
        self.belt_idle(spawn, end)   # the belt runs on, no part left to bring
        self.log.fw(end, 'mode', mode='terminated')
        self.log.add(end, 'runner', 'run_end', reason='parts_delivered', ticks=end,
                     wall_s=round(end * TICK_S * 0.37, 3))
        return end

    def belt(self, i, spawn):
        part = self.part_name(i)
        arrived = spawn + BELT
        self.log.cell(spawn, 'part_spawned', part=part, where='BeltA')
        self.log.task(spawn, arrived, 'BeltAcontrol', 'BeltA')
        self.log.cell(arrived, 'part_arrived', part=part, where='BeltA')
        self.log.cond(arrived, 'BeltAFree', False)
        return arrived

    def belt_idle(self, spawn, end):
        self.log.fw(spawn, 'start', exec='BeltAcontrol', task='BeltAcontrol',
                    resource='BeltA')

    def robot_a(self, i, arrived):
        """RobotA's cycle for part i; returns (lifted, put_start, put_end) ticks."""
        part, arm, log = self.part_name(i), self.arms['RobotA'], self.log
        g0 = max(arrived, self.ra_free) + 1
        g1 = g0 + GRIP
        log.task(g0, g1, 'RAgripOnBeltA', 'RobotA')
        arm.approach(g0, g1)
        log.cell(g1, 'part_grasped', part=part, where='RobotA')
        log.cond(g1, 'RAholding', True)
        log.cond(g1, 'BeltAFree', True)
        m0 = g1 - EARLY_MOVE if self.broken('overlap_robotA', i) else g1
        log.task(m0, m0 + MOVE, 'RAmoveToLH', 'RobotA', end='done+kill')
        arm.move(m0, m0 + MOVE, 'lh')
        p0 = max(m0 + MOVE, self.lh_empty_at + 1)
        p1 = p0 + (SLOW_PUT if self.broken('grip_before_put', i) else PUT)
        log.task(p0, p1, 'RAputOnLH', 'RAgripper')
        log.cell(p1, 'part_released', part=part, where='RobotA')
        log.cell(p1, 'part_on', part=part, where='LeftHand')
        log.cond(p1, 'RAholding', False)
        log.cond(p1, 'LHempty', False)
        log.task(p1, p1 + MOVE, 'RAmoveToBeltA', 'RobotA', end='done+kill')
        arm.move(p1, p1 + MOVE, 'belt')
        self.ra_free = p1 + MOVE
        return g1, p0, p1

    def robot_b(self, i, put_start, put_end):
        part, arm, log = self.part_name(i), self.arms['RobotB'], self.log
        seen = put_start if self.broken('grip_before_put', i) else put_end
        m0 = max(seen, self.rb_free) + 1
        g0 = m0 + MOVE
        log.task(m0, g0, 'RBmoveToLH', 'RobotB', end='done+kill')
        arm.move(m0, g0, 'lh')
        g1 = g0 + GRIP
        log.task(g0, g1, 'RBgripOnLH', 'RobotB')
        arm.approach(g0, g1)
        log.cell(g1, 'part_grasped', part=part, where='RobotB')
        log.cond(g1, 'RBholding', True)
        log.cond(g1, 'LHempty', True)
        self.lh_empty_at = g1
        i0 = g1 + MOVE
        log.task(g1, i0, 'RBmoveToInsertPlace', 'RobotB', end='done+kill')
        arm.move(g1, i0, 'insert')
        i1 = i0 + INSERT
        log.task(i0, i1, 'RBinsertInPlace', 'RobotB')
        arm.approach(i0, i1, depth=1.5)
        log.cell(i1, 'part_released', part=part, where='RobotB')
        log.cell(i1, 'part_stored', part=part)
        log.cond(i1, 'RBholding', False)
        self.rb_free = i1
        self.stored_at.append(i1)

    def broken(self, variant, i):
        """The variant's fault applies to the second part."""
        return self.variant == variant and i == 1

    def joints(self, end):
        for tick in range(0, end + 1, JOINT_PERIOD):
            for name, arm in self.arms.items():
                self.log.cell(tick, 'joints', resource=name,
                              q=[round(v, 4) for v in arm.q(tick)])


def open_execs(records):
    """{exec: start record} of the activations open at the end of records."""
    opened = {}
    for r in records:
        if r['src'] == 'firmware' and r['ev'] == 'start':
            opened[r['exec']] = r
        elif r['src'] == 'firmware' and r['ev'] in ('kill', 'done'):
            opened.pop(r['exec'], None)
    return opened


def with_fault(records, stored_at):
    """Records cut 1.5 s after the 2nd part_stored, then a fault and the abort."""
    tf = stored_at[1] + 1500
    kept = [r for r in records if r['tick'] < tf and r['ev'] != 'run_end']
    tail = LogBuilder()
    tail.cell(tf, 'fault_injected', detail='RobotB encoder q3 frozen')
    tail.fw(tf + 40, 'error', what='RBtrackingError: tracking error above threshold')
    for resource in RESOURCES:
        tail.runner(tf + 41, 'drive_watchdog', resource=resource, last_command_tick=tf + 36)
    for arm in ('RobotA', 'RobotB'):
        tail.cell(tf + 41, 'brake_state', where=arm, detail='engaged')
    for name, start in sorted(open_execs(kept).items()):
        tail.fw(tf + 41, 'kill', exec=name, task=start['task'],
                resource=start['resource'])
    tail.fw(tf + 41, 'mode', mode='aborted')
    tail.add(tf + 42, 'runner', 'run_end', reason='stopped', ticks=tf + 42,
             wall_s=round((tf + 42) * TICK_S * 0.37, 3))
    return kept + tail.records


def make_records(variant='good', parts=3):
    """The fixture log's records, in tick order."""
    if variant not in VARIANTS:
        raise ValueError('unknown variant %r' % variant)
    cell = Cell43(variant, parts)
    end = cell.run()
    cell.joints(end)
    records = cell.log.sorted_records()
    if variant == 'fault':
        records = with_fault(records, cell.stored_at)
    return records


def write_log(path, variant='good', parts=3):
    with open(path, 'w', encoding='utf-8') as f:
        for rec in make_records(variant, parts):
            f.write(json.dumps(rec, separators=(',', ':')) + '\n')


def main(argv=None):
    ap = argparse.ArgumentParser(description='Write a cell43-like SIL fixture log.')
    ap.add_argument('out')
    ap.add_argument('--variant', default='good', choices=VARIANTS)
    ap.add_argument('--parts', type=int, default=3)
    args = ap.parse_args(argv)
    if args.variant == 'fault' and args.parts < 3:
        ap.error('the fault variant needs --parts 3 or more')
    write_log(args.out, args.variant, args.parts)
    return 0


if __name__ == '__main__':
    sys.exit(main())
