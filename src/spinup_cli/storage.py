"""Parquet output and the checkpoints beside it.

A sweep's file appears only when complete. While it runs, everything of it is
in ``<name>.partial/``: each completed chunk as a checkpoint (written to a
temporary name and renamed, so a kill leaves only whole files), and the output
itself, growing a row group per chunk in grid order as the chunks finish. The
finished file is renamed into place and the folder removed.
"""

import json
import os
import shutil
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq

from . import __version__
from .landing import COLUMN_UNITS

META_PREFIX = "spinup."
INT_COLUMNS = {"steps", "rejected_steps"}
STRING_COLUMNS = {"status"}
NUMPY_TYPES = {pa.float64(): np.float64, pa.int64(): np.int64}


@contextmanager
def atomic_path(path, tmp=None):
    """Yield a temporary name (``tmp``, default beside ``path``); rename it
    into place on success.

    A reader never sees a half-written file, and a failure leaves nothing.
    """
    path = Path(path)
    tmp = Path(tmp) if tmp is not None else path.with_name(path.name + ".tmp")
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def count_failures(table):
    """Rows of a sweep table whose status is not "ok"."""
    # By message counts: comparing with a Python "ok" would import pandas.
    counts = pc.value_counts(table.column("status")).to_pylist()
    return sum(c["counts"] for c in counts if c["values"] != "ok")


def schema(columns):
    """Arrow schema of the sweep columns, each field carrying its unit."""
    fields = []
    for name in columns:
        kind = (
            pa.string()
            if name in STRING_COLUMNS
            else (pa.int64() if name in INT_COLUMNS else pa.float64())
        )
        fields.append(pa.field(name, kind, metadata={"unit": COLUMN_UNITS[name]}))
    return pa.schema(fields)


def file_metadata(config, config_text):
    """Key-value metadata of a sweep file: config, resolved parameters, hash, version."""
    from .parameters import DERIVED_UNITS, derived_values

    values = {
        "config": config_text,
        "resolved": json.dumps(config.resolved(), sort_keys=True),
        "derived": json.dumps(derived_values(config), sort_keys=True),
        "derived_units": json.dumps(DERIVED_UNITS),
        "config_hash": config.digest(),
        "version": __version__,
        "units": json.dumps(COLUMN_UNITS),
    }
    return {META_PREFIX + k: v for k, v in values.items()}


def read_metadata(path):
    """The ``spinup.*`` key-value metadata of a Parquet file, as str -> str."""
    raw = pq.read_schema(path).metadata or {}
    return {
        k.decode()[len(META_PREFIX) :]: v.decode()
        for k, v in raw.items()
        if k.decode().startswith(META_PREFIX)
    }


def to_table(columns, table_schema):
    """The sweep columns (numpy arrays) as an Arrow table of ``table_schema``.

    Built from the arrays' buffers: ``pa.array`` would import pandas (0.15 s
    of every sweep) for numpy input, and the sweep needs none of it.
    """
    return pa.Table.from_arrays(
        [_arrow_array(columns[f.name], f.type) for f in table_schema], schema=table_schema
    )


def _arrow_array(values, kind):
    if kind == pa.string():
        encoded = [str(v).encode() for v in values]
        offsets = np.zeros(len(encoded) + 1, dtype=np.int32)
        np.cumsum([len(e) for e in encoded], out=offsets[1:])
        buffers = [None, pa.py_buffer(offsets), pa.py_buffer(b"".join(encoded))]
    else:
        numbers = np.ascontiguousarray(values, dtype=NUMPY_TYPES[kind])
        buffers = [None, pa.py_buffer(numbers)]
    return pa.Array.from_buffers(kind, len(values), buffers)


class Checkpoints:
    """The folder of completed chunks beside an output file."""

    def __init__(self, output):
        self.output = Path(output)
        self.folder = self.output.with_name(self.output.name + ".partial")
        self.manifest = self.folder / "manifest.json"

    def exists(self):
        return self.folder.exists()

    def read_manifest(self):
        return json.loads(self.manifest.read_text())

    def start(self, manifest):
        self.folder.mkdir(parents=True, exist_ok=True)
        with atomic_path(self.manifest) as tmp:
            tmp.write_text(json.dumps(manifest, indent=1))

    @property
    def assembling(self):
        """Where the output grows until it is complete."""
        return self.folder / "output.parquet.tmp"

    def chunk_path(self, chunk):
        return self.folder / f"chunk-{chunk:08d}.parquet"

    def done(self):
        """Indices of the chunks already on disk."""
        return {int(p.stem.split("-")[1]) for p in self.folder.glob("chunk-*.parquet")}

    def write_chunk(self, chunk, table):
        with atomic_path(self.chunk_path(chunk)) as tmp:
            pq.write_table(table, tmp)

    def read_chunk(self, chunk, table_schema):
        return pq.read_table(self.chunk_path(chunk), schema=table_schema)

    def remove(self):
        shutil.rmtree(self.folder, ignore_errors=True)


class GridOrderWriter:
    """Chunks in, in any order; each checkpointed at once, and appended to
    ``writer`` as a row group when every chunk before it is in.

    A chunk that comes before those ahead of it waits in memory, up to
    ``max_waiting`` of them (the few in flight); past that it is read back
    from its checkpoint when its turn comes, as are the chunks a resumed sweep
    finished earlier (``on_disk``).
    """

    def __init__(self, writer, checkpoints, table_schema, chunks, on_disk, max_waiting=64):
        # table_schema: the checkpoints' (the writer's adds the file metadata)
        self.writer, self.checkpoints = writer, checkpoints
        self.schema, self.chunks, self.max_waiting = table_schema, chunks, max_waiting
        self.waiting = dict.fromkeys(on_disk)  # chunk -> table, or None: on disk
        self.held = 0  # tables waiting in memory
        self.next = 0
        self.failures = 0
        self._write_ready()  # a resumed sweep's leading chunks

    def add(self, chunk, table):
        self.checkpoints.write_chunk(chunk, table)
        if self.held < self.max_waiting:
            self.waiting[chunk] = table
            self.held += 1
        else:
            self.waiting[chunk] = None
        self._write_ready()

    def finish(self):
        """Raise unless every chunk was written (the file must not be renamed)."""
        if self.next != self.chunks:
            raise RuntimeError(f"chunk {self.next} of {self.chunks} never arrived")

    def _write_ready(self):
        while self.next in self.waiting:
            table = self.waiting.pop(self.next)
            if table is None:
                table = self.checkpoints.read_chunk(self.next, self.schema)
            else:
                self.held -= 1
            self.failures += count_failures(table)
            self.writer.write_table(
                table.replace_schema_metadata(self.writer.schema.metadata),
                row_group_size=max(table.num_rows, 1),
            )
            self.next += 1


def write_history(frame, path):
    """A landing's time history, as Parquet or CSV by the file's suffix."""
    with atomic_path(path) as tmp:
        if Path(path).suffix.lower() == ".csv":
            frame.to_csv(tmp, index=False)
        else:
            frame.to_parquet(tmp, index=False)
