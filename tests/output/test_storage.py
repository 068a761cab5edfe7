"""Storage: the output grows in grid order whatever order the chunks finish in."""

import random

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from spinup_cli.output.checkpoints import Checkpoints, check_complete
from spinup_cli.output.files import OutputInUse
from spinup_cli.output.lock import SweepLock
from spinup_cli.output.schema import count_failures, schema, to_table
from spinup_cli.output.writer import GridOrderWriter

COLUMNS = ["slip_ratio", "wear", "steps", "status"]


def chunk_tables(count, rows=5):
    tables = []
    for chunk in range(count):
        first = chunk * rows
        tables.append(
            to_table(
                {
                    "slip_ratio": np.arange(first, first + rows) / 100.0,
                    "wear": np.linspace(chunk, chunk + 1, rows),
                    "steps": np.arange(rows) + chunk,
                    "status": np.array(
                        ["ok" if (first + i) % 7 else "failed" for i in range(rows)], dtype=object
                    ),
                },
                schema(COLUMNS),
            )
        )
    return tables


def in_order_file(path, tables, file_schema):
    # The reference: every table appended in grid order, one row group each.
    with pq.ParquetWriter(path, file_schema) as writer:
        for table in tables:
            writer.write_table(table.replace_schema_metadata(file_schema.metadata), len(table))


@pytest.mark.parametrize("max_waiting", [0, 2, 64])
@pytest.mark.parametrize("seed", [1, 2])
def test_chunks_in_any_order_give_the_in_order_file(tmp_path, max_waiting, seed):
    tables = chunk_tables(12)
    file_schema = schema(COLUMNS).with_metadata({"spinup.test": "yes"})
    in_order_file(tmp_path / "reference.parquet", tables, file_schema)
    checkpoints = Checkpoints(tmp_path / "out.parquet")
    checkpoints.start({})
    resumed = {0, 5, 6, 11}  # finished by an earlier, interrupted run
    for chunk in resumed:
        checkpoints.write_chunk(chunk, tables[chunk])
    order = [c for c in range(12) if c not in resumed]
    random.Random(seed).shuffle(order)
    out = tmp_path / "out.tmp"
    with pq.ParquetWriter(out, file_schema) as writer:
        in_order = GridOrderWriter(
            writer, checkpoints, schema(COLUMNS), 12, resumed, max_waiting=max_waiting
        )
        for chunk in order:
            in_order.add(chunk, tables[chunk])
            assert in_order.held <= max_waiting
        in_order.finish()
    assert out.read_bytes() == (tmp_path / "reference.parquet").read_bytes()
    assert checkpoints.done() == set(range(12))  # every chunk checkpointed
    assert in_order.failures == sum(count_failures(t) for t in tables) > 0


def test_a_missing_chunk_is_an_error(tmp_path):
    tables = chunk_tables(3)
    checkpoints = Checkpoints(tmp_path / "out.parquet")
    checkpoints.start({})
    with pq.ParquetWriter(tmp_path / "out.tmp", schema(COLUMNS)) as writer:
        in_order = GridOrderWriter(writer, checkpoints, schema(COLUMNS), 3, set())
        in_order.add(0, tables[0])
        in_order.add(2, tables[2])
        with pytest.raises(RuntimeError, match="chunk 1 of 3 never arrived"):
            in_order.finish()


def test_tables_are_what_pyarrow_makes_of_the_columns():
    columns = {
        "slip_ratio": np.array([0.0, np.nan, -1.5, np.inf]),
        "steps": np.array([0, 7, -1, 2**40]),
        "status": np.array(["ok", "", "l'état é", "the state became non-finite"], dtype=object),
    }
    table_schema = schema(["slip_ratio", "steps", "status"])
    for rows in (slice(None), slice(0)):
        part = {name: values[rows] for name, values in columns.items()}
        expected = pa.Table.from_pydict(part, schema=table_schema)
        # Compared as IPC bytes: to the bit, NaN included (equals() has NaN != NaN).
        assert ipc_bytes(to_table(part, table_schema)) == ipc_bytes(expected)


def ipc_bytes(table):
    sink = pa.BufferOutputStream()
    with pa.ipc.new_stream(sink, table.schema) as writer:
        writer.write_table(table)
    return sink.getvalue().to_pybytes()


def test_failures_are_the_rows_not_ok():
    table = pa.table({"status": pa.chunked_array([["ok", "a"], [], ["b", "ok", "a"]])})
    assert count_failures(table) == 3
    assert count_failures(pa.table({"status": pa.array([], pa.string())})) == 0


def test_damaged_checkpoints_are_found_and_removed(tmp_path):
    tables = chunk_tables(4)
    checkpoints = Checkpoints(tmp_path / "out.parquet")
    checkpoints.start({})
    for chunk, table in enumerate(tables):
        checkpoints.write_chunk(chunk, table)
    files = sorted(checkpoints.folder.glob("chunk-*.parquet"))
    data = files[1].read_bytes()
    files[1].write_bytes(data[:100] + b"\xff" + data[101:])  # one byte, length kept
    files[2].write_bytes(data[:10])
    good, damaged = checkpoints.verify(lambda chunk: 5)
    assert good == {0, 3}
    assert [chunk for chunk, _ in damaged] == [1, 2]
    assert "SHA-256" in damaged[0][1]
    assert checkpoints.done() == {0, 3}
    assert checkpoints.read_chunk(3, schema(COLUMNS)).equals(tables[3])
    wrong_size = Checkpoints(tmp_path / "other.parquet")
    wrong_size.start({})
    wrong_size.write_chunk(0, tables[0])
    assert wrong_size.verify(lambda chunk: 64)[0] == set()


def test_a_file_short_of_its_rows_is_not_complete(tmp_path):
    tables = chunk_tables(3)
    file_schema = schema(COLUMNS).with_metadata({"spinup.config_hash": "abc"})
    path = tmp_path / "short.parquet"
    in_order_file(path, tables[:2], file_schema)
    check_complete(path, 10, 2, "abc")  # what it holds
    for rows, groups, digest in ((15, 3, "abc"), (10, 2, "abd")):
        with pytest.raises(RuntimeError, match="not"):
            check_complete(path, rows, groups, digest)


LOCK_CHILD = """
import sys, time
from spinup_cli.output.lock import SweepLock
lock = SweepLock(sys.argv[1]).acquire()
print("held", flush=True)
time.sleep(60)
"""


def test_one_lock_per_output_and_none_left_by_a_killed_holder(tmp_path):
    import subprocess
    import sys

    out = tmp_path / "o.parquet"
    holder = subprocess.Popen(
        [sys.executable, "-c", LOCK_CHILD, str(out)], stdout=subprocess.PIPE, text=True
    )
    assert holder.stdout.readline().strip() == "held"
    with pytest.raises(OutputInUse, match=f"process {holder.pid}"):
        SweepLock(out).acquire()
    holder.kill()
    holder.wait()
    assert (tmp_path / "o.parquet.lock").exists()  # the file stays; its lock went with it
    with SweepLock(out):
        with pytest.raises(OutputInUse):
            SweepLock(out).acquire()
    assert not (tmp_path / "o.parquet.lock").exists()


def test_folders_made_for_a_file_go_again_when_one_cannot_be_made(tmp_path, monkeypatch):
    from pathlib import Path

    from spinup_cli.output.files import make_folders

    real = Path.mkdir

    def refuses_c(self, *args, **kwargs):
        if self.name == "c" and self.parent.exists():  # once a and b are made
            raise PermissionError(13, "Permission denied", str(self))
        return real(self, *args, **kwargs)

    monkeypatch.setattr(Path, "mkdir", refuses_c)
    with pytest.raises(PermissionError):
        make_folders(tmp_path / "a" / "b" / "c" / "out.parquet")
    assert list(tmp_path.iterdir()) == []
