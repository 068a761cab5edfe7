"""Parquet output and the checkpoints beside it.

A sweep's file appears only when complete: rows stream into ``<name>.tmp`` one
row group per chunk, and the finished file is renamed into place. Completed
chunks wait in ``<name>.partial/`` (each written to a temporary name and
renamed, so a kill leaves only whole files) until the final file is written.
"""

import json
import os
import shutil
from contextlib import contextmanager
from pathlib import Path

import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq

from . import __version__
from .landing import COLUMN_UNITS

META_PREFIX = "spinup."
INT_COLUMNS = {"steps", "rejected_steps"}
STRING_COLUMNS = {"status"}


@contextmanager
def atomic_path(path):
    """Yield a temporary name beside ``path``; rename it into place on success.

    A reader never sees a half-written file, and a failure leaves nothing.
    """
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def count_failures(table):
    """Rows of a sweep table whose status is not "ok"."""
    return int(pc.sum(pc.not_equal(table.column("status"), "ok")).as_py() or 0)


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
    return pa.Table.from_pydict(
        {name: columns[name] for name in table_schema.names}, schema=table_schema
    )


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


def assemble(output, tables, table_schema):
    """Stream tables (one row group each) into ``output``, atomically."""
    with atomic_path(output) as tmp, pq.ParquetWriter(tmp, table_schema) as writer:
        for table in tables:
            writer.write_table(table, row_group_size=max(table.num_rows, 1))


def write_history(frame, path):
    """A landing's time history, as Parquet or CSV by the file's suffix."""
    with atomic_path(path) as tmp:
        if Path(path).suffix.lower() == ".csv":
            frame.to_csv(tmp, index=False)
        else:
            frame.to_parquet(tmp, index=False)
