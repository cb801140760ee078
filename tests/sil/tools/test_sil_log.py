"""sil_log: parsing, activations, parts, property checks (hil_sim/tools/sil_log.py)."""

import json
import unittest

import sil_tools_testlib as lib
from sil_tools_testlib import activations_log, rec

import sil_log

CELL43_TASKS = ['BeltAcontrol', 'RAgripOnBeltA', 'RAmoveToLH', 'RAputOnLH',
                'RAmoveToBeltA', 'RBmoveToLH', 'RBgripOnLH', 'RBmoveToInsertPlace',
                'RBinsertInPlace']


def load(variant='good'):
    return sil_log.read_log(lib.fixture_path(variant))


class ParseTest(unittest.TestCase):
    def test_fixture_records_have_the_required_fields(self):
        log = load()
        self.assertGreater(len(log), 7000)
        for r in log:
            self.assertTrue(all(f in r for f in sil_log.REQUIRED_FIELDS), r)

    def test_blank_lines_skipped_and_truncated_last_line_dropped(self):
        lines = ['{"t":0,"tick":0,"src":"runner","ev":"run_start"}', '',
                 '{"t":0.1,"tick":100,"src":"cell","ev":"part_on"}', '{"t":0.2,"ti']
        log = sil_log.parse_lines(lines)
        self.assertEqual([r['ev'] for r in log], ['run_start', 'part_on'])

    def test_malformed_line_inside_the_log_is_an_error(self):
        lines = ['{"t":0,"tick":0,"src":"runner","ev":"run_start"}', 'garbage',
                 '{"t":0.1,"tick":100,"src":"cell","ev":"part_on"}']
        with self.assertRaisesRegex(sil_log.LogError, ':2: not JSON'):
            sil_log.parse_lines(lines)

    def test_missing_field_is_an_error(self):
        lines = ['{"t":0,"src":"runner","ev":"run_start"}', '{}']
        with self.assertRaisesRegex(sil_log.LogError, 'missing tick'):
            sil_log.parse_lines(lines)


class ActivationsTest(unittest.TestCase):
    def edge_log(self):
        keys = {'task': 'RAmoveToLH', 'resource': 'RobotA'}
        return [
            rec(0.0, 'runner', 'run_start', plan='p', parts=1, clock='lockstep'),
            rec(0.1, 'firmware', 'start', exec='RAmoveToLH', **keys),
            rec(0.2, 'firmware', 'start', exec='H1', task='H1', resource=''),
            rec(0.3, 'firmware', 'start', exec='H2', task='H2', resource=''),
            rec(0.4, 'firmware', 'kill', exec='H1', task='H1', resource=''),
            rec(0.5, 'firmware', 'done', exec='RAmoveToLH', **keys),
            rec(0.5, 'firmware', 'kill', exec='RAmoveToLH', **keys),
            rec(0.5, 'firmware', 'start', exec='RAmoveToLH_2', **keys),
            rec(1.0, 'runner', 'run_end', reason='stopped', ticks=1000, wall_s=1),
            rec(1.1, 'firmware', 'kill', exec='RAmoveToLH_2', **keys),
        ]

    def test_kill_after_done_instances_and_open_at_run_end(self):
        acts = sil_log.activations(self.edge_log())
        A = sil_log.Activation
        self.assertEqual(acts, [A('RAmoveToLH', 'RobotA', 0.1, 0.5),
                                A('H1', '', 0.2, 0.4),
                                A('H2', '', 0.3, 1.0),
                                A('RAmoveToLH', 'RobotA', 0.5, 1.0)])
        ends = [a['end'] for a in sil_log.activation_details(self.edge_log())]
        self.assertEqual(ends, ['done', 'kill', 'run_end', 'run_end'])

    def test_task_counts(self):
        counts = sil_log.task_counts(self.edge_log())
        self.assertEqual(counts['RAmoveToLH'],
                         {'started': 2, 'done': 1, 'killed': 0, 'open_at_end': 1})
        self.assertEqual(counts['H1'],
                         {'started': 1, 'done': 0, 'killed': 1, 'open_at_end': 0})

    def test_handlers_without_resource_may_overlap(self):
        self.assertTrue(sil_log.check_no_overlap_per_resource(self.edge_log()))

    def test_open_activation_ends_at_the_last_record_without_run_end(self):
        log = self.edge_log()[:5]
        acts = sil_log.activations(log)
        self.assertEqual(acts[0].t_end, 0.4)     # RAmoveToLH, still open at the end
        self.assertEqual(sil_log.activation_details(log)[0]['end'], 'eof')

    def test_second_start_of_an_open_exec_closes_the_first(self):
        log = [rec(0.0, 'firmware', 'start', exec='X', task='X', resource='R'),
               rec(0.2, 'firmware', 'start', exec='X', task='X', resource='R'),
               rec(0.3, 'firmware', 'kill', exec='X', task='X', resource='R')]
        self.assertEqual([(a['t_start'], a['t_end'], a['end'])
                          for a in sil_log.activation_details(log)],
                         [(0.0, 0.2, 'restart'), (0.2, 0.3, 'kill')])

    def test_fixture_activations_per_resource(self):
        per = sil_log.activations_per_resource(load())
        self.assertEqual(list(per), ['BeltA', 'RobotA', 'RAgripper', 'RobotB'])
        self.assertEqual([a.task for a in per['RAgripper']], ['RAputOnLH'] * 3)
        self.assertEqual(len(per['RobotA']), 9)
        self.assertEqual(len(per['RobotB']), 12)
        self.assertEqual(len(per['BeltA']), 4)   # the 4th runs on, open at run_end
        self.assertEqual(per['BeltA'][-1].t_end, 35.506)

    def test_fixture_task_counts(self):
        counts = sil_log.task_counts(load())
        self.assertEqual(list(counts), CELL43_TASKS)
        for task in CELL43_TASKS[1:]:
            self.assertEqual(counts[task]['started'], 3, task)
            self.assertEqual(counts[task]['open_at_end'], 0, task)
        self.assertEqual(counts['RAmoveToLH']['done'], 3)     # done then kill
        self.assertEqual(counts['RAmoveToLH']['killed'], 0)
        self.assertEqual(counts['RBgripOnLH']['killed'], 3)
        self.assertEqual(counts['BeltAcontrol'],
                         {'started': 4, 'done': 0, 'killed': 3, 'open_at_end': 1})


class PartsTest(unittest.TestCase):
    # The fixture's schedule (make_fixture_log: 1 ms ticks, belt 2 s, grasps 1.5 s,
    # motions 3 s, put 0.5 s, insert 2 s): RobotB is the bottleneck, one part every
    # 3 + 1.5 + 3 + 2 s + 1 tick = 9.501 s.
    def test_parts_table(self):
        table = sil_log.parts_table(load())
        self.assertEqual(list(table), ['P1', 'P2', 'P3'])
        self.assertEqual([table[p]['t_stored'] for p in table], [16.503, 26.004, 35.505])
        self.assertEqual([table[p]['t_grasped'] for p in table], [3.502, 11.503, 19.504])
        self.assertEqual({table[p]['grasped_by'] for p in table}, {'RobotA'})
        self.assertEqual([w for _, w in table['P2']['grasps']], ['RobotA', 'RobotB'])
        self.assertEqual(table['P1']['placed_on'], [(7.002, 'LeftHand')])
        for p, lead in zip(table, (13.001, 14.501, 16.001)):
            self.assertAlmostEqual(table[p]['lead_time'], lead, places=6)

    def test_cycle_times(self):
        cycles = sil_log.cycle_times(load())
        self.assertEqual(len(cycles), 2)
        for c in cycles:
            self.assertAlmostEqual(c, 9.501, places=6)

    def test_parts_stored_and_run_info(self):
        log = load()
        self.assertEqual(sil_log.parts_stored(log), ['P1', 'P2', 'P3'])
        run = sil_log.run_info(log)
        self.assertEqual((run['plan'], run['parts'], run['reason'], run['ticks']),
                         ('plans/cell43/par.tf', 3, 'parts_delivered', 35506))

    def test_fault_variant_errors_faults_modes(self):
        log = load('fault')
        self.assertEqual(sil_log.parts_stored(log), ['P1', 'P2'])
        self.assertEqual(len(sil_log.errors(log)), 1)
        self.assertEqual(len(sil_log.faults(log)), 1)
        self.assertEqual(sil_log.modes(log)[-1][1], 'aborted')
        self.assertEqual(len(sil_log.abort_times(log)), 2)   # error + mode aborted
        self.assertEqual(sil_log.run_info(log)['reason'], 'stopped')

    def test_drive_watchdog_only_from_its_own_records(self):
        # The good run's brake_state records (both arms released at tick 0) are
        # not the watchdog; the fault run has one drive_watchdog record per resource.
        self.assertEqual(len(sil_log.cell(load(), 'brake_state')), 2)
        self.assertEqual(sil_log.drive_watchdog(load()), [])
        self.assertEqual(sil_log.drive_watchdog(load('fault')),
                         [(27.545, r) for r in ('RobotA', 'RobotB', 'RAgripper', 'BeltA')])


class ChecksOnFixturesTest(unittest.TestCase):
    def test_good_log_passes_every_check(self):
        log = load()
        for check in (sil_log.check_put_before_grip(log),
                      sil_log.check_no_overlap_per_resource(log),
                      sil_log.check_parts_accounted(log, 3),
                      sil_log.check_parts_accounted(log)):
            self.assertTrue(check, check)

    def test_grip_before_put_fails_only_the_put_check(self):
        log = load('grip_before_put')
        put = sil_log.check_put_before_grip(log)
        self.assertFalse(put)
        self.assertEqual(len(put.problems), 1)
        self.assertIn('RBgripOnLH #2', put.problems[0])
        self.assertTrue(sil_log.check_no_overlap_per_resource(log))
        self.assertTrue(sil_log.check_parts_accounted(log, 3))

    def test_overlap_on_robot_a_fails_only_the_overlap_check(self):
        log = load('overlap_robotA')
        overlap = sil_log.check_no_overlap_per_resource(log)
        self.assertFalse(overlap)
        self.assertEqual(len(overlap.problems), 1)
        self.assertTrue(overlap.problems[0].startswith('RobotA: RAgripOnBeltA'))
        self.assertTrue(sil_log.check_put_before_grip(log))
        self.assertTrue(sil_log.check_parts_accounted(log, 3))

    def test_fault_log_misses_a_part(self):
        check = sil_log.check_parts_accounted(load('fault'), 3)
        self.assertFalse(check)
        self.assertIn('2 parts stored (P1 P2), expected 3', check.problems)

    def test_wrong_expected_count_fails(self):
        self.assertFalse(sil_log.check_parts_accounted(load(), 4))


class PutBeforeGripTest(unittest.TestCase):
    def check(self, spans):
        return sil_log.check_put_before_grip(activations_log(spans), 'put', 'grip')

    def test_one_put_before_each_grip(self):
        self.assertTrue(self.check([('put', 'G', 0, 1), ('grip', 'B', 1, 2),
                                    ('put', 'G', 2.5, 3), ('grip', 'B', 3, 4)]))

    def test_grip_starting_during_the_put(self):
        self.assertFalse(self.check([('put', 'G', 0, 1), ('grip', 'B', 0.9, 2)]))

    def test_one_put_does_not_serve_two_grips(self):
        result = self.check([('put', 'G', 0, 1), ('grip', 'B', 1, 2),
                             ('grip', 'B', 3, 4)])
        self.assertFalse(result)
        self.assertIn('grip #2', result.problems[0])

    def test_put_ending_during_the_previous_grip_does_not_count(self):
        self.assertFalse(self.check([('put', 'G', 0, 1), ('grip', 'B', 1, 2),
                                     ('put', 'G', 1.2, 1.5), ('grip', 'B', 3, 4)]))

    def test_no_grip_is_vacuously_fine(self):
        self.assertTrue(self.check([('put', 'G', 0, 1)]))

    def test_result_is_false_when_it_fails(self):
        result = self.check([('grip', 'B', 0, 1)])
        self.assertFalse(result.ok)
        self.assertFalse(bool(result))
        self.assertEqual(len(result.problems), 1)


class OverlapTest(unittest.TestCase):
    def check(self, spans):
        return sil_log.check_no_overlap_per_resource(activations_log(spans))

    def test_touching_activations_do_not_overlap(self):
        self.assertTrue(self.check([('a', 'R', 0, 1), ('b', 'R', 1, 2)]))

    def test_other_resources_may_overlap(self):
        self.assertTrue(self.check([('a', 'R', 0, 1), ('b', 'S', 0.5, 2)]))

    def test_overlap_reported_per_pair(self):
        result = self.check([('a', 'R', 0, 3), ('b', 'R', 1, 2), ('c', 'R', 2.5, 4)])
        self.assertEqual(len(result.problems), 2)    # a-b, a-c; b-c touch-free

    def test_activation_left_open_runs_to_run_end(self):
        log = activations_log([('a', 'R', 0, 1)], t_end=5)
        log.insert(2, rec(0.5, 'firmware', 'start', exec='b', task='b', resource='R'))
        result = sil_log.check_no_overlap_per_resource(log)
        self.assertEqual(result.problems,
                         ['R: a [0.000, 1.000] overlaps b [0.500, 5.000]'])


class PartsAccountedTest(unittest.TestCase):
    def base(self):
        return [rec(0, 'runner', 'run_start', plan='p', parts=1, clock='lockstep'),
                rec(0.1, 'cell', 'part_spawned', part='P1', where='BeltA'),
                rec(0.5, 'cell', 'part_grasped', part='P1', where='RobotA'),
                rec(1.0, 'cell', 'part_stored', part='P1')]

    def test_expected_defaults_to_run_start_parts(self):
        self.assertTrue(sil_log.check_parts_accounted(self.base()))

    def test_part_stored_twice(self):
        log = self.base() + [rec(2.0, 'cell', 'part_stored', part='P1')]
        self.assertIn('P1 stored 2 times', sil_log.check_parts_accounted(log, 1).problems)

    def test_part_never_spawned_nor_grasped(self):
        log = self.base() + [rec(2.0, 'cell', 'part_stored', part='P9')]
        problems = sil_log.check_parts_accounted(log, 2).problems
        self.assertIn('P9 stored but never spawned', problems)
        self.assertIn('P9 stored at t=2.000 without a grasp before', problems)

    def test_summarize_is_json_serialisable(self):
        s = sil_log.summarize(load())
        self.assertEqual(json.loads(json.dumps(s))['parts_stored'], 3)


if __name__ == '__main__':
    unittest.main()
