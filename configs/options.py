"""The drivers' command-line convention: ``key=value`` words, like config keys (bootstrap.py re-exports it).

A driver declares its options (name, parser, default, help), and :func:`parse_options` validates them before
anything runs, refusing an unknown or malformed one with one line that names it. Drivers that also take config
keys (run.py, benchmarks) get the words that are not theirs back, for configs.params to validate; ``*.table``
words are sweep tables.
"""
import os
import re
import time
import tomllib
import types

from configs.params import DEFAULT_PRESET, PRESETS

__all__ = ["Option", "OptionError", "parse_options", "driver_options", "PARSE_ONLY_ENV", "parse_only_exit", "preset", "integers", "flag",
           "slurm_time", "clock", "positive", "DEFAULT_PRESET", "PRESET"]


class OptionError(ValueError):
    """A driver option is unknown or malformed (the message names it)."""


class Option:
    """A driver option: ``name=value`` on the command line, ``parse(text)`` -> value (ValueError if bad)."""

    def __init__(self, name, parse, default, help, repeat=False):
        self.name, self.parse, self.default, self.help, self.repeat = name, parse, default, help, repeat


def preset(text):
    """A preset of configs/presets.toml."""
    with open(PRESETS, "rb") as f:
        known = sorted(tomllib.load(f))
    if text not in known:
        raise ValueError("unknown preset, choose one of %s" % known)
    return text


def integers(text):
    """Comma-separated integers: 1,2,3."""
    return [int(s) for s in str(text).split(",") if s]


def flag(text):
    """0/1 or true/false."""
    v = str(text).lower()
    if v not in ("0", "1", "true", "false"):
        raise ValueError("expected 0/1 or true/false")
    return v in ("1", "true")


def slurm_time(text):
    """A SLURM time limit: [D-]HH[:MM[:SS]]."""
    if not re.fullmatch(r"(\d+-)?\d+(:\d\d){0,2}", text):
        raise ValueError("expected a SLURM time such as 02:00:00 or 1-00:00:00")
    return text


def clock(text):
    """A wall-clock moment ahead: HH:MM (its next occurrence: today, or tomorrow once today's has passed, so
    a session that crosses midnight can name its end), or seconds since the epoch -> seconds since the epoch."""
    text = str(text)
    if re.fullmatch(r"\d+(\.\d*)?", text):
        t = float(text)
    else:
        m = re.fullmatch(r"(\d\d?):(\d\d)", text)
        if not m or int(m.group(1)) > 23 or int(m.group(2)) > 59:
            raise ValueError("expected HH:MM or seconds since the epoch")
        now = time.localtime()
        at = [time.mktime((now.tm_year, now.tm_mon, now.tm_mday + day, int(m.group(1)), int(m.group(2)), 0, 0, 0, -1))
              for day in (0, 1)]                                      # mktime rolls day 32 over to the next month
        t = at[0] if at[0] > time.time() else at[1]
    if t <= time.time():
        raise ValueError("lies in the past")
    return t


def positive(text):
    """A number > 0."""
    v = float(text)
    if not v > 0:
        raise ValueError("must be > 0")
    return v


PRESET = Option("preset", preset, DEFAULT_PRESET, "preset of configs/presets.toml")


def parse_options(argv, options, script, tables=False, passthrough=False):
    """Namespace of the declared options from argv (defaults filled in), plus ``tables`` (``*.table``
    words, absolute paths) and ``rest`` (the words left for configs.params when passthrough is set).
    Raises OptionError naming the option."""
    known = {o.name: o for o in options}
    values = {o.name: ([] if o.repeat else o.default) for o in options}
    out_tables, rest = [], []
    for word in argv:
        key, eq, text = word.partition("=")
        if eq and key in known:
            o = known[key]
            try:
                v = o.parse(text)
            except ValueError as e:
                raise OptionError("%s: %s = %r: %s" % (script, key, text, e)) from None
            if o.repeat:
                values[key].append(v)
            else:
                values[key] = v
        elif tables and word.endswith(".table") and not eq:
            out_tables.append(os.path.abspath(word))
        elif passthrough:
            rest.append(word)
        else:
            raise OptionError("%s: unknown argument %r (options: %s%s)" % (
                script, word, ", ".join("%s=" % o.name for o in options) or "none",
                ", *.table" if tables else ""))
    for o in options:
        if o.repeat and not values[o.name] and o.default is not None:
            values[o.name] = list(o.default)
    return types.SimpleNamespace(tables=out_tables, rest=rest, **values)


PARSE_ONLY_ENV = "GOUGE_PARSE_ONLY"   # set: a driver parses its command line, says so and exits 0 (tests/reports/test_docs.py)


def parse_only_exit(script):
    """Exit 0 once the command line has parsed, when $GOUGE_PARSE_ONLY is set (the docs' commands are checked
    that way, without running them)."""
    if os.environ.get(PARSE_ONLY_ENV):
        print("%s: the command line parses" % script)
        raise SystemExit(0)


def driver_options(argv, options, script, **kw):
    """:func:`parse_options`, or exit with its one-line message (status 1) before anything runs."""
    try:
        o = parse_options(argv, options, script, **kw)
    except OptionError as e:
        raise SystemExit(str(e)) from None
    if not o.rest:
        parse_only_exit(script)
    return o
