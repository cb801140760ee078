#!/usr/bin/env python3
"""SIL scenarios for CTest: real firmware and cell processes on real Cyclone DDS.

    sil_scenario.py SCENARIO --build BUILD_DIR --domain N --out DIR

Each scenario runs hil_sim/runner/sil_run.sh (firmware + cell processes on DDS
domain N, loopback) one or more times and asserts on the JSONL event logs what
issue 5 asks: parts delivered and the section 4.3.1 property for the PAR and
CASCADE plans, identical logs for two lock-step runs, and for every fault that it
was detected, handled as the plan says (observer types, the drives' watchdog)
and that no part was lost. Exit status 0 when every assertion holds; the
failures are printed one per line.
"""
import argparse
import collections
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, '..', '..'))
sys.path.insert(0, os.path.join(ROOT, 'hil_sim', 'tools'))
import sil_log  # noqa: E402

LAYOUT = os.path.join(ROOT, 'hil_sim', 'cells', 'cell43.yaml')
LAYOUT_44 = os.path.join(ROOT, 'hil_sim', 'cells', 'assembly44.yaml')
PLACES = {'BeltA', 'BeltB', 'RobotA', 'RobotB', 'LeftHand', 'stored', 'removed'}
ARMS = ('RobotA', 'RobotB')
RESOURCES_43 = ('RobotA', 'RobotB', 'RAgripper', 'BeltA')   # HAL order
DRIVE_TIMEOUT_TICKS = 5


class Failures:
    def __init__(self):
        self.messages = []

    def check(self, ok, message):
        if not ok:
            self.messages.append(message)
        return ok


# One session: its parsed log, the log's path, what the cell process printed.
Run = collections.namedtuple('Run', 'log path stdout')


def run(args, app, name, cell_args, failures, expect_status=0, layout=LAYOUT):
    log = os.path.join(args.out, name + '.jsonl')
    command = ['bash', os.path.join(ROOT, 'hil_sim', 'runner', 'sil_run.sh'), args.build, app, layout,
               str(args.domain), '--log', log, '--quiet'] + cell_args
    print('$ ' + ' '.join(command), flush=True)
    done = subprocess.run(command, cwd=ROOT, stdout=subprocess.PIPE, text=True)
    print(done.stdout, end='', flush=True)
    failures.check(done.returncode == expect_status, '%s: exit status %d, expected %d' % (
        name, done.returncode, expect_status))
    return Run(sil_log.read_log(log), log, done.stdout)


def wall_seconds(stdout):
    """The wall time the cell process reports in its summary line."""
    match = re.search(r'in ([0-9.]+) s wall', stdout)
    return float(match.group(1)) if match else None


def records(log, src, ev):
    return [r for r in log if r['src'] == src and r['ev'] == ev]


def run_end(log):
    ends = records(log, 'runner', 'run_end')
    return ends[-1] if ends else {}


def final_parts(log):
    parts = records(log, 'cell', 'parts')
    return parts[-1]['parts'] if parts else []


def check_nothing_lost(log, failures, name):
    spawned = {r['part'] for r in records(log, 'cell', 'part_spawned')}
    where = {p['part']: p['where'] for p in final_parts(log)}
    assemblies = {part for part in where if part.startswith('asm')}
    failures.check(spawned and set(where) - assemblies == spawned, '%s: parts at the end %s, spawned %s' % (
        name, sorted(where), sorted(spawned)))
    for part, place in sorted(where.items()):
        failures.check(place in PLACES, '%s: %s ended on %s' % (name, part, place))


def brake_states(log):
    return [(r['tick'], r['where'], r['detail']) for r in records(log, 'cell', 'brake_state')]


def check_brakes_released_once(log, failures, name):
    """A run that keeps its link: no drive_watchdog record, and the arms' brakes
    change once, released by the first command at tick 0 (no start-up flip-flop)."""
    failures.check(not records(log, 'runner', 'drive_watchdog'), '%s: drive_watchdog records %s' % (
        name, records(log, 'runner', 'drive_watchdog')))
    expected = [(0, arm, 'released') for arm in ARMS]
    failures.check(brake_states(log) == expected, '%s: brake_state records %s, expected %s' % (
        name, brake_states(log), expected))


def check_plan_properties(log, failures, name, parts):
    for result in (sil_log.check_put_before_grip(log), sil_log.check_no_overlap_per_resource(log),
                   sil_log.check_parts_accounted(log, parts)):
        failures.check(result.ok, '%s: %s: %s' % (name, result.name, '; '.join(result.problems)))


def condition_raised(log, condition):
    return [r for r in records(log, 'firmware', 'cond') if r['name'] == condition and r['value']]


def check_stopped_by(log, failures, name, condition, before_s=None):
    """The plan's type-3 observer on `condition` stopped the application."""
    raised = condition_raised(log, condition)
    if not failures.check(raised, '%s: %s was never raised' % (name, condition)):
        return
    aborted = [r for r in records(log, 'firmware', 'mode') if r['mode'] == 'aborted']
    failures.check(aborted and aborted[0]['t'] >= raised[0]['t'],
                   '%s: the application did not abort after %s' % (name, condition))
    failures.check(any('ERROR' in r['what'] for r in records(log, 'firmware', 'error')),
                   '%s: no ERROR from the automaton' % name)
    failures.check(run_end(log).get('reason') == 'stopped', '%s: run ended by %s' % (name, run_end(log).get('reason')))
    if before_s is not None:
        failures.check(raised[0]['t'] <= before_s, '%s: %s raised at %.3f s, later than %.3f s' % (
            name, condition, raised[0]['t'], before_s))
    # Nothing starts after the stop.
    if aborted:
        late = [r for r in records(log, 'firmware', 'start') if r['t'] > aborted[0]['t']]
        failures.check(not late, '%s: tasks started after the stop: %s' % (name, late[:3]))


def scenario_parts(args, failures, app):
    log, path, _ = run(args, app, app + '_3parts', ['--parts', '3', '--max-sim-s', '90'], failures)
    failures.check(run_end(log).get('reason') == 'parts_delivered', '%s: run ended by %s' % (
        app, run_end(log).get('reason')))
    failures.check(not records(log, 'firmware', 'error'), '%s: firmware errors %s' % (
        app, records(log, 'firmware', 'error')))
    check_plan_properties(log, failures, app, 3)
    check_nothing_lost(log, failures, app)
    check_brakes_released_once(log, failures, app)
    return path


def scenario_par_and_cascade(args, failures):
    """Both plans deliver; and since their automata behave alike, so do the runs."""
    par = scenario_parts(args, failures, 'cell43_par')
    cascade = scenario_parts(args, failures, 'cell43_cascade')
    with open(par, encoding='utf-8') as a, open(cascade, encoding='utf-8') as b:
        same = a.read().replace('cell43_par', 'APP') == b.read().replace('cell43_cascade', 'APP')
    failures.check(same, 'the PAR and CASCADE runs differ (%s, %s)' % (par, cascade))


def scenario_assembly44(args, failures):
    """Section 4.4, both belts: 2 assemblies stored by each variant; no resource
    runs two tasks at once; every part accounted for (in an assembly or not)."""
    for app in ('assembly44_par', 'assembly44_cascade'):
        log = run(args, app, app + '_2', ['--parts', '2', '--max-sim-s', '120'], failures, layout=LAYOUT_44).log
        failures.check(run_end(log).get('reason') == 'parts_delivered', '%s: run ended by %s' % (
            app, run_end(log).get('reason')))
        stored = [r['part'] for r in records(log, 'cell', 'part_stored')]
        failures.check(len(stored) == 2 and all(p.startswith('asm') for p in stored),
                       '%s: stored %s, expected 2 assemblies' % (app, stored))
        assembled = records(log, 'cell', 'part_assembled')
        failures.check(len(assembled) >= 2, '%s: %d assemblies made' % (app, len(assembled)))
        overlap = sil_log.check_no_overlap_per_resource(log)
        failures.check(overlap.ok, '%s: %s' % (app, '; '.join(overlap.problems)))
        failures.check(not records(log, 'firmware', 'error'), '%s: firmware errors' % app)
        failures.check(not records(log, 'runner', 'drive_watchdog'), '%s: the drive watchdog tripped' % app)
        check_nothing_lost(log, failures, app)


def scenario_identical(args, failures):
    first = run(args, 'cell43_par', 'lockstep_a', ['--parts', '1'], failures).path
    second = run(args, 'cell43_par', 'lockstep_b', ['--parts', '1'], failures).path
    with open(first, 'rb') as a, open(second, 'rb') as b:
        failures.check(a.read() == b.read(), 'two lock-step runs gave different logs (%s, %s)' % (first, second))


def without_fault_records(path):
    with open(path, encoding='utf-8') as f:
        return [line for line in f if '"ev":"fault"' not in line]


def scenario_link_delay(args, failures):
    base = run(args, 'cell43_par', 'delay_baseline', ['--parts', '1'], failures).path
    delayed = run(args, 'cell43_par', 'delay_300us', ['--parts', '1', '--fault', 'link_delay@2:4:300'], failures).path
    failures.check(without_fault_records(base) == without_fault_records(delayed),
                   'a 300 us link delay changed the lock-step run')


def scenario_link_cut(args, failures):
    cut_at = 5.0
    log = run(args, 'cell43_par', 'link_cut', ['--parts', '3', '--fault', 'link_cut@%g:1.5' % cut_at], failures).log
    cut_tick = int(round(cut_at * 1000))
    # Exactly one drive_watchdog record per resource, all at the tick it tripped.
    stops = records(log, 'runner', 'drive_watchdog')
    failures.check([r['resource'] for r in stops] == list(RESOURCES_43),
                   'link_cut: drive_watchdog records for %s' % [r['resource'] for r in stops])
    trip = {r['tick'] for r in stops}
    failures.check(len(trip) == 1 and 0 <= min(trip) - cut_tick <= DRIVE_TIMEOUT_TICKS + 1,
                   'link_cut: drive_watchdog at ticks %s, cut at %d' % (sorted(trip), cut_tick))
    # The arms: released at tick 0, engaged once when the watchdog tripped.
    expected = [(0, arm, 'released') for arm in ARMS] + [(min(trip, default=-1), arm, 'engaged') for arm in ARMS]
    failures.check(brake_states(log) == expected, 'link_cut: brake_state records %s, expected %s' % (
        brake_states(log), expected))
    lost = [r for r in records(log, 'firmware', 'error') if r['what'] == 'link_lost']
    failures.check(lost, 'link_cut: the firmware did not report the lost link')
    failures.check(any(r['mode'] == 'aborted' for r in records(log, 'firmware', 'mode')),
                   'link_cut: the firmware did not stop the application')
    failures.check(run_end(log).get('reason') == 'stopped', 'link_cut: run ended by %s' % run_end(log).get('reason'))
    after = [r for r in records(log, 'firmware', 'start') if r['t'] > cut_at]
    failures.check(not after, 'link_cut: tasks started after the cut: %s' % after[:3])
    check_nothing_lost(log, failures, 'link_cut')


def scenario_real_time(args, failures):
    """The free-running clock: 6 s of the cell in about 6 s of wall time, and the
    plan's first steps near the lock-step run's instants: in real time a command
    takes effect a tick or more after its state, so the cell lags a little."""
    log, _, stdout = run(args, 'cell43_par', 'realtime', ['--clock', 'realtime', '--max-sim-s', '6'], failures,
                 expect_status=4)
    wall = wall_seconds(stdout)
    failures.check(wall is not None and 5.5 <= wall <= 8.0, 'realtime: 6 s simulated took %s s wall' % wall)
    grips = [r for r in records(log, 'firmware', 'start') if r['task'] == 'RAgripOnBeltA']
    failures.check(grips and abs(grips[0]['t'] - 2.256) <= 0.1,
                   'realtime: RAgripOnBeltA started at %s, lock-step at 2.256 s' % (grips[0]['t'] if grips else None))
    failures.check(not records(log, 'firmware', 'error'), 'realtime: errors %s' % records(log, 'firmware', 'error'))
    failures.check(not records(log, 'runner', 'drive_watchdog'), 'realtime: the drive watchdog tripped')


def scenario_fault_stops(args, failures, name, faults, condition, before_s=None):
    fault_args = []
    for fault in faults:
        fault_args += ['--fault', fault]
    log = run(args, 'cell43_par', name, ['--parts', '3'] + fault_args, failures).log
    check_stopped_by(log, failures, name, condition, before_s)
    check_nothing_lost(log, failures, name)
    # The plan's own stop holds the resources: the drive watchdog has nothing to do.
    check_brakes_released_once(log, failures, name)
    return log


SCENARIOS = {
    'par_and_cascade': scenario_par_and_cascade,
    'assembly44': scenario_assembly44,
    'lockstep_identical': scenario_identical,
    'link_delay': scenario_link_delay,
    'realtime_clock': scenario_real_time,
    'link_cut': scenario_link_cut,
    # RobotA's proximity sensor stuck at "empty": the grip never ends; its watchdog (5 s).
    'sensor_stuck': lambda a, f: scenario_fault_stops(a, f, 'sensor_stuck', ['sensor_stuck@1:RA_prox=0'],
                                                       'RAgripTimeout'),
    # The last two parts missing from the belt: BeltAcontrol's watchdog (20 s).
    'part_missing': lambda a, f: scenario_fault_stops(a, f, 'part_missing', ['part_missing@0:part3', 'part_missing@0:part4'],
                                                       'BeltATimeout'),
    # RobotB's shoulder driven into its limit by an external torque beyond its drive's
    # (186 N m) while it moves: the tracking-error observer.
    'joint_push': lambda a, f: scenario_fault_stops(a, f, 'joint_push', ['joint_push@7:RobotB:2:-400:1.0'],
                                                     'RBtrackingError', 8.0),
    # A box in the path of RobotA's forearm towards the LeftHand.
    'obstacle': lambda a, f: scenario_fault_stops(a, f, 'obstacle', ['obstacle@2:0.35,0.0,0.85,0.12,0.12,0.12'],
                                                   'RAtrackingError'),
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('scenario', choices=sorted(SCENARIOS))
    parser.add_argument('--build', required=True)
    parser.add_argument('--domain', type=int, required=True)
    parser.add_argument('--out', required=True)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    failures = Failures()
    SCENARIOS[args.scenario](args, failures)
    for message in failures.messages:
        print('FAIL: ' + message)
    print('%s: %s' % (args.scenario, 'ok' if not failures.messages else '%d failures' % len(failures.messages)))
    return 0 if not failures.messages else 1


if __name__ == '__main__':
    sys.exit(main())
