"""Helpers the report pages share: number formats, the defaults' stamp, JSON records.
Pure: no YADE; every number from the committed records."""


__all__ = ['fmt_spread', 'stamp', 'short', 'read_json']


def fmt_spread(m, s, n, f="%.3f"):
    return "-" if n == 0 else (f % m) + ("" if n < 2 else (" ± " + f % s)) + " (%d)" % n


def stamp(hashes):
    """The defaults stamp of a table made on the current defaults: the sha1 of its rows' physics hashes."""
    import hashlib
    return hashlib.sha1(" ".join(hashes).encode()).hexdigest()[:8]


def short(message, n=110):
    message = message.split(" (docs/")[0].split("; use ")[0]
    return message if len(message) <= n else message[:n - 1] + "…"


def read_json(path):
    import json
    with open(path) as fh:
        return json.load(fh)
