"""Where the tests find the repository's real data, the CLI, and small helpers that read the raw
files independently of the code under test (numbers straight from the text)."""

import os
import unittest

SOURCE = os.environ.get("SWEEPWATCH_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
DATA = os.path.join(SOURCE, "data")
SCENARIOS = os.path.join(SOURCE, "scenarios")
HERE = os.path.dirname(os.path.abspath(__file__))
CLI = os.environ.get("SWEEPWATCH_CLI", "")
MOVEMENTS = ["Movement_No1", "Movement_No2", "Movement_No8_Singularity_Free_1", "Movement_No9_Singularity_Free_NoDist"]


def data_file(relative):
    """A file of data/ (the real recordings, data/README.md); the test fails when it is absent."""
    path = os.path.join(DATA, relative)
    if not os.path.exists(path):
        raise AssertionError("real data missing: " + path)
    return path


def bundled_scenarios():
    files = sorted(os.path.join(SCENARIOS, f) for f in os.listdir(SCENARIOS) if f.endswith(".yaml"))
    if len(files) != 7:
        raise AssertionError("expected the seven bundled scenarios in " + SCENARIOS)
    return files


def cli_or_skip(test):
    """The sweepwatch program (ctest passes its path; it is built unless SWEEPWATCH_BUILD_APPS=OFF)."""
    if not CLI:
        raise unittest.SkipTest("SWEEPWATCH_CLI not set: the sweepwatch program was not built (SWEEPWATCH_BUILD_APPS=OFF)")
    return CLI


def csv_rows(path, columns):
    """Rows of exactly `columns` comma-separated numbers; a last line without its newline was cut
    short by the recorder and is left out (returned as the second value: its 1-based number or 0)."""
    with open(path, "rb") as f:
        raw = f.read().decode()
    lines = raw.split("\n")
    cut = 0
    if not raw.endswith("\n"):
        cut = len(lines)
        lines = lines[:-1]
    rows = []
    for line in lines:
        if line.strip():
            values = [float(x) for x in line.split(",")]
            assert len(values) == columns, line
            rows.append(values)
    return rows, cut


def bvh_header(path):
    """Frames and Frame Time as the BVH file states them, and the channel count of its hierarchy."""
    frames = frame_time = None
    channels = 0
    with open(path) as f:
        for line in f:
            words = line.split()
            if words[:1] == ["CHANNELS"]:
                channels += int(words[1])
            elif words[:1] == ["Frames:"]:
                frames = int(words[1])
            elif words[:2] == ["Frame", "Time:"]:
                frame_time = float(words[2])
                break
    return frames, frame_time, channels


_sweeps = {}


def scenario_and_sweep(path):
    """A scenario and its robot sweep, swept once per test process (the sweep is immutable)."""
    import sweepwatch
    s = sweepwatch.load_scenario(path)
    if path not in _sweeps:
        _sweeps[path] = s.robot_sweep()
    return s, _sweeps[path]
