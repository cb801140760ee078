#!/usr/bin/env python3
"""PNG timeline of a SIL JSONL event log.

usage: sil_timeline.py LOG.jsonl -o OUT.png [--width 1600]

Top: one row per resource with a bar per task activation (colour by task name,
name inside the bar when it fits), lanes of cell-event markers (grasped, released,
stored, fault, error) and a legend of the task colours. Bottom: the joints of each
arm (q1..q6). A red vertical line marks each "error" and "mode aborted" record.
Time in seconds on a common axis. Same log and width, same PNG bytes.
"""

import argparse
import colorsys
import math
import sys

import sil_log
from png_canvas import Canvas, GLYPH_H, text_width

WHITE = (255, 255, 255)
BLACK = (0, 0, 0)
GREY = (110, 110, 110)
GRID = (225, 225, 225)
SHADE = (246, 246, 246)
RED = (220, 0, 0)

TASK_PALETTE = (
    (78, 121, 167), (242, 142, 43), (89, 161, 79), (237, 201, 72),
    (176, 122, 161), (118, 183, 178), (255, 157, 167), (156, 117, 95),
    (186, 176, 172), (160, 203, 232), (255, 190, 125), (140, 209, 125),
    (212, 166, 200), (225, 87, 89),
)
JOINT_COLOURS = ((31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40),
                 (148, 103, 189), (140, 86, 75))

# Cell-event lanes: (label, [(log source, event, marker shape, colour)]).
LANES = (
    ('grasped', [('cell', 'part_grasped', 'diamond', (0, 140, 0))]),
    ('released', [('cell', 'part_released', 'triangle_down', (30, 80, 200))]),
    ('stored', [('cell', 'part_stored', 'square', (120, 40, 160))]),
    ('fault', [('runner', 'fault', 'cross', (230, 120, 0)),
               ('runner', 'drive_watchdog', 'box', BLACK)]),
    ('error', [('firmware', 'error', 'triangle_up', RED)]),
)

LEFT, RIGHT = 120, 24          # margins around the time axis
TITLE_H = 30
ROW_H, BAR_H = 22, 16
LANE_H = 13
LEGEND_H = 13
AXIS_H = 26
PLOT_TITLE_H = 14
PLOT_H = 140
GAP = 14
NONE_ROW = '(none)'


# ---------------------------------------------------------------------------------
# Colours

def task_colours(tasks):
    """{task: colour}: the palette in order of the sorted task names, then
    golden-angle hues."""
    colours = {}
    for i, task in enumerate(sorted(set(tasks))):
        colours[task] = palette_colour(i)
    return colours


def palette_colour(i):
    if i < len(TASK_PALETTE):
        return TASK_PALETTE[i]
    h = (i * 0.618033988749895) % 1.0
    r, g, b = colorsys.hsv_to_rgb(h, 0.45, 0.9)
    return (int(r * 255), int(g * 255), int(b * 255))


def text_colour(bg):
    luma = 0.299 * bg[0] + 0.587 * bg[1] + 0.114 * bg[2]
    return BLACK if luma > 110 else WHITE


def darker(c):
    return tuple(v * 3 // 5 for v in c)


# ---------------------------------------------------------------------------------
# Layout

def row_name(resource):
    return resource if resource else NONE_ROW


def resource_rows(acts):
    """Row names in order of first use; the no-resource row last."""
    rows = []
    for a in acts:
        if a.resource and a.resource not in rows:
            rows.append(a.resource)
    if any(not a.resource for a in acts):
        rows.append(NONE_ROW)
    return rows


def joint_series(log):
    """{arm: [(t, q)]} of the joints records, arms in order of first record."""
    series = {}
    for r in sil_log.cell(log, 'joints'):
        series.setdefault(r.get('resource', ''), []).append((r['t'], r['q']))
    return series


class Layout:
    """Where everything goes: the time axis and the y of each part."""

    def __init__(self, log, width):
        self.width = width
        self.t0 = min((r['t'] for r in log), default=0.0)
        self.t1 = max(sil_log.end_time(log), self.t0)
        if self.t1 - self.t0 < 1e-6:
            self.t1 = self.t0 + 1.0
        self.x0, self.x1 = LEFT, width - RIGHT
        self.rows = resource_rows(sil_log.activations(log))
        self.rows_top = TITLE_H
        self.lanes_top = self.rows_top + ROW_H * len(self.rows)
        self.axis_top = self.lanes_top + LANE_H * len(LANES) + 2
        self.legend_top = self.axis_top + AXIS_H
        self.legend = legend_lines(sorted({a.task for a in sil_log.activations(log)}),
                                   self.x0, self.x1)
        self.arms = list(joint_series(log))
        self.plots_top = self.legend_top + LEGEND_H * len(self.legend) + GAP
        self.height = self.plots_top + len(self.arms) * self.plot_pitch() + 4

    def x_of(self, t):
        u = (t - self.t0) / (self.t1 - self.t0)
        return self.x0 + int(round(u * (self.x1 - self.x0)))

    def row_top(self, resource):
        return self.rows_top + ROW_H * self.rows.index(row_name(resource))

    def bar_span(self, resource):
        """(y_top, y_bottom) of the bars on the row of resource, inclusive."""
        top = self.row_top(resource) + (ROW_H - BAR_H) // 2
        return top, top + BAR_H - 1

    def lane_centre(self, k):
        return self.lanes_top + LANE_H * k + LANE_H // 2

    def plot_pitch(self):
        return PLOT_TITLE_H + PLOT_H + AXIS_H + GAP

    def plot_box(self, k):
        """(y_top, y_bottom) of the plot area of the k-th arm."""
        top = self.plots_top + k * self.plot_pitch() + PLOT_TITLE_H
        return top, top + PLOT_H - 1

    def bottom(self):
        if self.arms:
            return self.plot_box(len(self.arms) - 1)[1]
        return self.axis_top


def legend_item_width(task):
    return 14 + text_width(task) + 12


def legend_lines(tasks, x0, x1):
    """The task legend wrapped to the width of the time axis: [[(x, task)]]."""
    lines, x = [], x1
    for task in tasks:
        if x + legend_item_width(task) > x1 and (not lines or lines[-1]):
            lines.append([])
            x = x0
        lines[-1].append((x, task))
        x += legend_item_width(task)
    return lines


# ---------------------------------------------------------------------------------
# Axes

def nice_step(span, target):
    raw = span / max(target, 1)
    mag = 10 ** math.floor(math.log10(raw))
    for m in (1, 2, 5, 10):
        if m * mag >= raw:
            return m * mag
    return 10 * mag


def ticks(lo, hi, target):
    """([values], decimals) of round ticks in [lo, hi]."""
    step = nice_step(hi - lo, target)
    first = math.ceil(lo / step - 1e-9)
    values = []
    k = first
    while k * step <= hi + 1e-9 * step:
        values.append(k * step)
        k += 1
    return values, max(0, -int(math.floor(math.log10(step) + 1e-9)))


def tick_label(v, decimals):
    s = '%.*f' % (decimals, v)
    return '0' if s.strip('-0.') == '' else s


def time_ticks(lay):
    return ticks(lay.t0, lay.t1, max(2, (lay.x1 - lay.x0) // 110))


def draw_time_grid(c, lay, y0, y1):
    values, _ = time_ticks(lay)
    for v in values:
        c.fill_rect(lay.x_of(v), y0, lay.x_of(v), y1, GRID)


def draw_time_axis(c, lay, y):
    c.fill_rect(lay.x0, y, lay.x1, y, BLACK)
    values, dec = time_ticks(lay)
    for v in values:
        x = lay.x_of(v)
        c.fill_rect(x, y, x, y + 4, BLACK)
        label = tick_label(v, dec)
        c.text(x - text_width(label) // 2, y + 7, label, BLACK)
    c.text(lay.x1 - text_width('t [s]'), y + 16, 't [s]', GREY)


# ---------------------------------------------------------------------------------
# Timeline part

def draw_title(c, log):
    run = sil_log.run_info(log)
    stored = len(sil_log.parts_stored(log))
    title = '%s   parts stored %d/%s   end: %s' % (
        run['plan'] or '?', stored, run['parts'] if run['parts'] is not None else '?',
        run['reason'] or 'no run_end')
    c.text(8, 8, title, BLACK, scale=2)


def draw_rows(c, lay):
    for k, name in enumerate(lay.rows):
        top = lay.rows_top + k * ROW_H
        if k % 2:
            c.fill_rect(0, top, lay.width - 1, top + ROW_H - 1, SHADE)
        c.text(6, top + (ROW_H - GLYPH_H) // 2 + 1, name[:18], BLACK)
    for k, (label, _) in enumerate(LANES):
        c.text(6, lay.lane_centre(k) - 3, label, GREY)


def draw_bar(c, lay, act, colour):
    xa = lay.x_of(act.t_start)
    xb = max(xa, lay.x_of(act.t_end) - 1)
    top, bottom = lay.bar_span(act.resource)
    c.fill_rect(xa, top, xb, bottom, colour)
    c.rect(xa, top, xb, bottom, darker(colour))
    if text_width(act.task) + 6 <= xb - xa:
        c.text(xa + 4, top + (BAR_H - 7) // 2, act.task, text_colour(colour))


def draw_bars(c, lay, acts):
    colours = task_colours(a.task for a in acts)
    for act in acts:
        draw_bar(c, lay, act, colours[act.task])


def draw_task_legend(c, lay, colours):
    for k, line in enumerate(lay.legend):
        y = lay.legend_top + k * LEGEND_H
        for x, task in line:
            c.fill_rect(x, y + 1, x + 9, y + 8, colours[task])
            c.rect(x, y + 1, x + 9, y + 8, darker(colours[task]))
            c.text(x + 14, y + 1, task, BLACK)


def marker(c, shape, x, y, colour, r=4):
    if shape == 'square':
        c.fill_rect(x - r + 1, y - r + 1, x + r - 1, y + r - 1, colour)
    elif shape == 'box':
        c.rect(x - r, y - r, x + r, y + r, colour)
    elif shape == 'cross':
        c.line(x - r, y - r, x + r, y + r, colour)
        c.line(x - r, y + r, x + r, y - r, colour)
        c.line(x - r + 1, y - r, x + r, y + r - 1, colour)
        c.line(x - r + 1, y + r, x + r, y - r + 1, colour)
    else:
        for dy in range(-r, r + 1):
            half = marker_half_width(shape, dy, r)
            c.fill_rect(x - half, y + dy, x + half, y + dy, colour)


def marker_half_width(shape, dy, r):
    if shape == 'diamond':
        return r - abs(dy)
    if shape == 'triangle_down':
        return (r - dy) // 2
    return (r + dy) // 2          # triangle_up


def draw_lanes(c, lay, log):
    for k, (_, kinds) in enumerate(LANES):
        events = lane_events(lay, log, kinds)
        for x, _, shape, colour in events:
            marker(c, shape, x, lay.lane_centre(k), colour)
        draw_lane_labels(c, lay, events, lay.lane_centre(k))


def lane_events(lay, log, kinds):
    """[(x, record, shape, colour)] of the records of one lane, by x."""
    events = []
    for src, ev, shape, colour in kinds:
        events += [(lay.x_of(r['t']), r, shape, colour)
                   for r in log if r['src'] == src and r['ev'] == ev]
    return sorted(events, key=lambda e: e[0])


def draw_lane_labels(c, lay, events, y):
    """Each label right of its marker, left of it at the right edge, and only where
    it overlaps neither the next marker nor the previous label."""
    free_x = 0
    for k, (x, rec, _, colour) in enumerate(events):
        label = event_label(rec)
        w = text_width(label)
        next_x = events[k + 1][0] if k + 1 < len(events) else lay.width + 6
        lx = x + 7 if x + 7 + w <= lay.width - 2 else x - 7 - w
        if label and lx >= free_x and lx + w + 5 <= next_x:
            c.text(lx, y - 3, label, colour)
            free_x = lx + w + 4


def event_label(rec):
    """Text beside a marker: the part of a part_stored, the what of an error."""
    if rec['ev'] == 'part_stored':
        return str(rec.get('part', ''))
    if rec['ev'] == 'error':
        return str(rec.get('what', ''))[:60]
    return ''


def draw_abort_lines(c, lay, log):
    for t in sil_log.abort_times(log):
        x = lay.x_of(t)
        c.fill_rect(x, lay.rows_top - 4, x + 1, lay.bottom(), RED)


# ---------------------------------------------------------------------------------
# Joint plots

def joint_range(samples):
    values = [v for _, q in samples for v in q]
    lo, hi = min(values), max(values)
    if hi - lo < 1e-6:
        lo, hi = lo - 0.5, hi + 0.5
    pad = 0.06 * (hi - lo)
    return lo - pad, hi + pad


def draw_plot_frame(c, lay, k, arm, lo, hi):
    top, bottom = lay.plot_box(k)
    c.text(lay.x0, top - PLOT_TITLE_H + 3, '%s joints [rad]' % arm, BLACK)
    draw_time_grid(c, lay, top, bottom)
    values, dec = ticks(lo, hi, 5)
    for v in values:
        y = y_of(v, lo, hi, top, bottom)
        c.fill_rect(lay.x0, y, lay.x1, y, GRID)
        label = tick_label(v, dec)
        c.text(lay.x0 - 6 - text_width(label), y - 3, label, BLACK)
    c.rect(lay.x0, top, lay.x1, bottom, GREY)
    draw_time_axis(c, lay, bottom + 1)


def y_of(v, lo, hi, top, bottom):
    u = (v - lo) / (hi - lo)
    return bottom - int(round(u * (bottom - top)))


def column_envelopes(lay, samples, j, lo, hi, top, bottom):
    """[(x, first_y, min_y, max_y, last_y)] of joint j, one per pixel column."""
    cols = []
    for t, q in samples:
        if j >= len(q):
            continue
        x, y = lay.x_of(t), y_of(q[j], lo, hi, top, bottom)
        if cols and cols[-1][0] == x:
            _, f, a, b, _ = cols[-1]
            cols[-1] = (x, f, min(a, y), max(b, y), y)
        else:
            cols.append((x, y, y, y, y))
    return cols


def draw_joint(c, cols, colour):
    previous = None
    for x, first, lo_y, hi_y, last in cols:
        if previous is not None:
            c.line(previous[0], previous[1], x, first, colour)
        c.fill_rect(x, lo_y, x, hi_y, colour)
        previous = (x, last)


def draw_legend(c, lay, top):
    """q1..q6 with their colours, right-aligned on the plot's title line."""
    x, y = lay.x1 - 6 * 34, top - PLOT_TITLE_H + 3
    for j, colour in enumerate(JOINT_COLOURS):
        c.fill_rect(x + j * 34, y + 3, x + j * 34 + 10, y + 4, colour)
        c.text(x + j * 34 + 13, y, 'q%d' % (j + 1), BLACK)


def draw_joint_plots(c, lay, log):
    for k, (arm, samples) in enumerate(joint_series(log).items()):
        lo, hi = joint_range(samples)
        top, bottom = lay.plot_box(k)
        draw_plot_frame(c, lay, k, arm, lo, hi)
        for j, colour in enumerate(JOINT_COLOURS):
            draw_joint(c, column_envelopes(lay, samples, j, lo, hi, top + 1,
                                           bottom - 1), colour)
        draw_legend(c, lay, top)


# ---------------------------------------------------------------------------------

def render(log, width=1600):
    """The timeline of log as a Canvas (see Layout for the geometry)."""
    lay = Layout(log, width)
    c = Canvas(width, lay.height, WHITE)
    acts = sil_log.activations(log)
    draw_title(c, log)
    draw_rows(c, lay)
    draw_time_grid(c, lay, lay.rows_top, lay.axis_top - 1)
    draw_bars(c, lay, acts)
    draw_lanes(c, lay, log)
    draw_time_axis(c, lay, lay.axis_top)
    draw_task_legend(c, lay, task_colours(a.task for a in acts))
    draw_joint_plots(c, lay, log)
    draw_abort_lines(c, lay, log)
    return c


def render_png(log, width=1600):
    return render(log, width).to_png()


def main(argv=None):
    ap = argparse.ArgumentParser(description='PNG timeline of a SIL JSONL event log.')
    ap.add_argument('log', help='JSONL event log')
    ap.add_argument('-o', '--output', required=True, help='PNG file to write')
    ap.add_argument('--width', type=int, default=1600, help='image width (px)')
    args = ap.parse_args(argv)
    if args.width < 400:
        ap.error('--width must be at least 400')
    try:
        log = sil_log.read_log(args.log)
    except (OSError, sil_log.LogError) as exc:
        print('sil_timeline: %s' % exc, file=sys.stderr)
        return 2
    data = render_png(log, args.width)
    with open(args.output, 'wb') as f:
        f.write(data)
    return 0


if __name__ == '__main__':
    sys.exit(main())
