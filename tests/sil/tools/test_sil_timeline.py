"""sil_timeline.py: a valid, deterministic PNG with the bars where they belong.

The PNG is read back with the small decoder below (independent of png_canvas):
chunks and CRCs, IHDR, the IDAT stream decompressed and unfiltered.
"""

import struct
import unittest
import zlib

import sil_tools_testlib as lib
from sil_tools_testlib import rec, run_tool

import sil_log
import sil_timeline

PNG_SIGNATURE = b'\x89PNG\r\n\x1a\n'


def read_chunks(data):
    """[(type, payload)]; AssertionError on a bad signature, length or CRC."""
    assert data[:8] == PNG_SIGNATURE, 'not a PNG signature'
    chunks, pos = [], 8
    while pos < len(data):
        length, kind = struct.unpack('>I4s', data[pos:pos + 8])
        payload = data[pos + 8:pos + 8 + length]
        crc, = struct.unpack('>I', data[pos + 8 + length:pos + 12 + length])
        assert len(payload) == length, 'truncated chunk %r' % kind
        assert zlib.crc32(kind + payload) & 0xFFFFFFFF == crc, 'bad CRC in %r' % kind
        chunks.append((kind, payload))
        pos += 12 + length
    return chunks


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def unfilter(raw, width, height, bpp=3):
    """The RGB bytes of the filtered scanlines raw (filter types 0..4)."""
    stride = width * bpp
    out = bytearray()
    prev = bytearray(stride)
    for y in range(height):
        ftype = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            pred = (0, a, b, (a + b) // 2, paeth(a, b, c))[ftype]
            line[i] = (line[i] + pred) & 0xFF
        out += line
        prev = line
    return out


class Image:
    """A decoded 8-bit RGB PNG."""

    def __init__(self, data):
        chunks = read_chunks(data)
        kinds = [k for k, _ in chunks]
        assert kinds[0] == b'IHDR' and kinds[-1] == b'IEND', kinds
        w, h, depth, ctype, comp, filt, lace = struct.unpack('>IIBBBBB', chunks[0][1])
        assert (depth, ctype, comp, filt, lace) == (8, 2, 0, 0, 0)
        raw = zlib.decompress(b''.join(p for k, p in chunks if k == b'IDAT'))
        assert len(raw) == h * (w * 3 + 1), 'IDAT size'
        self.width, self.height = w, h
        self.rgb = unfilter(raw, w, h)

    def pixel(self, x, y):
        i = (y * self.width + x) * 3
        return tuple(self.rgb[i:i + 3])


def render_file(variant, name, *args):
    out = lib.out_path(name)
    r = run_tool('sil_timeline.py', lib.fixture_path(variant), '-o', out, *args)
    assert r.returncode == 0, r.stderr
    with open(out, 'rb') as f:
        return f.read()


class PngFileTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.data = render_file('good', 'good.png')
        cls.image = Image(cls.data)
        cls.log = sil_log.read_log(lib.fixture_path('good'))
        cls.layout = sil_timeline.Layout(cls.log, 1600)

    def test_valid_png_with_the_layout_size(self):
        self.assertEqual((self.image.width, self.image.height),
                         (1600, self.layout.height))
        self.assertGreater(self.layout.height, 400)

    def test_same_log_same_bytes(self):
        self.assertEqual(render_file('good', 'good_again.png'), self.data)

    def test_width_option(self):
        image = Image(render_file('good', 'good_900.png', '--width', 900))
        self.assertEqual(image.width, 900)

    def bar_pixel(self, act):
        """A pixel inside the bar of act, above its label."""
        x = (self.layout.x_of(act.t_start) + self.layout.x_of(act.t_end)) // 2
        return x, self.layout.bar_span(act.resource)[0] + 2

    def test_bar_colour_of_each_task_where_its_bar_is(self):
        acts = sil_log.activations(self.log)
        colours = sil_timeline.task_colours(a.task for a in acts)
        self.assertEqual(len(set(colours.values())), 9)      # one colour per task
        grip = [a for a in acts if a.task == 'RBgripOnLH'][1]
        self.assertEqual(self.image.pixel(*self.bar_pixel(grip)), colours['RBgripOnLH'])
        for act in acts:
            self.assertEqual(self.image.pixel(*self.bar_pixel(act)), colours[act.task],
                             act)

    def test_no_bar_where_the_resource_is_idle(self):
        # RobotB idles until RAputOnLH has put the first part (t = 7.002 s).
        x = self.layout.x_of(3.3)
        y = self.layout.bar_span('RobotB')[0] + 2
        colours = set(sil_timeline.task_colours(
            a.task for a in sil_log.activations(self.log)).values())
        self.assertNotIn(self.image.pixel(x, y), colours)
        self.assertIn(self.image.pixel(x, y), (sil_timeline.WHITE, sil_timeline.SHADE))

    def test_joint_plots_drawn(self):
        self.assertEqual(self.layout.arms, ['RobotA', 'RobotB'])
        top, bottom = self.layout.plot_box(0)
        x = self.layout.x_of(20.0)
        column = {self.image.pixel(x, y) for y in range(top + 1, bottom)}
        self.assertTrue(column & set(sil_timeline.JOINT_COLOURS), column)

    def test_no_red_line_without_error(self):
        x = self.layout.x_of(20.0)
        top, bottom = self.layout.plot_box(1)
        self.assertNotIn(sil_timeline.RED, {self.image.pixel(x, y)
                                            for y in range(top, bottom)})


class ErrorLineTest(unittest.TestCase):
    def test_red_line_at_the_error_across_the_plots(self):
        image = Image(render_file('fault', 'fault.png'))
        log = sil_log.read_log(lib.fixture_path('fault'))
        layout = sil_timeline.Layout(log, 1600)
        x = layout.x_of(sil_log.errors(log)[0][0])
        for y in (layout.rows_top + 5, layout.plot_box(0)[0] + 10,
                  layout.plot_box(1)[1] - 3):
            self.assertEqual(image.pixel(x, y), sil_timeline.RED, y)


class FaultLaneTest(unittest.TestCase):
    """The fault lane marks the runner's fault and drive_watchdog records, and
    nothing of a normal run (its brake_state records included)."""

    def lane(self, variant):
        log = sil_log.read_log(lib.fixture_path(variant))
        kinds = dict(sil_timeline.LANES)['fault']
        return [r for _, r, _, _ in sil_timeline.lane_events(sil_timeline.Layout(log, 1600), log, kinds)]

    def test_nothing_on_a_normal_run(self):
        self.assertEqual(self.lane('good'), [])

    def test_one_marker_per_resource_the_watchdog_stopped(self):
        self.assertEqual([(r['ev'], r['resource']) for r in self.lane('fault')],
                         [('drive_watchdog', res) for res in ('RobotA', 'RobotB', 'RAgripper', 'BeltA')])


class OddLogsTest(unittest.TestCase):
    def test_no_resource_row_no_joints_no_run_end(self):
        log = [rec(0.0, 'firmware', 'start', exec='H', task='H', resource=''),
               rec(0.2, 'firmware', 'start', exec='M', task='M', resource='RobotA'),
               rec(0.5, 'firmware', 'mode', mode='aborted'),
               rec(1.0, 'firmware', 'kill', exec='H', task='H', resource='')]
        path = lib.write_records('odd.jsonl', log)
        out = lib.out_path('odd.png')
        r = run_tool('sil_timeline.py', path, '-o', out, '--width', 600)
        self.assertEqual(r.returncode, 0, r.stderr)
        layout = sil_timeline.Layout(log, 600)
        self.assertEqual(layout.rows, ['RobotA', '(none)'])
        with open(out, 'rb') as f:
            image = Image(f.read())
        colour = sil_timeline.task_colours(['H', 'M'])['H']
        x = layout.x_of(0.25)
        self.assertEqual(image.pixel(x, layout.bar_span('')[0] + 2), colour)
        self.assertEqual(image.pixel(layout.x_of(0.5), layout.rows_top + 3),
                         sil_timeline.RED)

    def test_empty_log(self):
        path = lib.write_records('empty.jsonl', [])
        r = run_tool('sil_timeline.py', path, '-o', lib.out_path('empty.png'))
        self.assertEqual(r.returncode, 0, r.stderr)


class PaletteTest(unittest.TestCase):
    def test_colours_follow_sorted_names(self):
        a = sil_timeline.task_colours(['b', 'a', 'c'])
        self.assertEqual(a, sil_timeline.task_colours(['c', 'b', 'a', 'a']))
        self.assertEqual(a['a'], sil_timeline.TASK_PALETTE[0])

    def test_many_tasks_get_distinct_colours(self):
        colours = sil_timeline.task_colours('T%02d' % i for i in range(30))
        self.assertEqual(len(set(colours.values())), 30)


if __name__ == '__main__':
    unittest.main()
