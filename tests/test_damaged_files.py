"""Damaged and foreign files (issue 15): a damaged MCAP is refused, naming the failed check;
outputs never replace inputs or special files; a run folder never holds half of a run.

References: the MCAP specification's CRCs (every byte of a file is covered by one of them or by
the structure), the bytes of the inputs before and after, and the kind of a file node."""

import json
import os
import random
import stat
import struct
import subprocess
import sys
import threading
from pathlib import Path

import pytest
from mcap.writer import Writer

from mjsnap.cli import main
from mjsnap.io.mcap_check import DamagedMcap, verify
from mjsnap.io.runfolder import StagedFolder


@pytest.fixture(scope="module")
def run_folder(tmp_path_factory):
    folder = tmp_path_factory.mktemp("R")
    assert main(["run", "--phi", "0.75", "--psi", "0.15", "--eps-max", "0.05", "--out", str(folder), "--quiet"]) == 0
    return folder


def _layout(data: bytes) -> dict:
    """Offsets of the file's parts, found by walking its records."""
    offset, chunks = 8, []
    while True:
        opcode, length = data[offset], struct.unpack_from("<Q", data, offset + 1)[0]
        if opcode == 0x06:
            body = offset + 9
            compression = struct.unpack_from("<I", data, body + 28)[0]
            records = body + 32 + compression + 8
            chunks.append((offset, records, offset + 9 + length))
        if opcode == 0x0F:
            return {"chunks": chunks, "data_end": offset, "size": len(data)}
        offset += 9 + length


def _flip(data: bytes, offset: int, mask: int) -> bytes:
    damaged = bytearray(data)
    damaged[offset] ^= mask
    return bytes(damaged)


def test_every_byte_outside_the_compressed_records_and_a_sample_inside_is_protected(run_folder):
    data = (run_folder / "run.mcap").read_bytes()
    verify(data)    # the file as written passes
    layout = _layout(data)
    payload = set()
    for _, start, end in layout["chunks"]:
        payload |= set(range(start, end))
    rng = random.Random(15)
    # every byte of the summary, the footer and the records' headers; a sample of the rest (the metadata
    # record holds the model's text, the chunk its compressed records)
    metadata = set(range(layout["chunks"][-1][2], layout["data_end"]))
    exhaustive = [o for o in range(len(data)) if o not in payload and o not in metadata]
    offsets = exhaustive + rng.sample(sorted(payload), 400) + rng.sample(sorted(metadata), 400)
    missed = []
    for offset in offsets:
        try:
            verify(_flip(data, offset, 1 << rng.randrange(8)))
            missed.append(offset)
        except DamagedMcap:
            pass
    assert not missed, f"{len(missed)} of {len(offsets)} single-bit flips were accepted, e.g. at {missed[:5]}"


@pytest.mark.parametrize("where, expected", [("metadata", "data section CRC"), ("chunk", "chunk"),
                                             ("summary", "summary CRC"), ("chunk length", "past the end")])
def test_inspect_refuses_a_damaged_file_in_one_line_naming_the_check(run_folder, tmp_path, capsys, where, expected):
    data = (run_folder / "run.mcap").read_bytes()
    layout = _layout(data)
    first_chunk = layout["chunks"][0]
    if where == "metadata":
        damaged = _flip(data, layout["data_end"] - 200, 1)
    elif where == "chunk":
        damaged = _flip(data, (first_chunk[1] + first_chunk[2]) // 2, 1)
    elif where == "summary":
        damaged = _flip(data, layout["data_end"] + 40, 8)
    else:   # the chunk's length set to 2^40
        damaged = bytearray(data)
        struct.pack_into("<Q", damaged, first_chunk[0] + 1, 1 << 40)
        damaged = bytes(damaged)
    path = tmp_path / "damaged.mcap"
    path.write_bytes(damaged)
    assert main(["inspect", str(path)]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "damaged" in err and expected in err, err


def test_a_file_without_a_summary_says_so(run_folder, tmp_path, capsys):
    data = bytearray((run_folder / "run.mcap").read_bytes())
    footer = len(data) - 8 - 29
    struct.pack_into("<Q", data, footer + 9, 0)     # summary_start = 0: no summary section
    path = tmp_path / "nosummary.mcap"
    path.write_bytes(bytes(data))
    assert main(["inspect", str(path)]) == 2
    assert "no summary section" in capsys.readouterr().err


def _sound_mcap(path: Path, metadata: dict, event: bytes = b'{"kind": "end"}') -> None:
    """A file whose every CRC holds, written by the mcap package (not by mjsnap)."""
    with open(path, "wb") as stream:
        writer = Writer(stream)
        writer.start()
        schema = writer.register_schema("mjsnap.Event", "jsonschema", b'{"type": "object"}')
        channel = writer.register_channel("/events", "json", schema)
        writer.add_message(channel, log_time=0, data=event, publish_time=0)
        writer.add_metadata("mjsnap", metadata)
        writer.finish()


@pytest.mark.parametrize("metadata, event, expected", [
    ({"versions": "{}"}, b'{"kind": "end"}', "lacks params"),
    ({"params": "{not json", "versions": "{}", "mjcf": ""}, b'{"kind": "end"}', "parameters is not valid JSON"),
    ({"params": "{}", "versions": "{}", "mjcf": ""}, b'{"kind": "end"}', "parameters lack"),
    ({"params": "{}", "versions": "{}", "mjcf": ""}, b"\xff{", "/events is not valid JSON"),
])
def test_a_sound_file_with_foreign_content_is_refused_in_one_line(tmp_path, capsys, metadata, event, expected):
    path = tmp_path / "foreign.mcap"
    _sound_mcap(path, metadata, event)
    verify(path.read_bytes())        # the file is sound: what is wrong is its content
    assert main(["inspect", str(path)]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and expected in err, err


# ----------------------------------------------------------------------------- outputs and special files

def test_an_output_onto_a_fifo_is_written_into_it_and_the_fifo_stays(run_folder, tmp_path, capsys):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    received = {}
    reader = threading.Thread(target=lambda: received.setdefault("text", fifo.read_text()))
    reader.start()
    assert main(["inspect", str(run_folder / "run.mcap"), "--csv", str(fifo), "--quiet"]) == 0
    reader.join(timeout=30)
    assert received["text"].startswith("eps,displacement_mm,force,force_N\n") and received["text"].count("\n") > 10
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)
    assert not (tmp_path / "pipe.columns.json").exists()   # no sidecar beside a FIFO


def test_an_output_onto_a_character_device_leaves_the_device(run_folder, capsys):
    assert main(["inspect", str(run_folder / "run.mcap"), "--csv", os.devnull, "--quiet"]) == 0
    assert stat.S_ISCHR(os.stat(os.devnull).st_mode)


# ----------------------------------------------------------------------------- run folders

def test_a_second_run_into_a_folder_being_written_is_refused(tmp_path, capsys):
    folder = tmp_path / "same"
    folder.mkdir()
    with StagedFolder(folder):      # a run in progress holds the folder
        code = main(["run", "--phi", "0.75", "--psi", "0.15", "--eps-max", "0.02", "--out", str(folder)])
    err = capsys.readouterr().err
    assert code == 2 and len(err.strip().splitlines()) == 1 and "another --out" in err
    assert sorted(p.name for p in folder.iterdir()) == []   # the lock is on the folder: no file


def test_a_run_that_cannot_write_leaves_nothing_half_written_and_says_why(tmp_path):
    """A file size limit (as a full disk would): one line with the cause, no partial folder, exit 1."""
    folder = tmp_path / "u"

    def limit() -> None:
        import resource

        resource.setrlimit(resource.RLIMIT_FSIZE, (20_000, 20_000))

    done = subprocess.run([sys.executable, "-m", "mjsnap.cli", "run", "--phi", "0.75", "--psi", "0.15", "--eps-max",
                           "0.05", "--out", str(folder)], capture_output=True, text=True, timeout=300,
                          preexec_fn=limit)
    assert done.returncode == 1
    assert len(done.stderr.strip().splitlines()) == 1 and "File too large" in done.stderr, done.stderr
    assert sorted(p.name for p in folder.iterdir()) == []


def test_what_a_killed_run_left_is_removed_by_the_next_run(tmp_path, capsys):
    folder = tmp_path / "k"
    (folder / ".staging-old").mkdir(parents=True)
    (folder / ".staging-old" / "run.mcap").write_bytes(b"x" * 1000)
    (folder / ".run.mcap.1234.part").write_bytes(b"x" * 1000)
    assert main(["run", "--phi", "0.75", "--psi", "0.15", "--eps-max", "0.02", "--out", str(folder), "--quiet"]) == 0
    names = sorted(p.name for p in folder.iterdir())
    assert names == ["curve.columns.json", "curve.csv", "force.png", "run.mcap", "shapes.png", "summary.json"]


def test_a_run_folder_holds_one_runs_files(tmp_path):
    """A run with MCAP at 0.75, then one without at 0.6 into the same folder (issue 28): the old run.mcap goes;
    a file of the user's stays; the old lock file of 0.3 goes."""
    folder = tmp_path / "one"
    assert main(["run", "--phi", "0.75", "--psi", "0.15", "--eps-max", "0.02", "--out", str(folder), "--quiet"]) == 0
    (folder / "notes.txt").write_text("mine")
    (folder / ".mjsnap-run.lock").write_bytes(b"")
    assert main(["run", "--phi", "0.6", "--psi", "0.15", "--eps-max", "0.02", "--out", str(folder), "--quiet",
                 "--no-mcap"]) == 0
    names = sorted(p.name for p in folder.iterdir())
    assert names == ["curve.columns.json", "curve.csv", "force.png", "notes.txt", "shapes.png", "summary.json"]
    assert json.loads((folder / "summary.json").read_text())["params"]["phi"] == 0.6


def test_a_resumed_sweep_removes_the_partial_mcaps_of_its_points(tmp_path):
    from mjsnap.batch.sweep import PointTask, _remove_partial_mcaps
    from mjsnap.params import RunParams
    from mjsnap.scenario import Opening

    target = tmp_path / "phi0.7500_psi0.1500_mui0.2_mue0.2_abcdef12.mcap"
    leftover = tmp_path / f".{target.name}.x1y2.part"
    other = tmp_path / ".someone-else.mcap.part"
    leftover.write_bytes(b"partial")
    other.write_bytes(b"not ours")
    _remove_partial_mcaps((PointTask(RunParams.of(Opening.from_over_pi(0.75, 0.15)), "abcdef12", "o", str(target)),))
    assert not leftover.exists() and other.exists()
