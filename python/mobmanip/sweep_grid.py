"""The parameter grid and the result table of a sweep, shared by ``mobmanip.sweep`` and scripts/sweep.py
(which loads this file by its path: Python standard library only, nothing of the compiled package)."""

import math
import re


class SpecError(Exception):
    """A bad grid spec or option; reported in one line and exit status 2."""


def format_number(x):
    """Shortest decimal text of a grid value computed from a range (0.1 + 2 * 0.05 -> '0.2')."""
    if isinstance(x, int):
        return str(x)
    text = "%.10g" % x
    return "0" if text == "-0" else text


def parse_range(text, where):
    """'start:stop:step' -> list of value strings; stop is included when it lies on the grid."""
    parts = text.split(":")
    if len(parts) != 3:
        raise SpecError("%s: expected start:stop:step, got '%s'" % (where, text))
    try:
        start, stop, step = (float(p) for p in parts)
    except ValueError:
        raise SpecError("%s: bad number in '%s'" % (where, text)) from None
    if not all(math.isfinite(v) for v in (start, stop, step)):
        raise SpecError("%s: non-finite number in '%s'" % (where, text))
    if step == 0 or (stop - start) * step < 0:
        raise SpecError("%s: step %s does not go from %s to %s" % (where, parts[2], parts[0], parts[1]))
    count = int(math.floor((stop - start) / step + 1e-9)) + 1
    if count > 100000:
        raise SpecError("%s: %d values is too many" % (where, count))
    all_int = all(re.fullmatch(r"[+-]?\d+", p.strip()) for p in parts)
    if all_int:
        return [str(int(start) + i * int(step)) for i in range(count)]
    return [format_number(start + i * step) for i in range(count)]


def parse_values(key, value, where):
    """A list of value strings from a spec value: list, range dict, 'a:b:c' string, scalar, 'a,b' string."""
    if isinstance(value, list):
        if not value:
            raise SpecError("%s: '%s' has an empty list of values" % (where, key))
        out = []
        for v in value:
            if isinstance(v, (dict, list)) or v is None:
                raise SpecError("%s: '%s': values must be numbers or strings, got %r" % (where, key, v))
            out.append(scalar_text(v))
        return out
    if isinstance(value, dict):
        unknown = set(value) - {"start", "stop", "step"}
        if unknown or len(value) != 3:
            raise SpecError("%s: '%s': a range needs exactly start, stop, step" % (where, key))
        return parse_range("%s:%s:%s" % (value["start"], value["stop"], value["step"]), "%s: '%s'" % (where, key))
    if isinstance(value, str):
        if value.count(":") == 2 and key != "world":
            return parse_range(value, "%s: '%s'" % (where, key))
        values = [v.strip() for v in value.split(",")]
        if any(not v for v in values):
            raise SpecError("%s: '%s': empty value in '%s'" % (where, key, value))
        return values
    if value is None:
        raise SpecError("%s: '%s' has no value" % (where, key))
    return [scalar_text(value)]


def scalar_text(v):
    if isinstance(v, bool):
        raise SpecError("boolean %r is not a rover_sim value" % v)
    if isinstance(v, float):
        return format_number(v)
    return str(v)


def slug(text):
    """A file-name-safe version of a key or value."""
    return re.sub(r"[^A-Za-z0-9.+-]+", "~", text)[:40]


def flatten_summary(summary):
    """Numeric top-level keys (bools as 0/1), final_pose as final_pose_<axis>, the soil's peaks as
    soil_<key>, the loads' as loads_<key> and loads_<joint>_<key>, goals as counts and per goal
    <name>_reached / <name>_error_m."""
    flat = {}
    for key, value in summary.items():
        if isinstance(value, bool):
            flat[key] = int(value)
        elif isinstance(value, (int, float)):
            flat[key] = value
        elif key in ("final_pose", "soil") and isinstance(value, dict):
            for axis, v in value.items():
                if isinstance(v, (int, float)) and not isinstance(v, bool):
                    flat[key + "_" + axis] = v
        elif key == "loads" and isinstance(value, dict):
            for name, v in value.items():
                if isinstance(v, (int, float)) and not isinstance(v, bool):
                    flat["loads_" + name] = v
                elif name == "joints" and isinstance(v, dict):
                    for joint, peaks in v.items():
                        for peak, x in (peaks.items() if isinstance(peaks, dict) else ()):
                            if isinstance(x, (int, float)) and not isinstance(x, bool):
                                flat["loads_%s_%s" % (joint, peak)] = x
        elif key == "goals" and isinstance(value, list):
            goals = [g for g in value if isinstance(g, dict)]
            flat["goals_total"] = len(goals)
            flat["goals_reached"] = sum(1 for g in goals if g.get("reached") is True)
            for g in goals:
                name = slug(str(g.get("name", "")))
                if "reached" in g:
                    flat["goal_%s_reached" % name] = int(bool(g["reached"]))
                if isinstance(g.get("error_m"), (int, float)):
                    flat["goal_%s_error_m" % name] = g["error_m"]
    return flat
