"""Parquet output, the checkpoints beside it, and the lock that keeps it one sweep's.

A sweep's file appears only when complete. While it runs, everything of it is
in ``<name>.partial/``: each completed chunk as a checkpoint (written to a
temporary name and renamed, so a kill leaves only whole files; its name
carries a SHA-256 of its bytes, so a damaged one is found and recomputed),
and the output itself, growing a row group per chunk in grid order as the
chunks finish. The finished file is checked (rows, row groups, config hash),
renamed into place and the folder removed. ``<name>.lock`` is held, as a
kernel record lock, for the whole sweep: a second sweep on the same output is
refused, and a killed one leaves no stale lock (the kernel drops it).
"""

import errno
import fcntl
import hashlib
import io
import json
import numbers
import os
import re
import sys
import threading
import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq

from . import __version__
from .config import ConfigError
from .landing import (
    COLUMN_UNITS,
    column_description,
    column_kind,
    column_unit,
    output_columns,
)

META_PREFIX = "spinup."
ARROW_TYPES = {"string": pa.string(), "bool": pa.bool_(), "int": pa.int64(), "float": pa.float64()}
NUMPY_TYPES = {pa.float64(): np.float64, pa.int64(): np.int64}
SIDE_SUFFIXES = (".partial", ".lock")  # names made beside an output
DISK_FULL = {errno.ENOSPC, errno.EDQUOT}


class OutputInUse(Exception):
    """Another sweep holds the output's lock."""


def output_problem(path):
    """Why ``path`` cannot be a sweep's output, in words; None if it can.

    A name short enough for the names made beside it, not a folder, and
    ending in ``.parquet``.
    """
    path = Path(path)
    longest = max(map(len, SIDE_SUFFIXES))
    try:
        limit = os.pathconf(path.parent if path.parent.is_dir() else ".", "PC_NAME_MAX")
    except (OSError, ValueError):
        limit = 255
    if len(os.fsencode(path.name)) + longest > limit:
        return (
            f"the file name is {len(os.fsencode(path.name))} bytes long; with {longest} more "
            f"for the checkpoint folder beside it, at most {limit - longest} fit here"
        )
    if path.is_dir():
        return "is a folder; give a file name"
    if path.suffix.lower() != ".parquet":
        return f"a sweep writes Parquet: give a file name ending in .parquet, not {path.name!r}"
    return None


def is_disk_full(exc):
    """Whether an OSError (pyarrow's included, which may lack errno) is a full disk."""
    return getattr(exc, "errno", None) in DISK_FULL or any(
        os.strerror(code) in str(exc) for code in DISK_FULL
    )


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


def _column_type(name):
    return ARROW_TYPES[column_kind(name)]


def count_bottomed(table):
    """Rows of a sweep table whose tire bottomed on its rim."""
    if "tire_bottomed" not in table.column_names:
        return 0
    return int(pc.sum(table.column("tire_bottomed")).as_py() or 0)


def schema(columns):
    """Arrow schema of the sweep columns, each field carrying its unit and description."""
    return pa.schema(
        [
            pa.field(
                n,
                _column_type(n),
                metadata={"unit": column_unit(n), "description": column_description(n)},
            )
            for n in columns
        ]
    )


def row_bytes(columns):
    """Uncompressed bytes per row of these columns: a bound for the file's size."""
    # A value of 8 bytes, a bit of a boolean rounded up, a string its offset too.
    per_type = {pa.bool_(): 1, pa.string(): 12}
    return sum(per_type.get(_column_type(n), 8) for n in columns)


def file_metadata(config, config_text=None):
    """Key-value metadata of a sweep file: config, its --set overrides, resolved
    parameters, hash, version.

    config_text: the TOML it came from (default ``config.text``; empty if it
    was built in code, the resolved parameters say all).
    """
    from .parameters import DERIVED_UNITS, derived_values

    values = {
        "config": (config.text if config_text is None else config_text) or "",
        "overrides": json.dumps(list(config.overrides)),
        "resolved": json.dumps(config.resolved(), sort_keys=True),
        "derived": json.dumps(derived_values(config), sort_keys=True),
        "derived_units": json.dumps(DERIVED_UNITS),
        "config_hash": config.digest(),
        "version": __version__,
        # The parameter axes' units first: a sweep without any keeps its bytes.
        "units": json.dumps(
            {
                **{n: column_unit(n) for n in output_columns(config) if n not in COLUMN_UNITS},
                **COLUMN_UNITS,
            }
        ),
    }
    return {META_PREFIX + k: v for k, v in values.items()}


def label(name, units, value=None):
    """``name [unit]``, or with a value ``name = value unit``, from a file's units.

    units: column -> unit, as the file records them; "-" (no unit) is left out.
    """
    unit = units.get(name, "-")
    if value is not None:
        shown = f"{value:g}" if isinstance(value, numbers.Number) else str(value)
        return f"{name} = {shown}" + ("" if unit == "-" else f" {unit}")
    return name if unit == "-" else f"{name} [{unit}]"


def _spinup_metadata(raw):
    return {
        k.decode()[len(META_PREFIX) :]: v.decode()
        for k, v in (raw or {}).items()
        if k.decode().startswith(META_PREFIX)
    }


def read_metadata(path):
    """The ``spinup.*`` key-value metadata of a Parquet file, as str -> str."""
    return _spinup_metadata(pq.read_schema(path).metadata)


class MissingFile(ConfigError, FileNotFoundError):
    """An input file that is not there: the project's error for bad input, a config's
    (``spinup`` exits 2 on it), naming the path and what makes such a file.
    A FileNotFoundError too, so that code catching that still does."""

    def __init__(self, path):
        super().__init__(
            path,
            None,
            "no such file; `spinup sweep CONFIG` (a grid or a campaign) or `spinup "
            "sensitivity CONFIG` writes one, at the config's [output] path or --output",
        )
        self.filename = str(path)

    def __str__(self):  # ConfigError's "path: message", not OSError's "[Errno None] ..."
        return self.args[0]


def read_frame(path):
    """A Parquet file as a DataFrame, its ``spinup.*`` metadata (as
    :func:`read_metadata` gives it) in ``frame.attrs["spinup"]``.

    Raises :class:`MissingFile` where there is no file at ``path``: a raw
    FileNotFoundError would name neither the project's error nor what makes it.
    """
    if not Path(path).exists():
        raise MissingFile(path)
    table = pq.read_table(path)
    frame = table.to_pandas()
    frame.attrs["spinup"] = _spinup_metadata(table.schema.metadata)
    return frame


def layout(metadata, columns):
    """``(units, axes, compare key)`` of a sweep or campaign file from its metadata.

    units: column -> unit; axes: the grid's axes among ``columns``, slowest
    first; compare key: a campaign's, or None.
    """
    from .grid import AXIS_NAMES

    resolved = json.loads(metadata.get("resolved", "{}"))
    axes = [a for a in resolved.get("grid_order", AXIS_NAMES) if a in columns]
    sampled = resolved.get("campaign") or resolved.get("sensitivity") or {}
    compare = next(iter(sampled.get("compare", {})), None)
    return json.loads(metadata.get("units", "{}")), axes, compare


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
    elif kind == pa.bool_():
        bits = np.packbits(np.asarray(values, dtype=bool), bitorder="little")
        buffers = [None, pa.py_buffer(bits)]
    else:
        numbers = np.ascontiguousarray(values, dtype=NUMPY_TYPES[kind])
        buffers = [None, pa.py_buffer(numbers)]
    return pa.Array.from_buffers(kind, len(values), buffers)


class DamagedCheckpoint(Exception):
    """A checkpoint whose bytes are not those written."""


class Checkpoints:
    """The folder of completed chunks beside an output file.

    Each chunk is ``chunk-<index>-<sha256 of its bytes, 16 digits>.parquet``:
    a chunk whose bytes were damaged (overwritten, truncated, emptied) no
    longer matches its name, and is recomputed instead of used.
    """

    NAME = re.compile(r"chunk-(\d{8,})-([0-9a-f]{16})\.parquet")

    def __init__(self, output):
        self.output = Path(output)
        self.folder = self.output.with_name(self.output.name + ".partial")
        self.manifest = self.folder / "manifest.json"
        self._paths = {}  # chunk -> its file, as found or written by this process

    def exists(self):
        """Whether an unfinished sweep is here (a folder without a manifest or a
        chunk, as a kill between its creation and the manifest leaves, is not)."""
        return self.folder.is_dir() and (self.manifest.exists() or bool(self._files()))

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

    def _files(self):
        """chunk -> its checkpoint file, for every file named as one (a listing)."""
        found = {}
        for path in self.folder.glob("chunk-*.parquet"):
            match = self.NAME.fullmatch(path.name)
            if match:
                found[int(match.group(1))] = path
        self._paths = dict(found)
        return found

    def done(self):
        """Indices of the chunks on disk (not verified: :meth:`verify`)."""
        return set(self._files())

    def verify(self, chunk_rows):
        """Check every checkpoint's bytes and row count; remove the damaged.

        chunk_rows: a function, chunk -> the rows it must hold. Returns
        ``(good chunks, [(chunk, reason), ...])``.
        """
        good, damaged = set(), []
        for chunk, path in sorted(self._files().items()):
            try:
                table = self._read(path)
                if table.num_rows != chunk_rows(chunk):
                    raise DamagedCheckpoint(f"{table.num_rows} rows, not {chunk_rows(chunk)}")
                good.add(chunk)
            except (DamagedCheckpoint, OSError, pa.ArrowException) as exc:
                damaged.append((chunk, f"{path.name}: {exc}"))
                path.unlink(missing_ok=True)
                self._paths.pop(chunk, None)
        return good, damaged

    def write_chunk(self, chunk, table):
        buffer = io.BytesIO()
        pq.write_table(table, buffer)
        data = buffer.getvalue()
        digest = hashlib.sha256(data).hexdigest()[:16]
        path = self.folder / f"chunk-{chunk:08d}-{digest}.parquet"
        with atomic_path(path) as tmp:
            tmp.write_bytes(data)
        self._paths[chunk] = path

    def read_chunk(self, chunk, table_schema):
        # Known without a listing of the folder: one per chunk read back would
        # cost a large sweep's resume time quadratic in its chunks.
        path = self._paths.get(chunk) or self._files()[chunk]
        return self._read(path, table_schema)

    @staticmethod
    def _read(path, table_schema=None):
        data = path.read_bytes()
        expected = Checkpoints.NAME.fullmatch(path.name).group(2)
        if hashlib.sha256(data).hexdigest()[:16] != expected:
            raise DamagedCheckpoint(
                f"its bytes ({len(data)}) are not those written (SHA-256 differs)"
            )
        return pq.read_table(pa.BufferReader(data), schema=table_schema)

    def remove(self):
        """Remove the folder: the files a sweep makes there, then the folder.

        Anything else someone put there is left, with the folder.
        """
        self._paths = {}
        if not self.folder.is_dir():
            return
        for path in self.folder.iterdir():
            if path.name == "manifest.json" or path.suffix in (".parquet", ".tmp"):
                path.unlink(missing_ok=True)
        try:
            self.folder.rmdir()
        except OSError:
            pass


def check_complete(path, rows, row_groups, config_hash):
    """Raise RuntimeError unless the Parquet file at ``path`` is the whole sweep.

    Read from its footer: the rows and row groups it must have, and the
    config hash in its metadata. Run before a file is renamed into place.
    """
    meta = pq.ParquetFile(path).metadata
    found = (meta.num_rows, meta.num_row_groups)
    held = (meta.metadata or {}).get((META_PREFIX + "config_hash").encode(), b"").decode()
    if found != (rows, row_groups) or held != config_hash:
        raise RuntimeError(
            f"the assembled file {path} holds {found[0]} rows in {found[1]} row groups of "
            f"config {held[:12]}, not {rows} in {row_groups} of {config_hash[:12]}"
        )


def add_metadata(path, extra):
    """Add ``spinup.*`` keys (str -> str) to a finished sweep file's metadata.

    The file is copied row group by row group beside itself with the keys
    added, checked like the sweep it is, and renamed into place: a reader
    sees the old file or the new one, and the rows keep their bytes.
    """
    source = pq.ParquetFile(path)
    try:
        file_schema = source.schema_arrow
        metadata = dict(file_schema.metadata or {})
        metadata.update({(META_PREFIX + k).encode(): v.encode() for k, v in extra.items()})
        held = metadata[(META_PREFIX + "config_hash").encode()].decode()
        with atomic_path(path) as tmp:
            new_schema = file_schema.with_metadata(metadata)
            with pq.ParquetWriter(tmp, new_schema, write_page_checksum=True) as writer:
                for group in range(source.num_row_groups):
                    table = source.read_row_group(group).replace_schema_metadata(metadata)
                    writer.write_table(table, row_group_size=max(table.num_rows, 1))
            check_complete(tmp, source.metadata.num_rows, source.num_row_groups, held)
    finally:
        source.close()


_HELD = set()  # the lock files this process holds
_HELD_GUARD = threading.Lock()


class SweepLock:
    """``<output>.lock``, held with a POSIX record lock by one sweep at a time.

    A record lock (``lockf``), not ``flock``: it belongs to this process
    alone, so a forked worker does not inherit it and hold it past a kill -9
    of this process, and the kernel drops it when this process dies.

    The file holds who holds it (process id, command, start), for the
    message another sweep gets. It is removed on release; a sweep that
    opened the old file meanwhile finds it is no longer the one at that
    name, and opens it again.
    """

    def __init__(self, output):
        self.path = Path(output).with_name(Path(output).name + ".lock")
        self.fd = None

    def acquire(self):
        """Take the lock or raise :class:`OutputInUse`; OSError where it cannot be made."""
        key = os.path.realpath(self.path)
        with _HELD_GUARD:
            # A record lock does not exclude its own process, and closing any
            # descriptor of the file would drop it: sweeps of this process are
            # kept apart here, and never open a held lock's file again.
            if key in _HELD:
                raise OutputInUse("another sweep of this process")
            self._lock_file()
            _HELD.add(key)
            self.key = key
        return self

    def _lock_file(self):
        while True:
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
            try:
                fcntl.lockf(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError as exc:
                if exc.errno not in (errno.EACCES, errno.EAGAIN):
                    os.close(fd)
                    raise
                holder = self._holder(fd)
                os.close(fd)
                raise OutputInUse(holder) from None
            try:
                same = os.stat(self.path).st_ino == os.fstat(fd).st_ino
            except FileNotFoundError:
                same = False
            if same:
                break
            os.close(fd)  # released and removed while this waited: open the new one
        os.ftruncate(fd, 0)
        command = " ".join(Path(sys.argv[0]).name if i == 0 else a for i, a in enumerate(sys.argv))
        started = time.strftime("%Y-%m-%d %H:%M:%S")
        holder = {"pid": os.getpid(), "command": command, "started": started}
        os.write(fd, json.dumps(holder).encode())
        self.fd = fd

    @staticmethod
    def _holder(fd):
        try:
            held = json.loads(os.pread(fd, 4096, 0) or b"{}")
        except (OSError, ValueError):
            held = {}
        if not held:
            return "another sweep"
        return (
            f"the sweep of process {held.get('pid', '?')} ({held.get('command') or 'spinup'}), "
            f"started {held.get('started', '?')}"
        )

    def release(self):
        if self.fd is None:
            return
        with _HELD_GUARD:
            self.path.unlink(missing_ok=True)
            os.close(self.fd)
            self.fd = None
            _HELD.discard(self.key)

    def __enter__(self):
        return self.acquire()

    def __exit__(self, *exc):
        self.release()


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
        self.bottomed = 0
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
            self.bottomed += count_bottomed(table)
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
