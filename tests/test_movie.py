"""``run --movie``: the run as a GIF (issue 26).  Read back frame by frame with Pillow, the movie shows the
run: one frame per record up to 120, and the shell drawn where the run recorded it, lower as the indenter
pushes it into the hole."""

import csv
import json

import numpy as np
import pytest
from PIL import Image

import mjsnap
from mjsnap.cli import main
from mjsnap.errors import InputError
from mjsnap.plots.movie import MAX_FRAMES, frame_records

SHELL_BLUE = np.array([31, 119, 180])   # matplotlib's tab:blue, the shell's colour


def _frames(path) -> list[np.ndarray]:
    image = Image.open(path)
    frames = []
    for k in range(image.n_frames):
        image.seek(k)
        frames.append(np.asarray(image.convert("RGB")).astype(int))
    return frames


def _shell_rows(frame: np.ndarray) -> float:
    """The mean pixel row of the shell's colour in the frame's left half (the shell's panel)."""
    left = frame[:, : frame.shape[1] // 2]
    rows, _ = np.nonzero(np.abs(left - SHELL_BLUE).sum(axis=2) < 40)
    return float(rows.mean())


def test_the_movie_shows_the_shell_going_down_into_the_hole(tmp_path, capsys):
    assert main(["run", "--phi", "0.6", "--psi", "0.15", "--eps-max", "0.2", "--out", str(tmp_path), "--no-mcap",
                 "--movie", "--json", "--quiet"]) == 0
    written = json.loads(capsys.readouterr().out)["written"]
    movie = tmp_path / "run.gif"
    assert str(movie) in written and movie.read_bytes()[:6] == b"GIF89a"
    with open(tmp_path / "curve.csv", newline="") as handle:
        records = sum(1 for _ in csv.DictReader(handle))     # one row per record
    frames = _frames(movie)
    assert len(frames) == min(records, MAX_FRAMES) and records > 20
    heights = [_shell_rows(frame) for frame in frames[:: max(1, len(frames) // 5)]]
    assert all(later > earlier for earlier, later in zip(heights, heights[1:]))   # pixel rows grow downward


def test_the_frames_are_spread_evenly_with_both_ends():
    picks = frame_records(1000, 120)
    assert picks[0] == 0 and picks[-1] == 999 and len(picks) == 120
    assert np.ptp(np.diff(picks)) <= 1
    assert list(frame_records(7, 120)) == list(range(7))


def test_the_api_writes_the_movie_into_out_and_refuses_it_without(tmp_path):
    with pytest.raises(InputError, match="movie"):
        mjsnap.run(phi=0.6, psi=0.15, eps_max=0.05, movie=True)
    mjsnap.run(phi=0.6, psi=0.15, eps_max=0.05, out=tmp_path, movie=True)
    assert (tmp_path / "run.gif").stat().st_size > 10_000
