#!/usr/bin/env python3
"""Draws the timing diagram of a brdf_stream backpressure episode as SVG,
from the VCD of tb/figures/stream_episode_tb.v (scripts/stream-figure runs
both; docs/stream.md, "Picture").

    stream_figure.py [--scope S] EPISODE.vcd OUT.svg

One row per signal of the wrapper (scope S, by default
stream_episode_tb.dut): one-bit signals as waveforms, buses as value boxes.
Edge c is the c-th rising edge of clk_i, from 0; a value "at edge c" is the
one held just before it. A transfer (valid and ready at an edge) is marked
on its port and numbered by sample; each edge is put in a phase (reset:
rst_ni low; sink stalls: m_ready_i low; drain: the FIFO not empty, fill_q >
0; else full rate), and the runs of one phase are labelled.

The output depends on the VCD's signals and values alone (not its $date):
the same bytes every run. Exit 0; 2 on a VCD it cannot read or that lacks
what it needs, with one line on stderr; 2 on bad usage.
"""
import sys

PROG = "stream_figure"


class Refused(Exception):
    pass


# --- The VCD -------------------------------------------------------------

def parse_vcd(path, scope):
    """The signals of `scope` (dotted) as {name: (width, [(time, value)])},
    value a str of bits (MSB first, 0 1 x z), and the last time."""
    try:
        with open(path, encoding="ascii", errors="strict") as f:
            text = f.read()
    except OSError as e:
        raise Refused(f"{path}: cannot read: {e.strerror}")
    except UnicodeDecodeError:
        raise Refused(f"{path}: not a VCD: not ASCII text")

    def where(line):
        return f"{path}: line {line}"

    tokens = []
    for number, line in enumerate(text.split("\n"), start=1):
        for tok in line.split():
            tokens.append((tok, number))
    if not tokens:
        raise Refused(f"{path}: empty file, not a VCD")

    i = 0
    n = len(tokens)

    def until_end(start_line, keyword):
        nonlocal i
        body = []
        while i < n and tokens[i][0] != "$end":
            body.append(tokens[i][0])
            i += 1
        if i == n:
            raise Refused(f"{where(start_line)}: {keyword} without its $end")
        i += 1
        return body

    stack = []
    by_code = {}      # id code -> list of names (in the scope) it drives
    widths = {}       # id code -> width
    signals = {}      # name -> (width, code)
    definitions = False
    while i < n:
        tok, line = tokens[i]
        i += 1
        if tok in ("$comment", "$date", "$version", "$timescale"):
            until_end(line, tok)
        elif tok == "$scope":
            body = until_end(line, tok)
            if len(body) != 2:
                raise Refused(f"{where(line)}: $scope: expected a type and a name")
            stack.append(body[1])
        elif tok == "$upscope":
            until_end(line, tok)
            if not stack:
                raise Refused(f"{where(line)}: $upscope outside any $scope")
            stack.pop()
        elif tok == "$var":
            body = until_end(line, tok)
            if len(body) < 4 or not body[1].isdigit() or int(body[1]) < 1:
                raise Refused(f"{where(line)}: $var: expected a type, a width, an id code and a name")
            width, code, name = int(body[1]), body[2], body[3]
            if code in widths and widths[code] != width:
                raise Refused(f"{where(line)}: $var: id code '{code}' declared with two widths")
            widths[code] = width
            if ".".join(stack) == scope:
                signals[name] = (width, code)
                by_code.setdefault(code, []).append(name)
        elif tok == "$enddefinitions":
            until_end(line, tok)
            definitions = True
            break
        else:
            raise Refused(f"{where(line)}: unexpected '{tok}' in the header")
    if not definitions:
        raise Refused(f"{path}: no $enddefinitions: the header is cut short")
    if stack:
        raise Refused(f"{path}: scope '{'.'.join(stack)}' is not closed")
    if not signals:
        raise Refused(f"{path}: no signals in scope '{scope}'")

    changes = {code: [] for code in by_code}
    time = None
    while i < n:
        tok, line = tokens[i]
        i += 1
        if tok[0] == "#":
            if not tok[1:].isdigit():
                raise Refused(f"{where(line)}: bad time '{tok}'")
            t = int(tok[1:])
            if time is not None and t < time:
                raise Refused(f"{where(line)}: time {t} goes back from {time}")
            time = t
            continue
        if tok in ("$dumpvars", "$dumpall", "$dumpon", "$dumpoff", "$end"):
            continue
        if tok.startswith("$comment"):
            until_end(line, tok)
            continue
        if tok[0] in "01xzXZ":
            value, code = tok[0].lower(), tok[1:]
            if not code:
                raise Refused(f"{where(line)}: value '{tok}' without an id code")
        elif tok[0] in "bB":
            if i == n:
                raise Refused(f"{where(line)}: vector value '{tok}' without an id code")
            value, code = tok[1:].lower(), tokens[i][0]
            i += 1
            if not value or any(c not in "01xz" for c in value):
                raise Refused(f"{where(line)}: bad vector value '{tok}'")
        elif tok[0] in "rR":
            if i == n:
                raise Refused(f"{where(line)}: real value '{tok}' without an id code")
            code = tokens[i][0]
            i += 1
            if code in by_code:
                raise Refused(f"{where(line)}: real value for '{by_code[code][0]}', which must be bits")
            continue
        else:
            raise Refused(f"{where(line)}: unexpected '{tok}' in the value changes")
        if code not in widths:
            raise Refused(f"{where(line)}: value change for undeclared id code '{code}'")
        if time is None:
            raise Refused(f"{where(line)}: value change before the first time")
        width = widths[code]
        if len(value) > width:
            raise Refused(f"{where(line)}: value '{value}' is wider than the {width} bits of its signal")
        if code in changes:
            # Extension as VCD does it: 1 with 0, x and z with themselves.
            pad = "0" if value[0] == "1" else value[0]
            changes[code].append((time, value.rjust(width, pad)))
    if time is None:
        raise Refused(f"{path}: no value changes")
    return {name: (w, changes[code]) for name, (w, code) in signals.items()}, time


class Wave:
    """One signal: the value at any time, as a list of (time, value) steps."""

    def __init__(self, name, width, steps):
        self.name, self.width = name, width
        self.steps = []
        for t, v in steps:
            if self.steps and self.steps[-1][0] == t:
                self.steps[-1] = (t, v)      # the last change of a time wins
            elif not self.steps or self.steps[-1][1] != v:
                self.steps.append((t, v))
        if not self.steps or self.steps[0][0] != 0:
            self.steps.insert(0, (0, "x" * width))

    def before(self, t):
        """The value held just before time t (at t itself if t is 0)."""
        value = self.steps[0][1]
        for when, v in self.steps:
            if when >= t and t > 0:
                break
            value = v
        return value

    def segments(self, end):
        """(start, stop, value) of every stretch up to time `end`."""
        out = []
        for k, (t, v) in enumerate(self.steps):
            if t >= end:
                break
            stop = self.steps[k + 1][0] if k + 1 < len(self.steps) else end
            out.append((t, min(stop, end), v))
        return out


def number(value):
    """The unsigned value of a bit string, or None with x or z."""
    return int(value, 2) if all(c in "01" for c in value) else None


# --- The drawing ---------------------------------------------------------

ROWS = [  # name, shown as, format of a bus ("dec" or "hex")
    ("clk_i", "clk_i", None),
    ("rst_ni", "rst_ni", None),
    ("s_valid_i", "s_valid_i", None),
    ("s_ready_o", "s_ready_o", None),
    ("s_n_i", "s_n_i (dec)", "dec"),
    ("s_cos_i", "s_cos_i (hex)", "hex"),
    ("m_valid_o", "m_valid_o", None),
    ("m_ready_i", "m_ready_i", None),
    ("m_spec_o", "m_spec_o (hex)", "hex"),
    ("credit_q", "credit_q", "dec"),
    ("fill_q", "fill_q (FIFO)", "dec"),
]
PORTS = [  # valid, ready, the rows marked, colour, what moves
    ("s_valid_i", "s_ready_o", ("s_valid_i", "s_ready_o", "s_n_i", "s_cos_i"), "#1f5fbf", "accept"),
    ("m_valid_o", "m_ready_i", ("m_valid_o", "m_ready_i", "m_spec_o"), "#1a8a3a", "deliver"),
]
PHASE_FILL = {"reset": "#e6e6e6", "full rate": "#ffffff", "sink stalls": "#fde2e2", "drain": "#fff2cc"}

LEFT = 118       # the names' column
CYCLE = 42       # pixels per clock period
ROW = 30         # pixels per row
WAVE_H = 16      # height of a waveform within its row
TOP = 58         # above the first row: phases, edge numbers
CHAR_W = 6.1     # width of a character of the 10 px monospace font


def fmt(x):
    """A coordinate, written the same way every run."""
    s = f"{x:.1f}"
    return s[:-2] if s.endswith(".0") else s


def esc(s):
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def draw(waves, end):
    clk = waves["clk_i"]
    rises = [t for k, (t, v) in enumerate(clk.steps)
             if v == "1" and k > 0 and clk.steps[k - 1][1] == "0" and t < end]
    if len(rises) < 3:
        raise Refused(f"clk_i has {len(rises)} rising edges, too few to draw")
    periods = {b - a for a, b in zip(rises, rises[1:])}
    if len(periods) != 1:
        raise Refused(f"clk_i's period is not constant: {sorted(periods)}")
    period = periods.pop()
    half = period / 2
    scale = CYCLE / period

    def x(t):
        return LEFT + t * scale

    def bit(name, t):
        return waves[name].before(t)

    # What each edge does: transfers and the phase.
    transfers = {valid: [] for valid, *_ in PORTS}
    phases = []
    for c, t in enumerate(rises):
        for valid, ready, *_ in PORTS:
            if bit(valid, t) == "1" and bit(ready, t) == "1":
                transfers[valid].append(c)
        fill = number(waves["fill_q"].before(t))
        if bit("rst_ni", t) != "1":
            phase = "reset"
        elif bit("m_ready_i", t) != "1":
            phase = "sink stalls"
        elif fill is None:
            raise Refused(f"fill_q is unknown at edge {c}, out of reset")
        elif fill > 0:
            phase = "drain"
        else:
            phase = "full rate"
        if phases and phases[-1][0] == phase:
            phases[-1][2] = c
        else:
            phases.append([phase, c, c])

    width = x(end) + 16
    height = TOP + ROW * len(ROWS) + 58
    out = []
    out.append(f'<svg xmlns="http://www.w3.org/2000/svg" width="{fmt(width)}" height="{fmt(height)}" '
               f'viewBox="0 0 {fmt(width)} {fmt(height)}" font-family="DejaVu Sans Mono, monospace" font-size="10">')
    out.append(f'<rect x="0" y="0" width="{fmt(width)}" height="{fmt(height)}" fill="#ffffff"/>')

    # Phase bands: edge c's band runs from the falling edge before it to the
    # one after, where the inputs it samples are set and where they change.
    body_top, body_bottom = TOP - 4, TOP + ROW * len(ROWS)
    for phase, first, last in phases:
        a = max(0, rises[first] - half)
        b = min(end, rises[last] + half)
        out.append(f'<rect x="{fmt(x(a))}" y="4" width="{fmt(x(b) - x(a))}" height="{fmt(body_bottom - 4)}" '
                   f'fill="{PHASE_FILL[phase]}" stroke="#b0b0b0" stroke-width="0.5"/>')
        span = f"edge {first}" if first == last else f"edges {first}-{last}"
        mid = (x(a) + x(b)) / 2
        for dy, text, weight in ((15, phase, "bold"), (27, span, "normal")):
            if len(text) * CHAR_W > x(b) - x(a) - 2:
                continue
            out.append(f'<text x="{fmt(mid)}" y="{dy}" text-anchor="middle" font-weight="{weight}">{esc(text)}</text>')

    # Edge numbers and a dashed line at every rising edge.
    for c, t in enumerate(rises):
        out.append(f'<text x="{fmt(x(t))}" y="{TOP - 10}" text-anchor="middle" font-size="9" fill="#555555">{c}</text>')
        out.append(f'<line x1="{fmt(x(t))}" y1="{TOP - 6}" x2="{fmt(x(t))}" y2="{body_bottom}" '
                   f'stroke="#9a9a9a" stroke-width="0.6" stroke-dasharray="2,2"/>')
    out.append(f'<text x="6" y="{TOP - 10}" font-size="9" fill="#555555">edge</text>')

    # Transfer marks: a band over the port's rows at the edge.
    row_of = {name: k for k, (name, _, _) in enumerate(ROWS)}
    for valid, ready, rows, colour, _ in PORTS:
        lo = min(row_of[r] for r in rows)
        hi = max(row_of[r] for r in rows)
        for c in transfers[valid]:
            xt = x(rises[c])
            out.append(f'<rect x="{fmt(xt - 2)}" y="{fmt(TOP + lo * ROW + 2)}" width="4" '
                       f'height="{fmt((hi - lo + 1) * ROW - 4)}" fill="{colour}" fill-opacity="0.35"/>')

    # The rows.
    for k, (name, shown, base) in enumerate(ROWS):
        wave = waves[name]
        y0 = TOP + k * ROW
        hi_y, lo_y = y0 + (ROW - WAVE_H) / 2, y0 + (ROW + WAVE_H) / 2
        mid_y = (hi_y + lo_y) / 2
        out.append(f'<text x="6" y="{fmt(mid_y + 3.5)}">{esc(shown)}</text>')
        if base is None:
            if wave.width != 1:
                raise Refused(f"{name} is {wave.width} bits wide, expected 1")
            points = []
            for a, b, v in wave.segments(end):
                if v in "01":
                    y = hi_y if v == "1" else lo_y
                    points += [(x(a), y), (x(b), y)]
                else:
                    if len(points) > 1:
                        out.append(polyline(points))
                    points = []
                    out.append(f'<rect x="{fmt(x(a))}" y="{fmt(hi_y)}" width="{fmt(x(b) - x(a))}" '
                               f'height="{WAVE_H}" fill="#d0d0d0" stroke="#808080" stroke-width="0.6"/>')
            if len(points) > 1:
                out.append(polyline(points))
        else:
            for a, b, v in wave.segments(end):
                value = number(v)
                xa, xb = x(a), x(b)
                s = 2 if xb - xa > 6 else 0
                shape = (f"{fmt(xa)},{fmt(mid_y)} {fmt(xa + s)},{fmt(hi_y)} {fmt(xb - s)},{fmt(hi_y)} "
                         f"{fmt(xb)},{fmt(mid_y)} {fmt(xb - s)},{fmt(lo_y)} {fmt(xa + s)},{fmt(lo_y)}")
                fill = "#d0d0d0" if value is None else "#f4f8ff"
                out.append(f'<polygon points="{shape}" fill="{fill}" stroke="#303030" stroke-width="0.8"/>')
                if value is None:
                    text = "x"
                elif base == "hex":
                    text = f"{value:0{(wave.width + 3) // 4}x}"
                else:
                    text = str(value)
                if len(text) * CHAR_W <= xb - xa - 2 * s - 2:
                    out.append(f'<text x="{fmt((xa + xb) / 2)}" y="{fmt(mid_y + 3.5)}" '
                               f'text-anchor="middle">{esc(text)}</text>')

    # Sample numbers over the transfer marks, on each port's valid row.
    for valid, ready, rows, colour, _ in PORTS:
        y0 = TOP + row_of[valid] * ROW
        for index, c in enumerate(transfers[valid]):
            out.append(f'<text x="{fmt(x(rises[c]))}" y="{fmt(y0 + 5)}" text-anchor="middle" '
                       f'font-size="8" fill="{colour}" font-weight="bold">{index}</text>')

    # The caption: what was counted in this run.
    accepted, delivered = transfers["s_valid_i"], transfers["m_valid_o"]
    y = body_bottom + 18
    out.append(f'<rect x="6" y="{fmt(y - 8)}" width="8" height="8" fill="{PORTS[0][3]}" fill-opacity="0.6"/>')
    out.append(f'<text x="18" y="{fmt(y)}">accept (s_valid_i and s_ready_o at the edge): {len(accepted)}, '
               f'numbered by sample</text>')
    y += 14
    out.append(f'<rect x="6" y="{fmt(y - 8)}" width="8" height="8" fill="{PORTS[1][3]}" fill-opacity="0.6"/>')
    out.append(f'<text x="18" y="{fmt(y)}">deliver (m_valid_o and m_ready_i at the edge): {len(delivered)}, '
               f'numbered by result</text>')
    y += 14
    out.append(f'<text x="6" y="{fmt(y)}" fill="#555555">edge c: the c-th rising edge of clk_i; '
               f'values as seen at the edge; inputs change at the falling edges</text>')
    out.append("</svg>")
    return "\n".join(out) + "\n"


def polyline(points):
    merged = []
    for p in points:
        if not merged or merged[-1] != p:
            merged.append(p)
    pts = " ".join(f"{fmt(a)},{fmt(b)}" for a, b in merged)
    return f'<polyline points="{pts}" fill="none" stroke="#202020" stroke-width="1.2"/>'


def main(argv):
    scope = "stream_episode_tb.dut"
    args = list(argv)
    if args and args[0] in ("-h", "--help"):
        print(__doc__.strip())
        return 0
    if len(args) >= 2 and args[0] == "--scope":
        scope = args[1]
        args = args[2:]
    if len(args) != 2 or any(a.startswith("-") for a in args):
        print(f"{PROG}: usage: stream_figure.py [--scope S] EPISODE.vcd OUT.svg", file=sys.stderr)
        return 2
    vcd, svg = args
    try:
        signals, end = parse_vcd(vcd, scope)
        missing = [name for name, _, _ in ROWS if name not in signals]
        if missing:
            raise Refused(f"{vcd}: scope '{scope}' lacks {', '.join(missing)}")
        waves = {name: Wave(name, *signals[name]) for name, _, _ in ROWS}
        try:
            text = draw(waves, end)
        except Refused as e:
            raise Refused(f"{vcd}: {e}")
    except Refused as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 2
    try:
        with open(svg, "w", encoding="ascii", newline="\n") as f:
            f.write(text)
    except OSError as e:
        print(f"{PROG}: {svg}: cannot write: {e.strerror}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
